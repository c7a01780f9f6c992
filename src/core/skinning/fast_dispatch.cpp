// Picks the fast kernels' path at run time and splits the work over threads. The paths are built
// in fast_avx2.cpp and fast_avx512.cpp (x86-64 only); a CPU without AVX2+FMA, or another
// architecture, runs the reference per vertex, which GCC's emulation of 8-wide vectors would only
// slow down.
#include <cstdlib>
#include <cstring>

#include "core/skinning/fast.h"
#include "core/skinning/fast_paths.h"
#include "core/skinning/reference.h"
#include "core/util/parallel_for.h"

namespace skin {
namespace {

#if defined(__x86_64__)
constexpr bool kX86 = true;
#else
constexpr bool kX86 = false;
#endif
// The block size of the fast kernels: threads split the work at multiples of it.
constexpr size_t kLanes = 8;

bool cpuRuns(KernelIsa isa) {
  if (isa == KernelIsa::Reference) return true;
  if constexpr (kX86) {
    static const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    static const bool avx512 = avx2 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
                               __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw");
    return isa == KernelIsa::Avx2 ? avx2 : avx512;
  }
  return false;
}

KernelIsa supportedAtMost(KernelIsa isa) {
  while (isa != KernelIsa::Reference && !cpuRuns(isa)) isa = static_cast<KernelIsa>(static_cast<int>(isa) - 1);
  return isa;
}

constexpr KernelIsa kAllIsas[] = {KernelIsa::Reference, KernelIsa::Avx2, KernelIsa::Avx512};

}  // namespace

const char* kernelIsaName(KernelIsa isa) {
  switch (isa) {
    case KernelIsa::Reference: return "reference";
    case KernelIsa::Avx2: return "avx2";
    case KernelIsa::Avx512: return "avx512";
  }
  return "?";
}

bool kernelIsaSupported(KernelIsa isa) { return cpuRuns(isa); }

KernelIsa kernelIsa() {
  static const KernelIsa chosen = [] {
    KernelIsa cap = KernelIsa::Avx512;
    if (const char* env = std::getenv("SKINLAB_KERNEL_ISA"))
      for (KernelIsa isa : kAllIsas)
        if (std::strcmp(env, kernelIsaName(isa)) == 0) cap = isa;
    return supportedAtMost(cap);
  }();
  return chosen;
}

void skinLbs(const SkinningJob& job, const std::vector<glm::mat4>& jointMatrices, int threads) {
  skinLbsOn(kernelIsa(), job, jointMatrices, threads);
}

void skinDqs(const SkinningJob& job, const DqsPalette& palette, int threads) {
  skinDqsOn(kernelIsa(), job, palette, threads);
}

void skinLbsOn(KernelIsa isa, const SkinningJob& job, const std::vector<glm::mat4>& jointMatrices, int threads) {
  isa = supportedAtMost(isa);
  const char* palette = reinterpret_cast<const char*>(jointMatrices.data());
  parallelFor(
      job.vertexCount, threads,
      [&](size_t b, size_t e) {
        switch (isa) {
#if defined(__x86_64__)
          case KernelIsa::Avx512: return fast::lbsRangeAvx512(job, palette, b, e);
          case KernelIsa::Avx2: return fast::lbsRangeAvx2(job, palette, b, e);
#endif
          default: break;
        }
        for (size_t v = b; v < e; ++v) lbsVertex(job, jointMatrices.data(), v);
      },
      size_t(kLanes));
}

void skinDqsOn(KernelIsa isa, const SkinningJob& job, const DqsPalette& palette, int threads) {
  isa = supportedAtMost(isa);
  parallelFor(
      job.vertexCount, threads,
      [&](size_t b, size_t e) {
        switch (isa) {
#if defined(__x86_64__)
          case KernelIsa::Avx512: return fast::dqsRangeAvx512(job, palette, b, e);
          case KernelIsa::Avx2: return fast::dqsRangeAvx2(job, palette, b, e);
#endif
          default: break;
        }
        for (size_t v = b; v < e; ++v) dqsVertex(job, palette, v);
      },
      size_t(kLanes));
}

}  // namespace skin
