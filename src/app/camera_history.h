#pragma once
// Camera moves in their own undo history (Ctrl+Alt+Z, Ctrl+Alt+Shift+Z), apart from the edits
// of the document: a view the user lost by orbiting, panning, zooming or framing comes back
// without undoing a weight stroke. The viewer settles it each frame: once the camera stopped
// moving (no drag of it, no wheel this frame) and differs from the view last settled, that
// view becomes an undo step. A run of wheel steps close in time is one step, as one zoom.
#include <cstddef>
#include <vector>

#include "render/camera.h"

namespace skin::app {

class CameraHistory {
 public:
  // `moving`: a drag of the camera is in progress; `wheel`: the wheel turned this frame;
  // `seconds`: a clock, for telling one zoom from the next.
  void settle(const render::Camera& now, bool moving, bool wheel, double seconds);
  // The view before the last settled move (the current one goes onto redo); false: none.
  bool undo(render::Camera& camera);
  bool redo(render::Camera& camera);
  size_t undoCount() const { return undo_.size(); }
  size_t redoCount() const { return redo_.size(); }
  // A new model: its views start afresh.
  void reset(const render::Camera& now);
  // A change the user did not make (the viewports' shape changed the distance): the settled
  // view follows it without a step.
  void adopt(const render::Camera& now);

 private:
  static constexpr size_t kMaxSteps = 100;
  static constexpr double kZoomGapSeconds = 0.6;
  std::vector<render::Camera> undo_, redo_;
  render::Camera settled_;
  bool started_ = false;
  bool settledByWheel_ = false;
  double wheelAt_ = -1e9;
  bool wheelPending_ = false;  // the move being settled came from the wheel
};

// Two views the same to the eye (within a hair of the model).
bool sameView(const render::Camera& a, const render::Camera& b);

}  // namespace skin::app
