#include "app/joint_drag.h"

#include <cmath>

#include "core/rig/two_bone_ik.h"

namespace skin::app {
namespace {

float aspectOf(glm::vec2 size) { return size.y > 0 ? size.x / size.y : 1.0f; }

}  // namespace

Ray cursorRay(const render::Camera& camera, glm::vec2 size, glm::vec2 cursor) {
  const glm::mat4 inv = glm::inverse(camera.projection(aspectOf(size)) * camera.view());
  const glm::vec2 ndc(2.0f * cursor.x / std::max(size.x, 1.0f) - 1.0f, 1.0f - 2.0f * cursor.y / std::max(size.y, 1.0f));
  glm::vec4 nearP = inv * glm::vec4(ndc, -1.0f, 1.0f), farP = inv * glm::vec4(ndc, 1.0f, 1.0f);
  Ray r;
  r.origin = glm::vec3(nearP) / nearP.w;
  r.direction = glm::normalize(glm::vec3(farP) / farP.w - r.origin);
  return r;
}

glm::vec3 cursorOnViewPlane(const render::Camera& camera, glm::vec2 size, glm::vec2 cursor, const glm::vec3& point) {
  const Ray r = cursorRay(camera, size, cursor);
  const glm::vec3 normal = glm::normalize(camera.eye() - camera.target);
  const float denom = glm::dot(r.direction, normal);
  if (std::abs(denom) < 1e-8f) return point;
  return r.origin + r.direction * (glm::dot(point - r.origin, normal) / denom);
}

glm::vec2 projectToPixel(const render::Camera& camera, glm::vec2 size, const glm::vec3& point) {
  glm::vec4 clip = camera.projection(aspectOf(size)) * camera.view() * glm::vec4(point, 1.0f);
  if (std::abs(clip.w) < 1e-12f) return glm::vec2(-1e9f);
  glm::vec2 ndc = glm::vec2(clip) / clip.w;
  return {(ndc.x * 0.5f + 0.5f) * size.x, (0.5f - 0.5f * ndc.y) * size.y};
}

float sweptAngle(glm::vec2 center, glm::vec2 from, glm::vec2 to) {
  // Flip y so that counter-clockwise as seen on screen comes out positive.
  const glm::vec2 a(from.x - center.x, center.y - from.y), b(to.x - center.x, center.y - to.y);
  if (glm::length(a) < 1e-3f || glm::length(b) < 1e-3f) return 0.0f;
  return std::atan2(a.x * b.y - a.y * b.x, glm::dot(a, b));
}

const char* rotateModeName(RotateMode m) {
  switch (m) {
    case RotateMode::View: return "view axis";
    case RotateMode::AxisX: return "joint X";
    case RotateMode::AxisY: return "joint Y";
    case RotateMode::AxisZ: return "joint Z";
    case RotateMode::Trackball: return "trackball";
  }
  return "";
}

glm::quat rotateInWorld(const glm::quat& parentWorld, const glm::quat& local, const glm::quat& worldDelta) {
  return glm::normalize(glm::inverse(parentWorld) * worldDelta * parentWorld * local);
}

RotateGesture::RotateGesture(const Model& model, const Pose& pose, int node, const render::Camera& camera,
                             glm::vec2 size, glm::vec2 cursor, float leverPixels)
    : start_(pose), node_(node), camera_(camera), size_(size), startCursor_(cursor), lastCursor_(cursor),
      lever_(leverPixels) {
  const auto world = worldTransforms(model, pose);
  jointPosition_ = glm::vec3(world[node][3]);
  jointWorld_ = decompose(world[node]).rotation;
  const int parent = model.nodes[node].parent;
  if (parent >= 0) parentWorld_ = decompose(world[parent]).rotation;
  jointPixel_ = projectToPixel(camera, size, jointPosition_);
}

Pose RotateGesture::update(glm::vec2 cursor, RotateMode mode, float snapDegrees, std::optional<float> typedDegrees) {
  // The swept angle needs a lever: from (almost) the joint itself, horizontal motion turns.
  if (glm::length(startCursor_ - jointPixel_) < lever_) angle_ = -(cursor.x - startCursor_.x) * 0.01f;
  else angle_ += sweptAngle(jointPixel_, lastCursor_, cursor);
  lastCursor_ = cursor;
  mode_ = mode;
  const glm::vec3 toViewer = glm::normalize(camera_.eye() - jointPosition_);
  glm::quat delta(1, 0, 0, 0);
  // The cursor's angle keeps accumulating underneath, so letting go of Ctrl or clearing the
  // typed value goes back to where the cursor is.
  float angle = angle_;
  if (snapDegrees > 0) angle = glm::radians(snapDegrees) * std::round(angle / glm::radians(snapDegrees));
  if (typedDegrees) angle = glm::radians(*typedDegrees);
  shown_ = angle;
  if (mode == RotateMode::View) {
    delta = glm::angleAxis(angle, toViewer);
  } else if (mode == RotateMode::Trackball) {
    // Drag right turns the front toward the right (about the view's up), drag down turns it
    // down (about the view's right): about 0.6 degrees per pixel. The axes come from the view
    // matrix, which stays defined looking straight down.
    const glm::mat4 view = camera_.view();
    const glm::vec3 right(view[0][0], view[1][0], view[2][0]), up(view[0][1], view[1][1], view[2][1]);
    const glm::vec2 d = cursor - startCursor_;
    const float length = glm::length(d);
    shown_ = length * 0.01f;
    if (snapDegrees > 0) shown_ = glm::radians(snapDegrees) * std::round(shown_ / glm::radians(snapDegrees));
    if (length > 1e-3f) delta = glm::angleAxis(shown_, glm::normalize(up * d.x + right * d.y));
  } else {
    const glm::vec3 a = axis(mode);
    // Seen from behind the axis, a counter-clockwise sweep is a negative turn about it; a typed
    // angle is about the axis as it is (right-handed), whichever way it faces.
    const float sign = typedDegrees || glm::dot(a, toViewer) >= 0 ? 1.0f : -1.0f;
    delta = glm::angleAxis(sign * angle, a);
  }
  Pose p = start_;
  setRotation(p, node_, rotateInWorld(parentWorld_, start_.local[node_].rotation, delta));
  return p;
}

glm::vec3 RotateGesture::axis(RotateMode mode) const {
  if (mode == RotateMode::AxisX || mode == RotateMode::AxisY || mode == RotateMode::AxisZ) {
    glm::vec3 e(0.0f);
    e[mode == RotateMode::AxisX ? 0 : mode == RotateMode::AxisY ? 1 : 2] = 1.0f;
    return worldAxes_ ? e : glm::normalize(jointWorld_ * e);
  }
  return glm::normalize(camera_.eye() - jointPosition_);
}

IkGesture::IkGesture(const Model& model, const Pose& pose, int node, const render::Camera& camera, glm::vec2 size,
                     const IkSetup* ik)
    : start_(pose), node_(node), camera_(camera), size_(size), ik_(ik) {
  jointPosition_ = glm::vec3(worldTransforms(model, pose)[node][3]);
}

Pose IkGesture::update(const Model& model, glm::vec2 cursor, int chainLength, IkResult* result) {
  const glm::vec3 target = cursorOnViewPlane(camera_, size_, cursor, jointPosition_);
  if (chainLength == 2 && ik_) {
    // A limb: placed in one step, the elbow toward its pole (or in its current plane).
    Pose p = start_;
    TwoBoneOptions o;
    o.limits = &ik_->limits;
    if (auto pole = ik_->poles.find(node_); pole != ik_->poles.end()) o.pole = pole->second;
    if (auto solved = solveTwoBone(model, p, node_, target, o)) {
      // The solver keeps the middle joint's limit; the root turns freely to aim, so its own
      // limit (a shoulder's cone) is applied after, short of the target if need be.
      ik_->limits.clampPose(model, p);
      if (result) *result = IkResult{glm::length(glm::vec3(worldTransforms(model, p)[node_][3]) - target), 1, 2};
      return p;
    }
    // No grandparent, a bone of no length: CCD, which takes what chain there is.
  }
  Pose p = start_;
  IkOptions o;
  o.chainLength = chainLength;
  o.iterations = 24;
  if (ik_) o.limits = &ik_->limits;
  IkResult r = solveCcd(model, p, node_, target, o);
  if (result) *result = r;
  return p;
}

namespace {

float snapped(float value, float step) { return step > 0 ? step * std::round(value / step) : value; }

}  // namespace

TranslateGesture::TranslateGesture(const Model& model, const Pose& pose, int node, const render::Camera& camera,
                                   glm::vec2 size, glm::vec2 cursor, TranslateConstraint constraint, int axis,
                                   const glm::quat& frame)
    : start_(pose), node_(node), camera_(camera), size_(size), constraint_(constraint), axis_(axis),
      frame_(glm::mat3_cast(frame)) {
  const auto world = worldTransforms(model, pose);
  jointPosition_ = glm::vec3(world[node][3]);
  const int parent = model.nodes[node].parent;
  if (parent >= 0) {
    const glm::mat3 parentWorld(world[parent]);
    // A parent scaled to nothing has no inverse: the joint cannot be moved through it.
    if (std::abs(glm::determinant(parentWorld)) > 1e-12f) worldToParent_ = glm::inverse(parentWorld);
    else worldToParent_ = glm::mat3(0.0f);
  }
  pressed_ = grab(cursor);
}

std::optional<glm::vec3> TranslateGesture::grab(glm::vec2 cursor) const {
  const Ray r = cursorRay(camera_, size_, cursor);
  if (constraint_ == TranslateConstraint::View) return cursorOnViewPlane(camera_, size_, cursor, jointPosition_);
  const glm::vec3 a = frame_[std::clamp(axis_, 0, 2)];
  if (constraint_ == TranslateConstraint::Axis) {
    // The point of the axis line nearest the ray (the two lines' common perpendicular).
    const glm::vec3 w = jointPosition_ - r.origin;
    const float b = glm::dot(a, r.direction);
    const float denom = 1.0f - b * b;
    if (denom < 1e-6f) return std::nullopt;  // the axis along the line of sight
    const float t = (b * glm::dot(r.direction, w) - glm::dot(a, w)) / denom;
    return jointPosition_ + t * a;
  }
  const float facing = glm::dot(r.direction, a);
  if (std::abs(facing) < 1e-6f) return std::nullopt;  // the plane seen edge-on
  const float s = glm::dot(jointPosition_ - r.origin, a) / facing;
  if (s < 0) return std::nullopt;  // behind the eye
  return r.origin + s * r.direction;
}

Pose TranslateGesture::update(glm::vec2 cursor, float snap, std::optional<float> typed) {
  const std::optional<glm::vec3> now = grab(cursor);
  glm::vec3 offset = pressed_ && now ? *now - *pressed_ : offset_;
  // In the frame's axes, where snapping and typing are meant.
  glm::vec3 inFrame = glm::transpose(frame_) * offset;
  if (constraint_ == TranslateConstraint::View) inFrame = offset;  // the view plane snaps to the world grid
  for (int i = 0; i < 3; ++i) inFrame[i] = snapped(inFrame[i], snap);
  if (typed && constraint_ == TranslateConstraint::Axis) inFrame = glm::vec3(0.0f), inFrame[axis_] = *typed;
  offset_ = constraint_ == TranslateConstraint::View ? inFrame : frame_ * inFrame;
  Pose p = start_;
  Trs t = p.local[node_];
  t.translation = start_.local[node_].translation + worldToParent_ * offset_;
  setLocal(p, node_, t);
  return p;
}

ScaleGesture::ScaleGesture(const Model& model, const Pose& pose, int node, const render::Camera& camera, glm::vec2 size,
                           glm::vec2 cursor, int axis, float handlePixels)
    : start_(pose), node_(node), axis_(axis), pressed_(cursor), length_(std::max(handlePixels, 1.0f)) {
  if (axis < 0 || axis > 2) return;  // uniform: horizontal motion
  const auto world = worldTransforms(model, pose);
  const glm::vec3 p(world[node][3]);
  glm::vec3 e(0.0f);
  e[axis] = 1.0f;
  const glm::vec3 a = glm::normalize(decompose(world[node]).rotation * e);
  const glm::vec2 from = projectToPixel(camera, size, p);
  const glm::vec2 along = projectToPixel(camera, size, p + a * (0.1f * glm::length(camera.eye() - p))) - from;
  if (glm::length(along) > 1e-3f) direction_ = glm::normalize(along);
}

Pose ScaleGesture::update(glm::vec2 cursor, float snap, std::optional<float> typed) {
  float f = 1.0f + glm::dot(cursor - pressed_, direction_) / length_;
  f = snapped(f, snap);
  if (typed) f = *typed;
  // Never through zero: a joint scaled to nothing (or inside out) cannot be scaled back.
  factor_ = std::max(f, 0.01f);
  Pose p = start_;
  Trs t = p.local[node_];
  if (axis_ >= 0 && axis_ <= 2) t.scale[axis_] *= factor_;
  else t.scale *= factor_;
  setLocal(p, node_, t);
  return p;
}

}  // namespace skin::app
