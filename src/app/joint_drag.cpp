#include "app/joint_drag.h"

#include <cmath>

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

Pose RotateGesture::update(glm::vec2 cursor, RotateMode mode) {
  // The swept angle needs a lever: from (almost) the joint itself, horizontal motion turns.
  if (glm::length(startCursor_ - jointPixel_) < lever_) angle_ = -(cursor.x - startCursor_.x) * 0.01f;
  else angle_ += sweptAngle(jointPixel_, lastCursor_, cursor);
  lastCursor_ = cursor;
  mode_ = mode;
  const glm::vec3 toViewer = glm::normalize(camera_.eye() - jointPosition_);
  glm::quat delta(1, 0, 0, 0);
  shown_ = angle_;
  if (mode == RotateMode::View) {
    delta = glm::angleAxis(angle_, toViewer);
  } else if (mode == RotateMode::Trackball) {
    // Drag right turns the front toward the right (about the view's up), drag down turns it
    // down (about the view's right): about 0.6 degrees per pixel. The axes come from the view
    // matrix, which stays defined looking straight down.
    const glm::mat4 view = camera_.view();
    const glm::vec3 right(view[0][0], view[1][0], view[2][0]), up(view[0][1], view[1][1], view[2][1]);
    const glm::vec2 d = cursor - startCursor_;
    const float length = glm::length(d);
    shown_ = length * 0.01f;
    if (length > 1e-3f) delta = glm::angleAxis(shown_, glm::normalize(up * d.x + right * d.y));
  } else {
    const int i = mode == RotateMode::AxisX ? 0 : mode == RotateMode::AxisY ? 1 : 2;
    glm::vec3 e(0.0f);
    e[i] = 1.0f;
    const glm::vec3 axis = glm::normalize(jointWorld_ * e);
    // Seen from behind the axis, a counter-clockwise sweep is a negative turn about it.
    delta = glm::angleAxis(glm::dot(axis, toViewer) >= 0 ? angle_ : -angle_, axis);
  }
  Pose p = start_;
  setRotation(p, node_, rotateInWorld(parentWorld_, start_.local[node_].rotation, delta));
  return p;
}

glm::vec3 RotateGesture::axis(RotateMode mode) const {
  if (mode == RotateMode::AxisX || mode == RotateMode::AxisY || mode == RotateMode::AxisZ) {
    glm::vec3 e(0.0f);
    e[mode == RotateMode::AxisX ? 0 : mode == RotateMode::AxisY ? 1 : 2] = 1.0f;
    return glm::normalize(jointWorld_ * e);
  }
  return glm::normalize(camera_.eye() - jointPosition_);
}

IkGesture::IkGesture(const Model& model, const Pose& pose, int node, const render::Camera& camera, glm::vec2 size)
    : start_(pose), node_(node), camera_(camera), size_(size) {
  jointPosition_ = glm::vec3(worldTransforms(model, pose)[node][3]);
}

Pose IkGesture::update(const Model& model, glm::vec2 cursor, int chainLength, IkResult* result) {
  Pose p = start_;
  IkOptions o;
  o.chainLength = chainLength;
  o.iterations = 24;
  const glm::vec3 target = cursorOnViewPlane(camera_, size_, cursor, jointPosition_);
  IkResult r = solveCcd(model, p, node_, target, o);
  if (result) *result = r;
  return p;
}

}  // namespace skin::app
