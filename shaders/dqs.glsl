// Dual quaternion skinning, two-phase for scale; mirrors src/core/skinning/reference.cpp
// dqsVertex(). Vertices touching a mirrored joint fall back to lbs() (included before).
vec3 quatRotate(vec4 q, vec3 v) { return v + 2.0 * cross(q.xyz, cross(q.xyz, v) + q.w * v); }

mat3 stretchOf(uint j) {
  return mat3(jointTexel(j, JOINT_TEXEL_STRETCH).xyz, jointTexel(j, JOINT_TEXEL_STRETCH + 1).xyz,
              jointTexel(j, JOINT_TEXEL_STRETCH + 2).xyz);
}

bool reflects(uint j) { return jointTexel(j, JOINT_TEXEL_STRETCH).w != 0.0; }

Skinned dqs(SkinInput v) {
  // Same order as the reference: slots 0..3 of JOINTS_0, then 0..3 of JOINTS_1.
  uint joint[8] = uint[8](v.joints0.x, v.joints0.y, v.joints0.z, v.joints0.w, v.joints1.x, v.joints1.y, v.joints1.z,
                          v.joints1.w);
  float weight[8] = float[8](v.weights0.x, v.weights0.y, v.weights0.z, v.weights0.w, v.weights1.x, v.weights1.y,
                             v.weights1.z, v.weights1.w);
  int pivot = 0;
  for (int k = 0; k < 8; ++k) {
    if (u_anyReflected && weight[k] != 0.0 && reflects(joint[k])) return lbs(v);
    if (weight[k] > weight[pivot]) pivot = k;
  }
  vec4 q0 = jointTexel(joint[pivot], JOINT_TEXEL_DQ_REAL);
  vec4 br = vec4(0.0), bd = vec4(0.0);
  mat3 S = mat3(0.0);
  for (int k = 0; k < 8; ++k) {
    if (weight[k] == 0.0) continue;
    vec4 real = jointTexel(joint[k], JOINT_TEXEL_DQ_REAL);
    // The hemisphere rule against the pivot (antipodal quaternions are the same rotation).
    float w = dot(real, q0) < 0.0 ? -weight[k] : weight[k];
    br += w * real;
    bd += w * jointTexel(joint[k], JOINT_TEXEL_DQ_DUAL);
    if (u_stretchKind == STRETCH_GENERAL) S += weight[k] * stretchOf(joint[k]);
  }
  float len = length(br);
  br /= len;
  bd /= len;
  vec3 t = 2.0 * (br.w * bd.xyz - bd.w * br.xyz + cross(br.xyz, bd.xyz));
  Skinned s;
  vec3 sn = v.normal;
  if (u_stretchKind == STRETCH_IDENTITY) {
    s.position = quatRotate(br, v.position) + t;
  } else if (u_stretchKind == STRETCH_UNIFORM) {
    s.position = quatRotate(br, u_uniformScale * v.position) + t;
  } else {
    s.position = quatRotate(br, S * v.position) + t;
    // Normals follow the cofactor of S (inverse transpose up to a scale).
    sn = mat3(cross(S[1], S[2]), cross(S[2], S[0]), cross(S[0], S[1])) * v.normal;
  }
  s.normal = safeNormalize(quatRotate(br, sn));
  return s;
}
