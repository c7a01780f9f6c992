#pragma once
// The fast CPU kernels: same results as reference.h (to float rounding), eight vertices at a time
// in GCC vector extensions with AVX2+FMA, picked at run time; a CPU without AVX2+FMA (or a
// non-x86 build) runs the reference per vertex, which GCC's emulation of 8-wide vectors would
// only slow down. Split over threads. Joint data comes in the palettes computed once per frame.
#include <vector>

#include "core/skinning/job.h"
#include "core/skinning/palette.h"

namespace skin {

// threads: 1 = the calling thread only; 0 = one per hardware thread. Small jobs stay on one thread.
void skinLbs(const SkinningJob& job, const std::vector<glm::mat4>& jointMatrices, int threads = 1);
void skinDqs(const SkinningJob& job, const DqsPalette& palette, int threads = 1);

}  // namespace skin
