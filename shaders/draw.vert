#version 330 core
// The draw shader: skins (or places rigid meshes with their node matrix) and passes what the
// fragment shader shades.
#include "skinning.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_texcoord;
layout(location = 3) in uvec4 a_joints0;
layout(location = 4) in uvec4 a_joints1;
layout(location = 5) in vec4 a_weights0;
layout(location = 6) in vec4 a_weights1;

uniform int u_method;      // 0 rigid (u_model), 1 LBS, 2 DQS
uniform mat4 u_model;      // world from mesh, for rigid meshes only (skinning ignores the node)
uniform mat4 u_viewProj;
uniform int u_weightJoint; // the joint whose weight the weight view shows, -1 for none
uniform bool u_difference; // colour by the distance between the LBS and DQS positions
uniform float u_differenceScale;  // the distance that maps to the top of the ramp

out vec3 v_world;
out vec3 v_normal;
out vec2 v_texcoord;
out float v_weight;

float weightOf(uint joint) {
  float w = 0.0;
  for (int k = 0; k < 4; ++k) {
    if (a_joints0[k] == joint) w += a_weights0[k];
    if (a_joints1[k] == joint) w += a_weights1[k];
  }
  return w;
}

void main() {
  Skinned s;
  if (u_method == 1) {
    s = lbs(a_position, a_normal, a_joints0, a_joints1, a_weights0, a_weights1);
  } else if (u_method == 2) {
    s = dqs(a_position, a_normal, a_joints0, a_joints1, a_weights0, a_weights1);
  } else {
    s.position = (u_model * vec4(a_position, 1.0)).xyz;
    s.normal = normalize(transpose(inverse(mat3(u_model))) * a_normal);
  }
  v_world = s.position;
  v_normal = s.normal;
  v_texcoord = a_texcoord;
  v_weight = u_weightJoint >= 0 && u_method != 0 ? weightOf(uint(u_weightJoint)) : -1.0;
  if (u_difference) {
    // Skinned both ways from the same inputs: exactly what the CPU comparison measures.
    Skinned other = u_method == 1 ? dqs(a_position, a_normal, a_joints0, a_joints1, a_weights0, a_weights1)
                  : u_method == 2 ? lbs(a_position, a_normal, a_joints0, a_joints1, a_weights0, a_weights1)
                                  : s;
    v_weight = u_method != 0 ? length(s.position - other.position) / u_differenceScale : -1.0;
  }
  gl_Position = u_viewProj * vec4(s.position, 1.0);
}
