#pragma once
// Internal to the fast kernels: the entry points of each instruction-set copy (fast_avx2.cpp,
// fast_avx512.cpp), which fast_dispatch.cpp picks from. Only built on x86-64. Each skins the
// vertices [b, e) of the job; palette: the joint matrices as bytes.
#include <cstddef>

#include "core/skinning/job.h"
#include "core/skinning/palette.h"

namespace skin::fast {

void lbsRangeAvx2(const SkinningJob& job, const char* palette, size_t b, size_t e);
void lbsRangeAvx512(const SkinningJob& job, const char* palette, size_t b, size_t e);
void dqsRangeAvx2(const SkinningJob& job, const DqsPalette& pal, size_t b, size_t e);
void dqsRangeAvx512(const SkinningJob& job, const DqsPalette& pal, size_t b, size_t e);

}  // namespace skin::fast
