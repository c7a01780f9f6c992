// The one skinning source: included by the draw shader and the capture shader, so the code the
// agreement tests check is the code that draws. It mirrors src/core/skinning/reference.cpp.
//
// u_joints holds 9 RGBA32F texels per joint:
//   0..3  the joint matrix M, columns 0..3 (LBS, and the fallback for mirrored joints)
//   4, 5  the unit dual quaternion of the rigid part [R|t] of M = [R|t] S: real, dual (x, y, z, w)
//   6..8  the stretch S, columns 0..2 in xyz; texel 6 .w is 1 when M mirrors (det <= 0)
uniform samplerBuffer u_joints;
uniform int u_stretchKind;     // 0: S = I for every joint, 1: S = u_uniformScale * I, 2: per joint
uniform float u_uniformScale;
uniform bool u_anyReflected;

const int kTexelsPerJoint = 9;

struct Skinned {
  vec3 position;
  vec3 normal;
};

mat4 jointMatrix(uint j) {
  int b = int(j) * kTexelsPerJoint;
  return mat4(texelFetch(u_joints, b), texelFetch(u_joints, b + 1), texelFetch(u_joints, b + 2),
              texelFetch(u_joints, b + 3));
}

Skinned lbs(vec3 p, vec3 n, uvec4 j0, uvec4 j1, vec4 w0, vec4 w1) {
  mat4 m = mat4(0.0);
  for (int k = 0; k < 4; ++k) {
    if (w0[k] != 0.0) m += w0[k] * jointMatrix(j0[k]);
    if (w1[k] != 0.0) m += w1[k] * jointMatrix(j1[k]);
  }
  Skinned s;
  s.position = (m * vec4(p, 1.0)).xyz;
  vec3 mn = mat3(m) * n;
  float l = length(mn);
  s.normal = l > 1e-30 ? mn / l : mn;
  return s;
}

vec3 quatRotate(vec4 q, vec3 v) { return v + 2.0 * cross(q.xyz, cross(q.xyz, v) + q.w * v); }

mat3 stretchOf(uint j) {
  int b = int(j) * kTexelsPerJoint + 6;
  return mat3(texelFetch(u_joints, b).xyz, texelFetch(u_joints, b + 1).xyz, texelFetch(u_joints, b + 2).xyz);
}

bool reflects(uint j) { return texelFetch(u_joints, int(j) * kTexelsPerJoint + 6).w != 0.0; }

Skinned dqs(vec3 p, vec3 n, uvec4 j0, uvec4 j1, vec4 w0, vec4 w1) {
  // Same order as the reference: slots 0..3 of JOINTS_0, then 0..3 of JOINTS_1.
  uint joint[8] = uint[8](j0.x, j0.y, j0.z, j0.w, j1.x, j1.y, j1.z, j1.w);
  float weight[8] = float[8](w0.x, w0.y, w0.z, w0.w, w1.x, w1.y, w1.z, w1.w);
  int pivot = 0;
  for (int k = 0; k < 8; ++k) {
    if (u_anyReflected && weight[k] != 0.0 && reflects(joint[k])) return lbs(p, n, j0, j1, w0, w1);
    if (weight[k] > weight[pivot]) pivot = k;
  }
  vec4 q0 = texelFetch(u_joints, int(joint[pivot]) * kTexelsPerJoint + 4);
  vec4 br = vec4(0.0), bd = vec4(0.0);
  mat3 S = mat3(0.0);
  for (int k = 0; k < 8; ++k) {
    if (weight[k] == 0.0) continue;
    int b = int(joint[k]) * kTexelsPerJoint;
    vec4 real = texelFetch(u_joints, b + 4);
    // The hemisphere rule against the pivot (antipodal quaternions are the same rotation).
    float w = dot(real, q0) < 0.0 ? -weight[k] : weight[k];
    br += w * real;
    bd += w * texelFetch(u_joints, b + 5);
    if (u_stretchKind == 2) S += weight[k] * stretchOf(joint[k]);
  }
  float len = length(br);
  br /= len;
  bd /= len;
  vec3 t = 2.0 * (br.w * bd.xyz - bd.w * br.xyz + cross(br.xyz, bd.xyz));
  Skinned s;
  vec3 sn = n;
  if (u_stretchKind == 0) {
    s.position = quatRotate(br, p) + t;
  } else if (u_stretchKind == 1) {
    s.position = quatRotate(br, u_uniformScale * p) + t;
  } else {
    s.position = quatRotate(br, S * p) + t;
    // Normals follow the cofactor of S (inverse transpose up to a scale).
    sn = mat3(cross(S[1], S[2]), cross(S[2], S[0]), cross(S[0], S[1])) * n;
  }
  vec3 rn = quatRotate(br, sn);
  float l = length(rn);
  s.normal = l > 1e-30 ? rn / l : rn;
  return s;
}
