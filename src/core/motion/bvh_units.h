#pragma once
// The length unit of a BVH file. BVH says nothing about units: CMU's conversions use their own
// (1/0.45 inch), MotionBuilder and Blender write centimetres or metres, older tools inches. The
// unit is guessed from the skeleton's height at rest, assuming a human 1 to 2.2 m tall.
#include <string>

#include "core/motion/bvh.h"

namespace skin {

struct BvhUnits {
  double scale = 1.0;    // file units -> metres
  std::string assumed;   // what was assumed and why: "centimetres (skeleton 172 units tall: 1.72 m)"
  double height = 0.0;   // the skeleton's rest height in file units
};

// The rest skeleton's extent along Y (BVH is Y-up), End Sites included: lowest joint (the feet)
// to highest (the head's End Site), in file units.
double bvhRestHeight(const BvhMotion& motion);

// Candidates: metres, centimetres, millimetres, inches, feet and CMU's unit (1/0.45 inch, about
// 5.64 cm: the unit of CMU's ASF/AMC files and their BVH conversions). Of those that make the
// skeleton 1 to 2.2 m tall, the one nearest 1.7 m on a log scale; when none does (not a human,
// or no height at all), the log-nearest to 1.7 m anyway, or metres without a height, and
// `assumed` says so.
BvhUnits detectUnits(const BvhMotion& motion);

// A scale the user gave (the importer's `scale` option): used as it is, described as such.
BvhUnits givenUnits(const BvhMotion& motion, double scale);

}  // namespace skin
