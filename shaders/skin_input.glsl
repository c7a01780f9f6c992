// The vertex attributes every skinning shader reads, at the locations of src/render/gl/attributes.h
// (the ATTR_* defines), gathered into the methods' SkinInput.
layout(location = ATTR_POSITION) in vec3 a_position;
layout(location = ATTR_NORMAL) in vec3 a_normal;
layout(location = ATTR_JOINTS0) in uvec4 a_joints0;
layout(location = ATTR_JOINTS1) in uvec4 a_joints1;
layout(location = ATTR_WEIGHTS0) in vec4 a_weights0;
layout(location = ATTR_WEIGHTS1) in vec4 a_weights1;

SkinInput skinInput() {
  return SkinInput(a_position, a_normal, a_joints0, a_joints1, a_weights0, a_weights1, gl_VertexID);
}
