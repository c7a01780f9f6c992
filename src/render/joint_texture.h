#pragma once
// Per-skin joint data on the GPU: one RGBA32F texture buffer, kTexelsPerJoint texels per joint
// (the layout below), written once per frame per skin from the same palettes the CPU
// kernels use. A buffer texture has no practical joint limit (RecursiveSkeletons: 84 skins).
#include <vector>

#include <glm/glm.hpp>

#include "core/skinning/palette.h"
#include "render/gl/objects.h"

namespace skin::render {

// The texel layout of one joint, written here only: the shaders get it as JOINT_TEXEL_* defines.
constexpr int kTexelMatrix = 0;   // 4 texels: the joint matrix, columns 0..3
constexpr int kTexelDqReal = 4;   // the dual quaternion of the rigid part: real
constexpr int kTexelDqDual = 5;   // and dual
constexpr int kTexelStretch = 6;  // 3 texels: the stretch's columns in xyz; .w of the first: mirrors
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
