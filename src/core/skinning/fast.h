#pragma once
// The fast CPU kernels: same results as reference.h (to float rounding), vectorised across the
// joint data with GCC vector extensions (AVX2+FMA picked at run time, SSE2 otherwise) and split
// over threads. Joint data comes in the palettes computed once per frame.
#include <vector>

#include "core/skinning/job.h"
#include "core/skinning/palette.h"

namespace skin {

// threads: 1 = the calling thread only; 0 = one per hardware thread. Small jobs stay on one thread.
void skinLbs(const SkinningJob& job, const std::vector<glm::mat4>& jointMatrices, int threads = 1);
void skinDqs(const SkinningJob& job, const DqsPalette& palette, int threads = 1);

}  // namespace skin
