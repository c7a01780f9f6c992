#pragma once
// Pole targets in the viewer: where a new one goes, which side of its limb the elbow is on, and
// where it is drawn (window pixels). The poles themselves live in ViewerState::ik (saved with
// the pose file); the IK drag of a two-joint chain bends its middle joint toward its effector's.
#include <optional>
#include <string>
#include <utility>

#include <glm/glm.hpp>

#include "app/viewer_state.h"
#include "app/viewport_rect.h"

namespace skin::app {

// The effector's limb: its grandparent (root), parent (middle), itself; nullopt without both.
struct Limb {
  int root = -1, middle = -1, effector = -1;
};
std::optional<Limb> limbOf(const Model& model, int effector);

// A pole for `effector` where its limb bends now, half the limb's length out from the middle
// joint (a straight limb: the side its hinge bends it to, else the model's front). nullopt when
// the joint has no limb.
std::optional<glm::vec3> defaultPole(const ViewerState& s, int effector);

// Whether the middle joint lies on the pole's side of the line from the root to the effector
// (the plane through that line and the pole, split by the line): what a pole is for.
std::optional<bool> middleOnPoleSide(const ViewerState& s, int effector);

// A pole target moved, set or taken away, as an undo step beside the pose edits (the poles live
// in the model's IkSetup, which outlives every edit in its model's history).
class PoleEdit final : public Edit {
 public:
  PoleEdit(IkSetup* ik, int joint, std::string label, std::optional<glm::vec3> before, std::optional<glm::vec3> after)
      : ik_(ik), joint_(joint), label_(std::move(label)), before_(before), after_(after) {}
  EditKind kind() const override { return EditKind::Pose; }
  const std::string& label() const override { return label_; }
  void redo(Document&) const override { set(after_); }
  void undo(Document&) const override { set(before_); }

 private:
  void set(const std::optional<glm::vec3>& p) const {
    if (p) ik_->poles[joint_] = *p;
    else ik_->poles.erase(joint_);
  }
  IkSetup* ik_;
  int joint_;
  std::string label_;
  std::optional<glm::vec3> before_, after_;
};

// The selected joint's pole on screen (window pixels), when the IK tool is on and it has one.
std::optional<glm::vec2> selectedPolePixel(const ViewerState& s, const ui::ViewportRect& v);

}  // namespace skin::app
