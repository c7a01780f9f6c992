// SmallVector (core/util/small_vector.h) and radixSort (core/util/radix_sort.h) give the answers
// of std::vector and std::stable_sort: a SmallVector inline, past its inline capacity and across
// copies and moves between the two storages; the sort on keys of one to four bytes.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "core/util/radix_sort.h"
#include "core/util/small_vector.h"

namespace {

using skin::SmallVector;

template <typename A, typename B>
void expectSame(const A& a, const B& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << "at " << i;
}

TEST(SmallVector, PushPastInlineCapacityKeepsEverything) {
  SmallVector<int, 4> v;
  std::vector<int> ref;
  for (int i = 0; i < 37; ++i) {
    v.push_back(i * 3);
    ref.push_back(i * 3);
    expectSame(v, ref);
  }
  EXPECT_GE(v.capacity(), 37u);
}

TEST(SmallVector, PushOfOwnElementWhileGrowing) {
  SmallVector<int, 2> v{7, 8};
  v.push_back(v[0]);  // the reference points into storage that the growth frees
  EXPECT_EQ((std::vector<int>(v.begin(), v.end())), (std::vector<int>{7, 8, 7}));
}

TEST(SmallVector, CopiesAndMovesBetweenInlineAndHeap) {
  SmallVector<int, 3> small{1, 2}, big{1, 2, 3, 4, 5};
  SmallVector<int, 3> a = small, b = big;
  expectSame(a, small);
  expectSame(b, big);
  a = big;  // inline to heap
  expectSame(a, big);
  b = small;  // heap, then a shorter list: still right
  expectSame(b, small);
  SmallVector<int, 3> moved = std::move(a);
  expectSame(moved, big);
  EXPECT_TRUE(a.empty());  // NOLINT(bugprone-use-after-move): a moved-from list is empty and usable
  a.push_back(9);
  EXPECT_EQ(a.size(), 1u);
  SmallVector<int, 3> movedInline = std::move(small);
  EXPECT_EQ(movedInline, (SmallVector<int, 3>{1, 2}));
  moved = std::move(movedInline);
  EXPECT_EQ(moved, (SmallVector<int, 3>{1, 2}));
}

TEST(SmallVector, InsertEraseAndResizeMatchStdVector) {
  std::mt19937 rng(5);
  SmallVector<int, 4> v;
  std::vector<int> ref;
  for (int step = 0; step < 2000; ++step) {
    const int op = static_cast<int>(rng() % 5);
    const int value = static_cast<int>(rng() % 100);
    if (op == 0 || ref.empty()) {
      v.push_back(value);
      ref.push_back(value);
    } else if (op == 1) {
      const size_t at = rng() % (ref.size() + 1);
      v.insert(v.begin() + at, value);
      ref.insert(ref.begin() + static_cast<long>(at), value);
    } else if (op == 2) {
      const size_t at = rng() % ref.size();
      v.erase(v.begin() + at);
      ref.erase(ref.begin() + static_cast<long>(at));
    } else if (op == 3) {
      const size_t n = rng() % 12;
      v.resize(n, value);
      ref.resize(n, value);
    } else {
      v.erase(std::remove(v.begin(), v.end(), value % 10), v.end());
      ref.erase(std::remove(ref.begin(), ref.end(), value % 10), ref.end());
    }
    expectSame(v, ref);
  }
}

TEST(SmallVector, EqualityComparesElementsNotStorage) {
  SmallVector<int, 2> inlineList{1, 2};
  SmallVector<int, 2> grown{1, 2, 3};
  grown.pop_back();  // on the heap, the same elements
  EXPECT_EQ(inlineList, grown);
  grown.back() = 5;
  EXPECT_NE(inlineList, grown);
}

}  // namespace


namespace {

TEST(RadixSort, MatchesStableSortOnKeysOfEverySize) {
  std::mt19937 rng(11);
  for (uint32_t range : {1u, 7u, 255u, 256u, 70000u, 0xffffffffu}) {
    std::vector<uint64_t> items(1000);
    for (size_t i = 0; i < items.size(); ++i) items[i] = uint64_t(rng() % range) << 32 | i;  // low half: the original place
    std::vector<uint64_t> expected = items;
    std::stable_sort(expected.begin(), expected.end(), [](uint64_t a, uint64_t b) { return (a >> 32) < (b >> 32); });
    skin::radixSort(items, [](uint64_t k) { return static_cast<uint32_t>(k >> 32); });
    EXPECT_EQ(items, expected) << "keys below " << range;
  }
  std::vector<uint32_t> plain{5, 3, 0xffffffffu, 0, 3};
  skin::radixSort(plain);
  EXPECT_EQ(plain, (std::vector<uint32_t>{0, 3, 3, 5, 0xffffffffu}));
}

}  // namespace
