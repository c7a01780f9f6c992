// The fast kernels' avx2 copy: the templates of fast_ranges.h inlined into entry points built
// for that instruction set (the target attribute), called only where the CPU runs it.
#if defined(__x86_64__)
#include "core/skinning/fast_paths.h"
#include "core/skinning/fast_ranges.h"

namespace skin::fast {

SKIN_AVX2 void lbsRangeAvx2(const SkinningJob& job, const char* palette, size_t b, size_t e) {
  lbsRangeAny<Target::Avx2>(job, palette, b, e);
}
SKIN_AVX2 void dqsRangeAvx2(const SkinningJob& job, const DqsPalette& pal, size_t b, size_t e) {
  dqsRangeAny<Target::Avx2>(job, pal, b, e);
}

}  // namespace skin::fast
#endif
