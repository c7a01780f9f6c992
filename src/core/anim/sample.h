#pragma once
// Sampling glTF animations at any time t (seconds, the file's timeline): STEP, LINEAR (slerp
// for rotations) and CUBICSPLINE, for translation, rotation, scale and morph weights. Times
// outside a sampler's keys clamp to its first or last key.
#include <vector>

#include "core/model.h"
#include "core/rig/pose.h"

namespace skin {

// Evaluates one sampler into `out` (sampler.width floats). Rotations come back unnormalised.
void sampleValues(const AnimSampler& sampler, float t, float* out, bool isRotation);

// Writes every channel of `animation` at time t into `pose`; channels absent leave the pose as it was.
void applyAnimation(const Model& model, const Animation& animation, float t, Pose& pose);

}  // namespace skin
