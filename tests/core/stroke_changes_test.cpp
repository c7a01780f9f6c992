// paint::StrokeChanges (core/paint/mesh_ops.h): dab after dab, a vertex keeps its first
// `before` and its last `after`; take() gives the net changes in order of first change, drops
// the ones painted back, and leaves the record empty and reusable; clear() forgets.
#include <gtest/gtest.h>

#include "core/paint/mesh_ops.h"

namespace {

using namespace skin::paint;

VertexChange change(uint32_t v, float before, float after) {
  VertexChange c;
  c.vertex = v;
  c.before = {{1, before}};
  c.after = {{1, after}};
  return c;
}

TEST(StrokeChanges, KeepsFirstBeforeAndLastAfterInFirstChangeOrder) {
  StrokeChanges s;
  s.merge({change(7, 0.1f, 0.2f), change(3, 0.5f, 0.6f)});
  s.merge({change(3, 0.6f, 0.7f), change(900, 0.0f, 0.1f), change(7, 0.2f, 0.3f)});
  ASSERT_EQ(s.all().size(), 3u);
  const auto net = s.take();
  ASSERT_EQ(net.size(), 3u);
  EXPECT_EQ(net[0].vertex, 7u);
  EXPECT_FLOAT_EQ(net[0].before[0].weight, 0.1f);
  EXPECT_FLOAT_EQ(net[0].after[0].weight, 0.3f);
  EXPECT_EQ(net[1].vertex, 3u);
  EXPECT_FLOAT_EQ(net[1].before[0].weight, 0.5f);
  EXPECT_FLOAT_EQ(net[1].after[0].weight, 0.7f);
  EXPECT_EQ(net[2].vertex, 900u);
  EXPECT_TRUE(s.all().empty());
}

TEST(StrokeChanges, DropsVerticesPaintedBackToWhereTheyStarted) {
  StrokeChanges s;
  s.merge({change(2, 0.4f, 0.5f), change(5, 0.1f, 0.2f)});
  s.merge({change(2, 0.5f, 0.4f)});
  const auto net = s.take();
  ASSERT_EQ(net.size(), 1u);
  EXPECT_EQ(net[0].vertex, 5u);
}

TEST(StrokeChanges, AfterTakeOrClearTheNextStrokeStartsFresh) {
  StrokeChanges s;
  s.merge({change(4, 0.1f, 0.2f)});
  (void)s.take();
  // Vertex 4 again: a first change of the new stroke, with its own `before`.
  s.merge({change(4, 0.2f, 0.9f)});
  auto net = s.take();
  ASSERT_EQ(net.size(), 1u);
  EXPECT_FLOAT_EQ(net[0].before[0].weight, 0.2f);
  s.merge({change(4, 0.9f, 0.8f), change(1, 0.0f, 0.5f)});
  s.clear();
  EXPECT_TRUE(s.all().empty());
  s.merge({change(1, 0.3f, 0.4f)});
  net = s.take();
  ASSERT_EQ(net.size(), 1u);
  EXPECT_FLOAT_EQ(net[0].before[0].weight, 0.3f);
}

}  // namespace
