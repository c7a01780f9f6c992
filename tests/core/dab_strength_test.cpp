// A stroke's strength shared over its dabs (paint::perDab): a straight stroke over a point adds
// about the brush's strength in all, at any spacing, so the Add brush at 0.5 does not saturate a
// vertex in one short stroke; Smooth keeps its per-dab strength.
#include <gtest/gtest.h>

#include "core/paint/brush.h"

namespace skin {
namespace {

// What dabs every `spacing` radii along a line through a point give it, in all.
float strokeTotal(const paint::Brush& brush, float spacing) {
  const paint::Brush dab = paint::perDab(brush, spacing);
  float total = 0;
  for (float x = -2.0f; x <= 2.0f; x += spacing) total += dab.strength * paint::falloff(std::abs(x), dab.falloff);
  return total;
}

TEST(DabStrength, AStrokeGivesAboutItsStrengthAtAnySpacing) {
  paint::Brush b;
  b.mode = paint::BrushMode::Add;
  b.strength = 0.5f;
  for (auto f : {paint::Falloff::Smooth, paint::Falloff::Linear, paint::Falloff::Constant}) {
    b.falloff = f;
    for (float spacing : {0.05f, 0.1f, 0.2f}) {  // 0.2: the viewer's (a fifth of the radius)
      EXPECT_NEAR(strokeTotal(b, spacing), 0.5f, 0.06f) << paint::falloffName(f) << " spacing " << spacing;
    }
  }
  // Without the sharing, five dabs at 0.5 would have saturated it.
  b.falloff = paint::Falloff::Smooth;
  EXPECT_GT(strokeTotal(b, 0.2f) / paint::perDab(b, 0.2f).strength * b.strength, 1.0f);
}

TEST(DabStrength, SmoothAndSingleDabsKeepTheirStrength) {
  paint::Brush b;
  b.strength = 0.7f;
  b.mode = paint::BrushMode::Smooth;
  EXPECT_FLOAT_EQ(paint::perDab(b, 0.2f).strength, 0.7f);
  b.mode = paint::BrushMode::Set;
  EXPECT_FLOAT_EQ(paint::perDab(b, 0.0f).strength, 0.7f);  // not a stroke's dab: as set
  EXPECT_FLOAT_EQ(paint::perDab(b, 5.0f).strength, 0.7f);  // dabs farther apart than a diameter: never more than set
  EXPECT_NEAR(paint::perDab(b, 0.2f).strength, 0.14f, 1e-6f);
}

}  // namespace
}  // namespace skin
