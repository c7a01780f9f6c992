#include "core/gltf/animation_import.h"

#include <algorithm>
#include <cmath>
#include <tiny_gltf.h>

#include "core/gltf/accessor_reader.h"
#include "core/util/text.h"

namespace skin::gltf {
namespace {

template <class T>
std::string where(const char* a, T i) {
  return std::string(a) + "[" + std::to_string(i) + "]";
}

}  // namespace

// ---- animations: a broken animation is dropped with a warning, the model still loads.
std::string readAnimations(const tinygltf::Model& g, Model& out, const std::function<void(const std::string&)>& warn) {
  std::string error;
  auto floats = [&](const std::string& w, int acc, std::vector<float>& v) {
    if (auto e = readFloats(g, acc, v); !e.empty()) {
      error = w + ": " + e;
      return false;
    }
    for (float& x : v)
      if (!std::isfinite(x)) x = 0.0f;  // warned about by validation
    return true;
  };
  for (size_t ai = 0; ai < g.animations.size(); ++ai) {
    const auto& ga = g.animations[ai];
    std::string w = where("animations", ai);
    Animation a;
    a.name = ga.name;
    a.fileIndex = static_cast<int>(ai);
    std::string problem;
    for (size_t si = 0; si < ga.samplers.size() && problem.empty(); ++si) {
      const auto& gs = ga.samplers[si];
      std::string sw = w + ".samplers[" + std::to_string(si) + "]";
      AnimSampler s;
      s.interpolation = gs.interpolation == "STEP"          ? Interpolation::Step
                        : gs.interpolation == "CUBICSPLINE" ? Interpolation::CubicSpline
                                                            : Interpolation::Linear;
      if (!floats(sw + ".input", gs.input, s.times) || !floats(sw + ".output", gs.output, s.values)) return error;
      for (size_t k = 1; k < s.times.size(); ++k)
        if (!(s.times[k] > s.times[k - 1])) {
          problem = sw + ".input: key " + std::to_string(k) + " at " + formatG9(s.times[k]) +
                    " s does not come after key " + std::to_string(k - 1) + " at " + formatG9(s.times[k - 1]) + " s";
          break;
        }
      if (!s.times.empty() && s.times[0] < 0)
        warn(sw + ".input: negative key time " + formatG9(s.times[0]) + " s");
      const size_t keys = s.times.size() * (s.interpolation == Interpolation::CubicSpline ? 3 : 1);
      s.width = keys ? static_cast<int>(s.values.size() / keys) : 0;
      a.samplers.push_back(std::move(s));
    }
    if (problem.empty())
      for (const auto& gc : ga.channels) {
        if (gc.target_node < 0) continue;
        AnimChannel c;
        c.node = gc.target_node;
        c.sampler = gc.sampler;
        c.path = gc.target_path == "translation" ? AnimPath::Translation
                 : gc.target_path == "rotation"  ? AnimPath::Rotation
                 : gc.target_path == "scale"     ? AnimPath::Scale
                                                 : AnimPath::Weights;
        const auto& s = a.samplers[c.sampler];
        int want = c.path == AnimPath::Rotation ? 4 : c.path == AnimPath::Weights ? s.width : 3;
        if (s.width != want) {
          problem = w + ".channels: sampler " + std::to_string(c.sampler) + " has the wrong width";
          break;
        }
        if (c.path == AnimPath::Rotation) {
          size_t off = 0;
          for (size_t k = 0; k + 3 < s.values.size(); k += 4) {
            float l = std::sqrt(s.values[k] * s.values[k] + s.values[k + 1] * s.values[k + 1] +
                                s.values[k + 2] * s.values[k + 2] + s.values[k + 3] * s.values[k + 3]);
            if (std::abs(l - 1.0f) > 1e-3f && s.interpolation != Interpolation::CubicSpline) ++off;
          }
          if (off)
            warn(w + ".samplers[" + std::to_string(c.sampler) + "].output: " + std::to_string(off) +
                 " rotations are not unit quaternions (normalized when sampled)");
        }
        a.channels.push_back(c);
      }
    if (!problem.empty()) {
      warn(problem + "; animation " + std::to_string(ai) + " dropped");
      continue;
    }
    bool first = true;
    for (const auto& c : a.channels) {
      const auto& t = a.samplers[c.sampler].times;
      if (t.empty()) continue;
      a.start = first ? t.front() : std::min(a.start, t.front());
      a.end = first ? t.back() : std::max(a.end, t.back());
      first = false;
    }
    out.animations.push_back(std::move(a));
  }
  return {};
}

}  // namespace skin::gltf
