// The fast kernels' avx512 copy: the templates of fast_ranges.h inlined into entry points built
// for that instruction set (the target attribute), called only where the CPU runs it.
#if defined(__x86_64__)
#include "core/skinning/fast_paths.h"
#include "core/skinning/fast_ranges.h"

namespace skin::fast {

SKIN_AVX512 void lbsRangeAvx512(const SkinningJob& job, const char* palette, size_t b, size_t e) {
  lbsRangeAny<Target::Avx512>(job, palette, b, e);
}
SKIN_AVX512 void dqsRangeAvx512(const SkinningJob& job, const DqsPalette& pal, size_t b, size_t e) {
  dqsRangeAny<Target::Avx512>(job, pal, b, e);
}

}  // namespace skin::fast
#endif
