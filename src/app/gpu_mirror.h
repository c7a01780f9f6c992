#pragma once
// Keeping the GPU model a mirror of the document, once a frame: made again when the model's
// structure changed (a mesh bound or unbound), painted weight ranges re-uploaded, the methods'
// data taken from the viewer's deferred cache, joint data and CPU-drawn methods refreshed when
// the pose, the weights, the method parameters or the methods' data changed.
#include <memory>

#include "app/viewer_state.h"
#include "render/gpu_model.h"

namespace skin::app {

class GpuMirror {
 public:
  // A new GPU model (a model was opened): everything is refreshed on the next sync().
  void reset() { seen_ = 0; }
  // Uploads the model again when its structure changed; false (and s.error set) when it failed.
  bool remakeIfRestructured(ViewerState& s, std::unique_ptr<render::GpuModel>& gpu);
  // `deferLarge`: painted ranges of more than kLargeUpload vertices in all stay in
  // s.doc.touched for the next call (the frame that landed them has done enough).
  void sync(ViewerState& s, render::GpuModel& gpu, bool deferLarge = false);
  static constexpr size_t kLargeUpload = 200000;

 private:
  uint64_t seen_ = 0;         // the document's change serial the GPU model was updated at
  MethodSettings settings_;   // the method parameters it was updated with
  uint64_t methodData_ = 0;   // the method data's generation it was updated with
};

}  // namespace skin::app
