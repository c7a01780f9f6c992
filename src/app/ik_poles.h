#pragma once
// Pole targets in the viewer: where a new one goes, which side of its limb the elbow is on, and
// where it is drawn (window pixels). The poles themselves live in ViewerState::ik (saved with
// the pose file); the IK drag of a two-joint chain bends its middle joint toward its effector's.
#include <optional>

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

// The selected joint's pole on screen (window pixels), when the IK tool is on and it has one.
std::optional<glm::vec2> selectedPolePixel(const ViewerState& s, const ui::ViewportRect& v);

}  // namespace skin::app
