// The camera's own undo history (app/camera_history.h): a settled move is one step, a run of
// wheel notches one zoom, undo and redo walk it, a new move drops what could be redone, and
// nothing is recorded while a drag is moving the camera.
#include <gtest/gtest.h>

#include "app/camera_history.h"

namespace skin {
namespace {

render::Camera at(float yaw, float distance = 3.0f) {
  render::Camera c;
  c.yawDegrees = yaw;
  c.distance = distance;
  return c;
}

TEST(CameraHistory, SettledMovesAreStepsAndUndoWalksBack) {
  app::CameraHistory h;
  render::Camera cam = at(0);
  h.settle(cam, false, false, 0.0);  // the first view
  EXPECT_EQ(h.undoCount(), 0u);
  cam = at(10);
  h.settle(cam, true, false, 0.1);  // mid-drag: nothing yet
  EXPECT_EQ(h.undoCount(), 0u);
  h.settle(cam, false, false, 0.2);  // released
  EXPECT_EQ(h.undoCount(), 1u);
  cam = at(20);
  h.settle(cam, false, false, 0.3);
  EXPECT_EQ(h.undoCount(), 2u);
  ASSERT_TRUE(h.undo(cam));
  EXPECT_FLOAT_EQ(cam.yawDegrees, 10.0f);
  ASSERT_TRUE(h.undo(cam));
  EXPECT_FLOAT_EQ(cam.yawDegrees, 0.0f);
  EXPECT_FALSE(h.undo(cam));
  ASSERT_TRUE(h.redo(cam));
  EXPECT_FLOAT_EQ(cam.yawDegrees, 10.0f);
  // A new move drops the redo.
  cam = at(45);
  h.settle(cam, false, false, 0.4);
  EXPECT_EQ(h.redoCount(), 0u);
  ASSERT_TRUE(h.undo(cam));
  EXPECT_FLOAT_EQ(cam.yawDegrees, 10.0f);
}

TEST(CameraHistory, AWheelRunIsOneZoom) {
  app::CameraHistory h;
  render::Camera cam = at(0, 3);
  h.settle(cam, false, false, 0.0);
  double t = 1.0;
  for (float d : {2.8f, 2.6f, 2.4f, 2.2f}) {
    cam = at(0, d);
    h.settle(cam, false, true, t);          // the notch's frame
    h.settle(cam, false, false, t + 0.05);  // the frames between notches
    t += 0.1;
  }
  EXPECT_EQ(h.undoCount(), 1u);
  ASSERT_TRUE(h.undo(cam));
  EXPECT_FLOAT_EQ(cam.distance, 3.0f);
  // A zoom long after is a step of its own.
  cam = at(0, 2.2f);
  h.redo(cam);
  cam = at(0, 2.0f);
  h.settle(cam, false, true, 10.0);
  h.settle(cam, false, false, 10.05);
  EXPECT_EQ(h.undoCount(), 2u);
}

TEST(CameraHistory, AMoveNotSettledYetIsUndoneFirst) {
  app::CameraHistory h;
  render::Camera cam = at(0);
  h.settle(cam, false, false, 0.0);
  cam = at(30);  // Ctrl+Alt+Z in the same frame as the move
  ASSERT_TRUE(h.undo(cam));
  EXPECT_FLOAT_EQ(cam.yawDegrees, 0.0f);
  ASSERT_TRUE(h.redo(cam));
  EXPECT_FLOAT_EQ(cam.yawDegrees, 30.0f);
}

TEST(CameraHistory, AdoptedChangesAreNotSteps) {
  app::CameraHistory h;
  render::Camera cam = at(0, 3);
  h.settle(cam, false, false, 0.0);
  cam = at(0, 4);  // a split view needed more distance
  h.adopt(cam);
  h.settle(cam, false, false, 0.1);
  EXPECT_EQ(h.undoCount(), 0u);
}

}  // namespace
}  // namespace skin
