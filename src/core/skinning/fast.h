#pragma once
// The fast CPU kernels: same results as reference.h (to float rounding), eight vertices at a time
// in GCC vector extensions, compiled for more than one instruction set and picked at run time; a
// CPU without AVX2+FMA (or a non-x86 build) runs the reference per vertex, which GCC's emulation
// of 8-wide vectors would only slow down. Split over threads. Joint data comes in the palettes
// computed once per frame. Built as fast_dispatch.cpp (this interface), fast_avx2.cpp and
// fast_avx512.cpp (one copy of the kernels each, from the internal fast_*.h headers).
#include <cstdint>
#include <vector>

#include "core/skinning/job.h"
#include "core/skinning/palette.h"

namespace skin {

// The instruction sets the kernels are built for, in order: each later one needs the earlier.
enum class KernelIsa : uint8_t {
  Reference,  // the reference kernels per vertex (reference.h)
  Avx2,       // AVX2 + FMA
  Avx512,     // AVX-512 F/VL/DQ/BW (with AVX2 + FMA)
};

const char* kernelIsaName(KernelIsa isa);  // "reference", "avx2", "avx512"
bool kernelIsaSupported(KernelIsa isa);    // this CPU runs it (Reference always)

// What skinLbs/skinDqs use: the fastest supported path, capped by the environment variable
// SKINLAB_KERNEL_ISA (reference, avx2 or avx512), which is read once, at the first call. A cap
// above what the CPU runs, or an unknown word, is ignored.
KernelIsa kernelIsa();

// threads: 1 = the calling thread only; 0 = one per hardware thread. Small jobs stay on one thread.
void skinLbs(const SkinningJob& job, const std::vector<glm::mat4>& jointMatrices, int threads = 1);
void skinDqs(const SkinningJob& job, const DqsPalette& palette, int threads = 1);

// The same on a chosen path, for tests and benchmarks: an unsupported isa runs the fastest
// supported one below it.
void skinLbsOn(KernelIsa isa, const SkinningJob& job, const std::vector<glm::mat4>& jointMatrices, int threads = 1);
void skinDqsOn(KernelIsa isa, const SkinningJob& job, const DqsPalette& palette, int threads = 1);

}  // namespace skin
