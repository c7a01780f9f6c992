// Playback: loop wraps, a clip that does not loop stops at its end, speed and scrubbing.
#include <gtest/gtest.h>

#include "app/animation_player.h"

namespace skin {
namespace {

TEST(Player, LoopsAndStops) {
  app::AnimationPlayer p;
  p.setRange(0.5f, 2.5f);
  p.seek(0.0f);
  EXPECT_FLOAT_EQ(p.time(), 0.5f);  // clamps to the clip
  p.advance(1.0f);
  EXPECT_FLOAT_EQ(p.time(), 0.5f);  // paused
  p.play();
  p.advance(2.5f);
  EXPECT_NEAR(p.time(), 1.0f, 1e-5f);  // wrapped
  p.setSpeed(-1.0f);
  p.advance(1.0f);
  EXPECT_NEAR(p.time(), 2.0f, 1e-5f);  // backwards across the start wraps to the end
  p.setLoop(false);
  p.setSpeed(2.0f);
  p.advance(10.0f);
  EXPECT_FLOAT_EQ(p.time(), 2.5f);
  EXPECT_FALSE(p.playing());
}

}  // namespace
}  // namespace skin
