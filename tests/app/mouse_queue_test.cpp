// The mouse queue (app/mouse_queue.h): a press is taken where it happened even when the pointer
// moved on before the frame, a press and release in one frame are seen down for a frame, and the
// moves after a press come in the next frame.
#include <gtest/gtest.h>

#include "app/mouse_queue.h"

namespace skin {
namespace {

TEST(MouseQueue, APressLandsWhereItWasMade) {
  app::MouseQueue q;
  app::MouseQueue::State st;
  q.move({10, 10});
  q.move({100, 50});
  q.button(0, true, {100, 50});
  q.move({300, 200});  // moved on in the same frame
  ASSERT_TRUE(q.next(st));
  EXPECT_EQ(st.pos, glm::vec2(100, 50));
  EXPECT_TRUE(st.down[0]);
  EXPECT_TRUE(q.pending());
  ASSERT_TRUE(q.next(st));  // the next frame: the move
  EXPECT_EQ(st.pos, glm::vec2(300, 200));
  EXPECT_TRUE(st.down[0]);
  EXPECT_FALSE(q.pending());
  EXPECT_FALSE(q.next(st));  // nothing queued: unchanged
  EXPECT_EQ(st.pos, glm::vec2(300, 200));
}

TEST(MouseQueue, AClickWithinOneFrameIsSeenDownThenUp) {
  app::MouseQueue q;
  app::MouseQueue::State st;
  q.button(1, true, {5, 6});
  q.button(1, false, {5, 6});
  ASSERT_TRUE(q.next(st));
  EXPECT_TRUE(st.down[1]);
  ASSERT_TRUE(q.next(st));
  EXPECT_FALSE(st.down[1]);
  EXPECT_EQ(st.pos, glm::vec2(5, 6));
}

TEST(MouseQueue, MovesAloneAreTakenTogether) {
  app::MouseQueue q;
  app::MouseQueue::State st;
  for (int i = 0; i < 10; ++i) q.move({static_cast<float>(i), 0});
  ASSERT_TRUE(q.next(st));
  EXPECT_EQ(st.pos, glm::vec2(9, 0));
  EXPECT_FALSE(q.pending());
  q.button(7, true, {1, 1});  // no such button: ignored
  EXPECT_FALSE(q.pending());
}

}  // namespace
}  // namespace skin
