// The frame rate a clip was keyed at, from its key times (the timeline numbers frames by it).
#include <gtest/gtest.h>

#include "core/anim/frame_rate.h"

namespace skin {
namespace {

Animation keyedAt(std::vector<float> times) {
  Animation a;
  AnimSampler s;
  s.times = std::move(times);
  a.samplers.push_back(s);
  return a;
}

TEST(FrameRate, TheLowestCommonRateWhoseGridHoldsEveryKey) {
  EXPECT_EQ(keyedFrameRate(keyedAt({0, 1 / 24.0f, 10 / 24.0f, 2.0f})), 24.0f);
  EXPECT_EQ(keyedFrameRate(keyedAt({0, 1 / 30.0f, 7 / 30.0f})), 30.0f);
  EXPECT_EQ(keyedFrameRate(keyedAt({0, 1 / 60.0f, 3 / 60.0f})), 60.0f) << "odd 60ths are on no 30 grid";
  EXPECT_EQ(keyedFrameRate(keyedAt({0.5f, 1.0f})), 24.0f) << "half seconds lie on every grid: the lowest";
  // Float times as files store them, a little off the grid.
  EXPECT_EQ(keyedFrameRate(keyedAt({0.0416667f, 0.0833333f, 0.125f})), 24.0f);
}

TEST(FrameRate, NoneForFreeKeysOrASingleTime) {
  EXPECT_FALSE(keyedFrameRate(keyedAt({0, 0.0137f, 0.9f})));
  EXPECT_FALSE(keyedFrameRate(keyedAt({0.3f})));
  EXPECT_FALSE(keyedFrameRate(keyedAt({})));
  Animation two = keyedAt({1 / 24.0f, 2 / 24.0f});
  two.samplers.push_back(keyedAt({0.0137f}).samplers[0]);  // one sampler off the grid decides
  EXPECT_FALSE(keyedFrameRate(two));
}

}  // namespace
}  // namespace skin
