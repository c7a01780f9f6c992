#version 330 core
// Transform-feedback capture of the skinned position and normal of every vertex, for the
// agreement tests against the CPU reference. Drawn with GL_RASTERIZER_DISCARD.
#include "skinning.glsl"
#include "skinning_methods"
#include "skin_input.glsl"

uniform int u_method;  // a SKIN_METHOD_* value

out vec3 tf_position;
out vec3 tf_normal;

void main() {
  Skinned s = skinWith(u_method, skinInput());
  tf_position = s.position;
  tf_normal = s.normal;
  gl_Position = vec4(0.0);
}
