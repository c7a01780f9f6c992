#pragma once
// Fixed vertex attribute locations, one place for every shader (draw, capture, overlay): one
// vertex array layout serves them all. The shaders get them as ATTR_* defines (shader_contract),
// so a location is written nowhere else. JOINTS are integer attributes (uvec4), never floats.
namespace skin::render::attr {
constexpr unsigned kPosition = 0;
constexpr unsigned kNormal = 1;
constexpr unsigned kTexcoord = 2;
constexpr unsigned kJoints0 = 3;
constexpr unsigned kJoints1 = 4;
constexpr unsigned kWeights0 = 5;
constexpr unsigned kWeights1 = 6;
constexpr unsigned kColor = 7;  // overlays and the weight view
}  // namespace skin::render::attr
