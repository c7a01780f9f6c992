#pragma once
// Sorting by a 32-bit unsigned key in linear time: a least-significant-digit radix sort over
// bytes, with only as many passes as the largest key has bytes. A brush dab sorts its footprint
// (ten thousand points at 1M vertices) and its changed vertices every time; std::sort's
// n log n comparisons were a tenth of the dab. The sort is stable.
#include <array>
#include <cstdint>
#include <vector>

namespace skin {

template <typename T, typename KeyOf>
void radixSort(std::vector<T>& items, KeyOf keyOf) {
  if (items.size() < 2) return;
  uint32_t top = 0;
  for (const T& item : items) top |= keyOf(item);
  std::vector<T> scratch(items.size());
  for (int shift = 0; shift < 32 && (top >> shift) != 0; shift += 8) {
    std::array<size_t, 257> start{};
    for (const T& item : items) ++start[((keyOf(item) >> shift) & 0xff) + 1];
    for (size_t d = 1; d < start.size(); ++d) start[d] += start[d - 1];
    for (const T& item : items) scratch[start[(keyOf(item) >> shift) & 0xff]++] = item;
    items.swap(scratch);
  }
}

inline void radixSort(std::vector<uint32_t>& items) {
  radixSort(items, [](uint32_t v) { return v; });
}

}  // namespace skin
