#pragma once
// GPU skinning read back through transform feedback (rasterizer discard): the skinned position
// and normal of every vertex of a draw, from the same skinning source that draws.
#include <vector>

#include <glm/glm.hpp>

#include "core/skinning/skin_model.h"
#include "core/util/result.h"
#include "render/gl/objects.h"
#include "render/gpu_model.h"

namespace skin::render {

class SkinCapture {
 public:
  static Result<SkinCapture> create();
  // `gpu` must have been update()d for the pose. Fills out.positions and out.normals.
  Status capture(const GpuModel& gpu, const GpuDraw& draw, Method method, DeformedPrimitive& out);

 private:
  gl::Program program_;
  gl::Buffer feedback_;
};

}  // namespace skin::render
