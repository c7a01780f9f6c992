#include "app/camera_history.h"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace skin::app {

bool sameView(const render::Camera& a, const render::Camera& b) {
  const float scale = std::max({a.distance, b.distance, 1e-6f});
  return glm::length(a.target - b.target) <= 1e-5f * scale && std::abs(a.distance - b.distance) <= 1e-5f * scale &&
         std::abs(a.yawDegrees - b.yawDegrees) <= 1e-3f && std::abs(a.pitchDegrees - b.pitchDegrees) <= 1e-3f &&
         std::abs(a.fovyDegrees - b.fovyDegrees) <= 1e-3f;
}

void CameraHistory::reset(const render::Camera& now) {
  undo_.clear();
  redo_.clear();
  settled_ = now;
  started_ = true;
  settledByWheel_ = false;
  wheelPending_ = false;
}

void CameraHistory::settle(const render::Camera& now, bool moving, bool wheel, double seconds) {
  if (!started_) return reset(now);
  if (wheel) {
    wheelPending_ = true;
    wheelAt_ = seconds;
  }
  if (moving || wheel || sameView(now, settled_)) return;
  // A zoom right after the last one (the wheel's notches arrive frames apart) joins it.
  const bool joins = wheelPending_ && settledByWheel_ && !undo_.empty() && seconds - wheelAt_ < kZoomGapSeconds &&
                     now.yawDegrees == settled_.yawDegrees && now.pitchDegrees == settled_.pitchDegrees;
  if (!joins) {
    undo_.push_back(settled_);
    if (undo_.size() > kMaxSteps) undo_.erase(undo_.begin());
  }
  redo_.clear();
  settled_ = now;
  settledByWheel_ = wheelPending_;
  wheelPending_ = false;
}

void CameraHistory::adopt(const render::Camera& now) {
  settled_ = now;
  started_ = true;
}

bool CameraHistory::undo(render::Camera& camera) {
  if (undo_.empty() && sameView(camera, settled_)) return false;
  // A move not settled yet (this frame's) is what is undone first.
  redo_.push_back(sameView(camera, settled_) ? settled_ : camera);
  if (!sameView(camera, settled_)) {
    camera = settled_;
  } else {
    camera = undo_.back();
    undo_.pop_back();
  }
  settled_ = camera;
  settledByWheel_ = false;
  wheelPending_ = false;
  return true;
}

bool CameraHistory::redo(render::Camera& camera) {
  if (redo_.empty()) return false;
  undo_.push_back(settled_);
  camera = redo_.back();
  redo_.pop_back();
  settled_ = camera;
  settledByWheel_ = false;
  wheelPending_ = false;
  return true;
}

}  // namespace skin::app
