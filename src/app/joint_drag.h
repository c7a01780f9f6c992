#pragma once
// The mathematics of dragging a joint in the viewport, free of GL and UI: rays under the cursor,
// the angle the cursor sweeps around a joint, and the gestures that turn cursor motion into a
// pose. A gesture always works from the pose at its start, so the same cursor path gives the
// same pose (scripted tests rely on it) and Escape can restore the start exactly.
#include <optional>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/model.h"
#include "core/rig/ik.h"
#include "core/rig/ik_setup.h"
#include "core/rig/pose.h"
#include "render/camera.h"

namespace skin::app {

struct Ray {
  glm::vec3 origin{0.0f}, direction{0.0f, 0.0f, -1.0f};
};

// The ray through `cursor` (viewport pixels, y down) of a viewport `size` pixels big.
Ray cursorRay(const render::Camera& camera, glm::vec2 size, glm::vec2 cursor);
// Where the cursor's ray meets the plane through `point` that faces the camera.
glm::vec3 cursorOnViewPlane(const render::Camera& camera, glm::vec2 size, glm::vec2 cursor, const glm::vec3& point);
// The viewport pixel (y down) of a world point.
glm::vec2 projectToPixel(const render::Camera& camera, glm::vec2 size, const glm::vec3& point);

// Signed angle (radians) swept from `from` to `to` around `center`, all in pixels with y down;
// counter-clockwise on screen is positive.
float sweptAngle(glm::vec2 center, glm::vec2 from, glm::vec2 to);

// How a rotate drag turns the joint: about the view axis by the angle the cursor sweeps around
// the joint (Blender's R), about one of the joint's own axes the same way, or as a trackball.
enum class RotateMode { View, AxisX, AxisY, AxisZ, Trackball };
const char* rotateModeName(RotateMode m);

class RotateGesture {
 public:
  // `leverPixels`: a drag that starts this close to the joint turns by horizontal motion, since
  // the swept angle needs a lever.
  RotateGesture(const Model& model, const Pose& pose, int node, const render::Camera& camera, glm::vec2 size,
                glm::vec2 cursor, float leverPixels = 12.0f);
  // The pose for the cursor at `cursor`: the start pose with the joint's rotation changed.
  // `snapDegrees` > 0: the angle in steps of it (Ctrl); `typedDegrees`: the angle typed while
  // dragging, instead of the cursor's (the trackball has none).
  Pose update(glm::vec2 cursor, RotateMode mode, float snapDegrees = 0, std::optional<float> typedDegrees = {});
  // The axis modes turn about the world's X, Y, Z instead of the joint's own.
  void useWorldAxes(bool world) { worldAxes_ = world; }
  const Pose& startPose() const { return start_; }
  int node() const { return node_; }
  float angleDegrees() const { return glm::degrees(shown_); }
  RotateMode lastMode() const { return mode_; }
  // The world axis a mode turns about (the joint's own axes at the start, or the line of sight).
  glm::vec3 axis(RotateMode mode) const;
  glm::vec3 jointPosition() const { return jointPosition_; }

 private:
  Pose start_;
  int node_;
  render::Camera camera_;
  glm::vec2 size_, jointPixel_, startCursor_, lastCursor_;
  glm::vec3 jointPosition_;
  glm::quat parentWorld_{1, 0, 0, 0}, jointWorld_{1, 0, 0, 0};
  float angle_ = 0;  // accumulated swept angle, so turning past 180 degrees keeps going
  float shown_ = 0;  // the angle of the last update, whichever mode
  float lever_ = 12.0f;
  RotateMode mode_ = RotateMode::View;
  bool worldAxes_ = false;
};

// Moving a joint: its local translation changes so that its world position follows the cursor
// along an axis (the closest point of the axis to the cursor's ray), in a plane (where the ray
// meets it) or in the view plane, from where the press was.
enum class TranslateConstraint { Axis, Plane, View };

class TranslateGesture {
 public:
  // `frame`: the gizmo's axes (the joint's world rotation, or identity for world axes); `axis`
  // names the axis (Axis) or the plane's normal (Plane).
  TranslateGesture(const Model& model, const Pose& pose, int node, const render::Camera& camera, glm::vec2 size,
                   glm::vec2 cursor, TranslateConstraint constraint, int axis, const glm::quat& frame);
  // `snap` > 0: the move in steps of it along each of the frame's axes (Ctrl); `typed`: the
  // distance along the axis typed while dragging (Axis only), instead of the cursor's.
  Pose update(glm::vec2 cursor, float snap = 0, std::optional<float> typed = {});
  const Pose& startPose() const { return start_; }
  int node() const { return node_; }
  glm::vec3 offset() const { return offset_; }  // world, of the last update

 private:
  // Where the cursor's ray meets the constraint (a parameter along the axis, a point on the plane).
  std::optional<glm::vec3> grab(glm::vec2 cursor) const;
  Pose start_;
  int node_;
  render::Camera camera_;
  glm::vec2 size_;
  TranslateConstraint constraint_;
  int axis_;
  glm::mat3 frame_{1.0f};
  glm::vec3 jointPosition_{0.0f}, offset_{0.0f};
  std::optional<glm::vec3> pressed_;
  glm::mat3 worldToParent_{1.0f};  // the parent's world matrix inverted (its scale included)
};

// Scaling a joint along one of its own axes or uniformly: the factor follows the cursor's
// motion along the axis on screen (the axis handle's length doubles it), or horizontally.
class ScaleGesture {
 public:
  // `axis` -1: uniform.
  ScaleGesture(const Model& model, const Pose& pose, int node, const render::Camera& camera, glm::vec2 size,
               glm::vec2 cursor, int axis, float handlePixels);
  // `snap` > 0: the factor in steps of it (Ctrl); `typed`: the factor typed while dragging.
  Pose update(glm::vec2 cursor, float snap = 0, std::optional<float> typed = {});
  const Pose& startPose() const { return start_; }
  int node() const { return node_; }
  float factor() const { return factor_; }

 private:
  Pose start_;
  int node_;
  int axis_;
  glm::vec2 pressed_;
  glm::vec2 direction_{1.0f, 0.0f};  // on screen, unit
  float length_;                     // pixels of motion that double the scale
  float factor_ = 1;
};

// Dragging a joint as an end effector: its ancestors follow by CCD inverse kinematics toward
// the point under the cursor on the view plane through the joint.
// With `ik`, the joints' limits hold and a chain of two (a limb) is placed by the analytic
// solver toward the effector's pole, when it has one (rig/two_bone_ik.h).
class IkGesture {
 public:
  IkGesture(const Model& model, const Pose& pose, int node, const render::Camera& camera, glm::vec2 size,
            const IkSetup* ik = nullptr);
  Pose update(const Model& model, glm::vec2 cursor, int chainLength, IkResult* result = nullptr);
  const Pose& startPose() const { return start_; }
  int node() const { return node_; }

 private:
  Pose start_;
  int node_;
  render::Camera camera_;
  glm::vec2 size_;
  glm::vec3 jointPosition_;
  const IkSetup* ik_ = nullptr;  // the viewer's, which outlives the drag
};

// local' such that the node's world rotation becomes worldDelta * (its world rotation):
// inverse(parentWorld) * worldDelta * parentWorld * local.
glm::quat rotateInWorld(const glm::quat& parentWorld, const glm::quat& local, const glm::quat& worldDelta);

}  // namespace skin::app
