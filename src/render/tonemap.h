#pragma once
// Tone-mapping operators as one table: the View panel, `render --tonemap` and the fragment
// shader (its tonemap() is generated from the GLSL of each entry) all read it.
#include <string>
#include <vector>

namespace skin::render {

struct TonemapOperator {
  std::string id;     // "reinhard": command lines, scripts, settings
  std::string label;  // "Reinhard": the View panel
  // GLSL expression of the linear colour `c` (vec3), and of `u_white` (float) where it takes the
  // white point; the result is clamped to [0, 1] after.
  std::string glsl;
  bool usesWhite = false;
};

const std::vector<TonemapOperator>& tonemapOperators();
// Index of the operator with this id, or -1.
int findTonemap(const std::string& id);
// "reinhard|reinhard-ext|aces|none"
std::string tonemapIds(const std::string& separator = "|");

}  // namespace skin::render
