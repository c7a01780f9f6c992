#pragma once
// Per-skin joint data on the GPU: one RGBA32F texture buffer, 9 texels per joint (see
// shaders/skinning.glsl), written once per frame per skin from the same palettes the CPU
// kernels use. A buffer texture has no practical joint limit (RecursiveSkeletons: 84 skins).
#include <vector>

#include <glm/glm.hpp>

#include "core/skinning/palette.h"
#include "render/gl/objects.h"

namespace skin::render {

constexpr int kTexelsPerJoint = 9;

class JointTexture {
 public:
  JointTexture();
  // matrices: the skin's joint matrices (core jointMatrices(), the root slot included).
  void upload(const std::vector<glm::mat4>& matrices, const DqsPalette& dqs);
  // Binds the texture to `unit` and sets the DQS uniforms of the current program.
  void bind(GLuint program, int unit) const;

 private:
  gl::Buffer buffer_;
  gl::Texture texture_;
  std::vector<glm::vec4> staging_;
  int stretchKind_ = 0;
  float uniformScale_ = 1.0f;
  bool anyReflected_ = false;
};

}  // namespace skin::render
