#include "core/motion/retarget_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "core/motion/humanoid.h"

namespace skin {
namespace retargeting {

void measureReport(const Model& source, const Model& target, const Pairing& pairing, const SolvedFrames& solved,
                   RetargetReport& report) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const int frames = solved.frames;
  const auto& joints = pairing.joints;
  double limbSum = 0, limbMax = 0;
  long limbCount = 0;
  for (const DrivenJoint& d : joints) {
    if (d.sDir < 0) continue;
    JointDirectionError e{d.bone, source.nodes[d.s].name, target.nodes[d.t].name, 0, 0};
    double sum = 0;
    for (int f = 0; f < frames; ++f) {
      const glm::dvec3 ds(pairing.G * (positionOf(solved.sourceAt(f, d.sDir)) - positionOf(solved.sourceAt(f, d.s))));
      const glm::dvec3 dt(positionOf(solved.target[f][d.tDir]) - positionOf(solved.target[f][d.t]));
      const double c = glm::dot(ds, dt) / std::max(glm::length(ds) * glm::length(dt), 1e-30);
      const double deg = std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI;
      sum += deg;
      e.maxDeg = std::max(e.maxDeg, deg);
    }
    e.meanDeg = frames ? sum / frames : 0;
    if (isLimbBone(d.bone)) limbSum += sum, limbCount += frames, limbMax = std::max(limbMax, e.maxDeg);
    report.joints.push_back(e);
  }
  report.limbMeanDeg = limbCount ? limbSum / limbCount : kNaN;
  report.limbMaxDeg = limbCount ? limbMax : kNaN;

  // Planted: the source's foot (else toes) slower than kPlantedSpeed source leg lengths per
  // second (central differences) and within kPlantedHeight leg lengths of its lowest.
  const double sLeg = pairing.sourceLeg, tLeg = pairing.targetLeg, fps = solved.fps;
  const glm::vec3 up = pairing.source.up;
  double skate = 0, sourceSpeed = 0;
  report.plantedFrames = 0;
  for (const char* side : {"left", "right"}) {
    int e = pairing.jointOf(side + std::string("Foot"));
    if (e < 0) e = pairing.jointOf(side + std::string("Toes"));
    if (e < 0 || frames < 3 || !(sLeg > 0)) continue;
    const int s = joints[e].s, t = joints[e].t;
    double low = 1e30;
    for (int f = 0; f < frames; ++f) low = std::min(low, double(glm::dot(positionOf(solved.sourceAt(f, s)), up)));
    for (int f = 1; f + 1 < frames; ++f) {
      const double vs = glm::length(positionOf(solved.sourceAt(f + 1, s)) - positionOf(solved.sourceAt(f - 1, s))) * fps / 2;
      const double h = glm::dot(positionOf(solved.sourceAt(f, s)), up) - low;
      if (vs > RetargetReport::kPlantedSpeed * sLeg || h > RetargetReport::kPlantedHeight * sLeg) continue;
      const double vt = glm::length(positionOf(solved.target[f + 1][t]) - positionOf(solved.target[f - 1][t])) * fps / 2;
      skate += vt / tLeg;
      sourceSpeed += vs / sLeg;
      ++report.plantedFrames;
    }
  }
  report.footSkating = report.plantedFrames ? skate / report.plantedFrames : kNaN;
  report.sourceFootSpeed = report.plantedFrames ? sourceSpeed / report.plantedFrames : kNaN;
}

}  // namespace retargeting

std::string formatReport(const RetargetReport& r) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%-16s %-22s %-26s %9s %9s\n", "bone", "source", "target", "mean deg", "max deg");
  out += line;
  for (const JointDirectionError& e : r.joints) {
    std::snprintf(line, sizeof line, "%-16s %-22s %-26s %9.2f %9.2f\n", e.bone.empty() ? "(custom)" : e.bone.c_str(),
                  e.source.c_str(), e.target.c_str(), e.meanDeg, e.maxDeg);
    out += line;
  }
  std::snprintf(line, sizeof line,
                "frames: %d at %g fps, root motion scale %g; planted foot frames %d, the source's own foot speed "
                "there %.4f leg lengths per second\n",
                r.frames, r.fps, r.scale, r.plantedFrames, r.sourceFootSpeed);
  out += line;
  std::snprintf(line, sizeof line, "limb direction error: mean %.2f deg, max %.2f deg\n", r.limbMeanDeg, r.limbMaxDeg);
  out += line;
  std::snprintf(line, sizeof line, "foot skating: %.4f leg lengths per second\n", r.footSkating);
  out += line;
  return out;
}

}  // namespace skin
