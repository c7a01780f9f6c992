#include "app/gizmo.h"

#include <algorithm>
#include <cmath>

#include "app/joint_drag.h"

namespace skin::app {
namespace {

struct PartName {
  GizmoPart part;
  const char* name;
  int axis;
};

const PartName kParts[] = {
    {GizmoPart::None, "none", -1},         {GizmoPart::ViewRing, "ring", -1},      {GizmoPart::Trackball, "trackball", -1},
    {GizmoPart::RingX, "ring-x", 0},       {GizmoPart::RingY, "ring-y", 1},        {GizmoPart::RingZ, "ring-z", 2},
    {GizmoPart::ArrowX, "arrow-x", 0},     {GizmoPart::ArrowY, "arrow-y", 1},      {GizmoPart::ArrowZ, "arrow-z", 2},
    {GizmoPart::PlaneYZ, "plane-yz", 0},   {GizmoPart::PlaneXZ, "plane-xz", 1},    {GizmoPart::PlaneXY, "plane-xy", 2},
    {GizmoPart::Free, "free", -1},         {GizmoPart::ScaleX, "scale-x", 0},      {GizmoPart::ScaleY, "scale-y", 1},
    {GizmoPart::ScaleZ, "scale-z", 2},     {GizmoPart::ScaleUniform, "scale", -1},
};

const PartName& entry(GizmoPart p) {
  for (const auto& e : kParts)
    if (e.part == p) return e;
  return kParts[0];
}

GizmoPart ofAxis(GizmoPart first, int axis) { return static_cast<GizmoPart>(static_cast<int>(first) + axis); }

float distanceToSegment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 ab = b - a;
  const float len2 = glm::dot(ab, ab);
  const float t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + t * ab));
}

bool insideQuad(glm::vec2 p, const std::array<glm::vec2, 4>& q) {
  // Convex either way round: the point is on the same side of every edge.
  int sign = 0;
  for (int i = 0; i < 4; ++i) {
    const glm::vec2 e = q[(i + 1) % 4] - q[i], d = p - q[i];
    const float c = e.x * d.y - e.y * d.x;
    const int s = c > 0 ? 1 : c < 0 ? -1 : 0;
    if (s == 0) continue;
    if (sign == 0) sign = s;
    else if (s != sign) return false;
  }
  return true;
}

// Fraction of the radius where the axis rings lie, inside the view ring (as in Blender), so
// the two never coincide at the ellipses' ends.
constexpr float kAxisRing = 0.8f;
constexpr int kRingPoints = 64;

}  // namespace

const char* gizmoSpaceName(GizmoSpace s) { return s == GizmoSpace::Local ? "local" : "world"; }
const char* gizmoPartName(GizmoPart p) { return entry(p).name; }
int gizmoAxis(GizmoPart p) { return entry(p).axis; }

std::optional<GizmoPart> gizmoPartNamed(const std::string& name) {
  for (const auto& e : kParts)
    if (name == e.name) return e.part;
  return std::nullopt;
}

GizmoShape gizmoShape(GizmoTool tool, const render::Camera& camera, glm::vec2 viewportPos, glm::vec2 size,
                      const glm::vec3& position, const glm::quat& frame, float uiScale, GizmoStyle style) {
  GizmoShape g;
  g.tool = tool;
  g.scale = uiScale;
  style.radius *= uiScale;
  style.ringHalfWidth *= uiScale;
  style.handle *= uiScale;
  style.centre *= uiScale;
  g.style = style;
  auto pixel = [&](const glm::vec3& p) { return viewportPos + projectToPixel(camera, size, p); };
  g.centre = pixel(position);
  for (int i = 0; i < 3; ++i) {
    glm::vec3 e(0.0f);
    e[i] = 1.0f;
    g.axes[i] = glm::normalize(frame * e);
  }
  // World units per pixel at the joint's depth: the handles keep their size on screen.
  const glm::vec3 eye = camera.eye();
  const glm::vec3 forward = glm::normalize(camera.target - eye);
  const float depth = std::max(glm::dot(position - eye, forward), camera.nearPlane);
  const float perPixel = 2.0f * depth * std::tan(glm::radians(camera.fovyDegrees) * 0.5f) / std::max(size.y, 1.0f);
  const float length = style.radius * perPixel;
  const glm::vec3 toViewer = glm::normalize(eye - position);
  for (int i = 0; i < 3; ++i) {
    const glm::vec3 a = g.axes[(i + 1) % 3], b = g.axes[(i + 2) % 3];
    if (tool == GizmoTool::Rotate) {
      for (int k = 0; k < kRingPoints; ++k) {
        const float t = 6.2831853f * static_cast<float>(k) / kRingPoints;
        const glm::vec3 offset = kAxisRing * length * (std::cos(t) * a + std::sin(t) * b);
        g.rings[i].push_back(pixel(position + offset));
        g.ringFront[i].push_back(glm::dot(offset, toViewer) >= -1e-6f * length);
      }
    } else {
      g.axisEnd[i] = pixel(position + length * g.axes[i]);
      // An axis seen end-on has no direction on screen to drag along.
      g.axisShown[i] = glm::length(g.axisEnd[i] - g.centre) > 0.2f * style.radius;
      if (tool == GizmoTool::Translate) {
        const float lo = 0.25f * length, hi = 0.45f * length;
        g.plane[i] = {pixel(position + lo * a + lo * b), pixel(position + hi * a + lo * b), pixel(position + hi * a + hi * b),
                      pixel(position + lo * a + hi * b)};
        // A plane seen edge-on is a line: nothing to grab.
        g.planeShown[i] = std::abs(glm::dot(g.axes[i], toViewer)) > 0.2f;
      }
    }
  }
  return g;
}

GizmoPart gizmoPartAt(const GizmoShape& g, glm::vec2 cursor) {
  const float grab = g.style.ringHalfWidth;
  const float fromCentre = glm::length(cursor - g.centre);
  GizmoPart best = GizmoPart::None;
  float bestDistance = 1e30f;
  auto consider = [&](GizmoPart p, float d) {
    if (d < bestDistance) best = p, bestDistance = d;
  };
  if (g.tool == GizmoTool::Rotate) {
    for (int i = 0; i < 3; ++i) {
      const auto& ring = g.rings[i];
      float front = 1e30f, back = 1e30f;
      for (size_t k = 0; k < ring.size(); ++k) {
        const size_t n = (k + 1) % ring.size();
        float& nearest = g.ringFront[i][k] && g.ringFront[i][n] ? front : back;
        nearest = std::min(nearest, distanceToSegment(cursor, ring[k], ring[n]));
      }
      // The near half wins over the far half where they cross on screen.
      const float d = std::min(front, back + 0.5f * grab);
      if (d <= grab) consider(ofAxis(GizmoPart::RingX, i), d);
    }
    if (best != GizmoPart::None) return best;
    if (std::abs(fromCentre - g.style.radius) <= grab) return GizmoPart::ViewRing;
    if (fromCentre < g.style.radius - grab) return GizmoPart::Trackball;
    return GizmoPart::None;
  }
  const GizmoPart first = g.tool == GizmoTool::Translate ? GizmoPart::ArrowX : GizmoPart::ScaleX;
  if (fromCentre <= g.style.centre) return g.tool == GizmoTool::Translate ? GizmoPart::Free : GizmoPart::ScaleUniform;
  for (int i = 0; i < 3; ++i) {
    if (!g.axisShown[i]) continue;
    // The shaft from the centre disc's edge to the tip, and the tip's head (arrow or box).
    const float d = std::min(distanceToSegment(cursor, g.centre, g.axisEnd[i]), glm::length(cursor - g.axisEnd[i]) - g.style.handle);
    if (d <= std::max(g.style.handle, 0.6f * grab)) consider(ofAxis(first, i), std::max(d, 0.0f));
  }
  if (g.tool == GizmoTool::Translate)
    for (int i = 0; i < 3; ++i)
      if (g.planeShown[i] && insideQuad(cursor, g.plane[i])) consider(ofAxis(GizmoPart::PlaneYZ, i), 0.5f);
  return best;
}

std::optional<glm::vec2> gizmoAnchor(const GizmoShape& g, GizmoPart part) {
  const int axis = gizmoAxis(part);
  switch (part) {
    case GizmoPart::None: return std::nullopt;
    case GizmoPart::ViewRing:
      if (g.tool != GizmoTool::Rotate) return std::nullopt;
      return g.centre + glm::vec2(0.0f, -g.style.radius);  // the top of the ring
    case GizmoPart::Trackball: {
      if (g.tool != GizmoTool::Rotate) return std::nullopt;
      // Inside the view ring, clear of the axis rings (which may cross the middle edge-on):
      // the first such point going out from the centre.
      for (float r = 0; r < g.style.radius; r += 0.05f * g.style.radius)
        for (int k = 0; k < 16; ++k) {
          const float a = 6.2831853f * static_cast<float>(k) / 16.0f;
          const glm::vec2 p = g.centre + r * glm::vec2(std::cos(a), std::sin(a));
          if (gizmoPartAt(g, p) == GizmoPart::Trackball) return p;
        }
      return std::nullopt;
    }
    case GizmoPart::Free:
    case GizmoPart::ScaleUniform:
      if (g.tool != (part == GizmoPart::Free ? GizmoTool::Translate : GizmoTool::Scale)) return std::nullopt;
      return g.centre;
    case GizmoPart::RingX:
    case GizmoPart::RingY:
    case GizmoPart::RingZ: {
      if (g.tool != GizmoTool::Rotate) return std::nullopt;
      // The front point farthest from the centre: where the ring is widest and clear of the others.
      const auto& ring = g.rings[axis];
      std::optional<glm::vec2> best;
      float far = -1;
      for (size_t k = 0; k < ring.size(); ++k)
        if (g.ringFront[axis][k] && glm::length(ring[k] - g.centre) > far && gizmoPartAt(g, ring[k]) == part) {
          far = glm::length(ring[k] - g.centre);
          best = ring[k];
        }
      return best;
    }
    case GizmoPart::PlaneYZ:
    case GizmoPart::PlaneXZ:
    case GizmoPart::PlaneXY: {
      if (g.tool != GizmoTool::Translate || !g.planeShown[axis]) return std::nullopt;
      const auto& q = g.plane[axis];
      return 0.25f * (q[0] + q[1] + q[2] + q[3]);
    }
    default: {
      const bool translate = part >= GizmoPart::ArrowX && part <= GizmoPart::ArrowZ;
      if (g.tool != (translate ? GizmoTool::Translate : GizmoTool::Scale) || !g.axisShown[axis]) return std::nullopt;
      // Near the tip, on the shaft (the tip itself may overlap a plane square).
      return g.centre + 0.85f * (g.axisEnd[axis] - g.centre);
    }
  }
}

}  // namespace skin::app
