// What every skinning method's GLSL function shares: its input and output, and reading the
// joint texture. Included by the draw and capture shaders, followed by each registered method's
// function (lbs.glsl, dqs.glsl, ...) and the dispatch generated from the method registry
// ("skinning_methods", src/render/gl/shader_contract.cpp). A method with per-vertex data
// (MethodData::gpuVertexData) reads it as METHOD_DATA(v), a vec4 from its own texture buffer. So the
// code the agreement tests check is the code that draws. Mirrors src/core/skinning/.
//
// u_joints holds JOINT_TEXELS RGBA32F texels per joint (the layout is defined once, in
// src/render/joint_texture.h, and comes here as the JOINT_TEXEL_* defines):
//   MATRIX .. +3   the joint matrix M, columns 0..3 (LBS, and the fallback for mirrored joints)
//   DQ_REAL, DQ_DUAL  the unit dual quaternion of the rigid part [R|t] of M = [R|t] S (x, y, z, w)
//   STRETCH .. +2  the stretch S, columns 0..2 in xyz; .w of the first is 1 when M mirrors
uniform samplerBuffer u_joints;
uniform int u_stretchKind;     // STRETCH_IDENTITY, STRETCH_UNIFORM (S = u_uniformScale I), STRETCH_GENERAL
uniform float u_uniformScale;
uniform bool u_anyReflected;

struct SkinInput {
  vec3 position;   // bind space
  vec3 normal;
  uvec4 joints0, joints1;
  vec4 weights0, weights1;
  int vertex;       // the vertex's index: METHOD_DATA(v) reads the method's own per-vertex data
};

struct Skinned {
  vec3 position;
  vec3 normal;
};

vec4 jointTexel(uint j, int texel) { return texelFetch(u_joints, int(j) * JOINT_TEXELS + texel); }

mat4 jointMatrix(uint j) {
  return mat4(jointTexel(j, JOINT_TEXEL_MATRIX), jointTexel(j, JOINT_TEXEL_MATRIX + 1),
              jointTexel(j, JOINT_TEXEL_MATRIX + 2), jointTexel(j, JOINT_TEXEL_MATRIX + 3));
}

vec3 safeNormalize(vec3 v) {
  float l = length(v);
  return l > 1e-30 ? v / l : v;
}
