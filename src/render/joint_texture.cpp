#include "render/joint_texture.h"

namespace skin::render {

JointTexture::JointTexture() : buffer_(gl::makeBuffer()), texture_(gl::makeTexture()) {
  // The texture names the buffer once; refilling the buffer each frame keeps the association.
  glBindBuffer(GL_TEXTURE_BUFFER, buffer_.id());
  glBindTexture(GL_TEXTURE_BUFFER, texture_.id());
  glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, buffer_.id());
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

void JointTexture::upload(const std::vector<glm::mat4>& m, const DqsPalette& dqs) {
  staging_.resize(m.size() * kTexelsPerJoint);
  for (size_t j = 0; j < m.size(); ++j) {
    glm::vec4* t = &staging_[j * kTexelsPerJoint];
    for (int c = 0; c < 4; ++c) t[kTexelMatrix + c] = m[j][c];
    const DualQuat& q = dqs.rigid[j];
    t[kTexelDqReal] = glm::vec4(q.real.x, q.real.y, q.real.z, q.real.w);
    t[kTexelDqDual] = glm::vec4(q.dual.x, q.dual.y, q.dual.z, q.dual.w);
    for (int c = 0; c < 3; ++c) t[kTexelStretch + c] = glm::vec4(dqs.stretch[j][c], 0.0f);
    t[kTexelStretch].w = dqs.reflected[j] ? 1.0f : 0.0f;
  }
  stretchKind_ = static_cast<int>(dqs.stretchKind);
  uniformScale_ = dqs.uniformScale;
  anyReflected_ = dqs.anyReflected;
  glBindBuffer(GL_TEXTURE_BUFFER, buffer_.id());
  // Orphan and refill: the driver need not wait for last frame's draws.
  glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(staging_.size() * sizeof(glm::vec4)), staging_.data(),
               GL_STREAM_DRAW);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

void JointTexture::bind(GLuint program, int unit) const {
  glActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(GL_TEXTURE_BUFFER, texture_.id());
  glUniform1i(glGetUniformLocation(program, "u_joints"), unit);
  glUniform1i(glGetUniformLocation(program, "u_stretchKind"), stretchKind_);
  glUniform1f(glGetUniformLocation(program, "u_uniformScale"), uniformScale_);
  glUniform1i(glGetUniformLocation(program, "u_anyReflected"), anyReflected_ ? 1 : 0);
}

}  // namespace skin::render
