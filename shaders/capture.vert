#version 330 core
// Transform-feedback capture of the skinned position and normal of every vertex, for the
// agreement tests against the CPU reference. Drawn with GL_RASTERIZER_DISCARD.
#include "skinning.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 3) in uvec4 a_joints0;
layout(location = 4) in uvec4 a_joints1;
layout(location = 5) in vec4 a_weights0;
layout(location = 6) in vec4 a_weights1;

uniform int u_method;  // 1 LBS, 2 DQS

out vec3 tf_position;
out vec3 tf_normal;

void main() {
  Skinned s = u_method == 2 ? dqs(a_position, a_normal, a_joints0, a_joints1, a_weights0, a_weights1)
                            : lbs(a_position, a_normal, a_joints0, a_joints1, a_weights0, a_weights1);
  tf_position = s.position;
  tf_normal = s.normal;
  gl_Position = vec4(0.0);
}
