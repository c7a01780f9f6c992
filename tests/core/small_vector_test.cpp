// SmallVector (core/util/small_vector.h): the same answers as std::vector inline, past the
// inline capacity, and across copies and moves between the two storages.
#include <gtest/gtest.h>

#include <random>
#include <vector>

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
