#include "core/motion/bvh_units.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "core/util/text.h"

namespace skin {

namespace {

struct Unit {
  const char* name;
  double metres;
};

// CMU's FAQ (mocap.cs.cmu.edu): ASF lengths are in "1/0.45 inches"; the BVH conversions keep them.
constexpr Unit kUnits[] = {
    {"metres", 1.0},     {"centimetres", 0.01}, {"millimetres", 0.001},
    {"inches", 0.0254},  {"feet", 0.3048},      {"CMU units, 1/0.45 inch = 5.64 cm", 0.0254 / 0.45},
};

constexpr double kHumanMin = 1.0, kHumanMax = 2.2, kHumanTypical = 1.7;

std::string metresText(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f m", m);
  return buf;
}

}  // namespace

double bvhRestHeight(const BvhMotion& motion) {
  if (motion.joints.empty()) return 0.0;
  std::vector<double> y(motion.joints.size(), 0.0);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (size_t i = 0; i < motion.joints.size(); ++i) {
    const BvhJoint& j = motion.joints[i];
    y[i] = j.offset.y + (j.parent >= 0 ? y[j.parent] : 0.0);
    lo = std::min(lo, y[i]);
    hi = std::max(hi, y[i]);
  }
  const double h = hi - lo;
  return std::isfinite(h) ? h : 0.0;
}

BvhUnits detectUnits(const BvhMotion& motion) {
  BvhUnits u;
  u.height = bvhRestHeight(motion);
  const std::string tall = "skeleton " + formatG9(std::round(u.height * 1000) / 1000) + " units tall";
  if (!(u.height > 0)) {
    u.scale = 1.0;
    u.assumed = "metres (the rest skeleton has no height to judge by)";
    return u;
  }
  const Unit* best = nullptr;
  const Unit* bestAny = nullptr;
  auto distance = [&](const Unit& unit) { return std::abs(std::log(u.height * unit.metres / kHumanTypical)); };
  for (const Unit& unit : kUnits) {
    const double m = u.height * unit.metres;
    if (!bestAny || distance(unit) < distance(*bestAny)) bestAny = &unit;
    if (m >= kHumanMin && m <= kHumanMax && (!best || distance(unit) < distance(*best))) best = &unit;
  }
  if (best) {
    u.scale = best->metres;
    u.assumed = std::string(best->name) + " (" + tall + ": " + metresText(u.height * u.scale) + ")";
  } else {
    u.scale = bestAny->metres;
    u.assumed = std::string(bestAny->name) + " (" + tall + ": " + metresText(u.height * u.scale) +
                "; no unit makes it 1 to 2.2 m tall, so it may not be a human: give a scale)";
  }
  return u;
}

BvhUnits givenUnits(const BvhMotion& motion, double scale) {
  BvhUnits u;
  u.height = bvhRestHeight(motion);
  u.scale = scale;
  u.assumed = "given scale " + formatG9(scale) + " m per unit (skeleton " + metresText(u.height * scale) + " tall)";
  return u;
}

}  // namespace skin
