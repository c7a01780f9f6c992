// Undo and redo of pose edits: one step per gesture, redo dropped by a new edit, saved state.
#include <gtest/gtest.h>

#include "core/doc/document.h"
#include "core/rig/generate.h"
#include "core/rig/ik.h"
#include "core/paint/influences.h"

namespace skin {
namespace {

Document candy() {
  Document d;
  d.model = makeCandyWrapperRig();
  d.pose = restPose(d.model);
  return d;
}

TEST(History, UndoRedoOfAJointRotation) {
  Document doc = candy();
  History h;
  Pose target = doc.pose;
  setRotation(target, 1, glm::angleAxis(1.0f, glm::vec3(1, 0, 0)));
  h.perform(doc, PoseEdit::between("rotate Tip", doc.pose, target));
  EXPECT_EQ(doc.pose.local[1].rotation, target.local[1].rotation);
  EXPECT_EQ(h.undoLabel(), "rotate Tip");
  ASSERT_TRUE(h.undo(doc));
  EXPECT_EQ(doc.pose.local[1], doc.model.nodes[1].rest);
  ASSERT_TRUE(h.redo(doc));
  EXPECT_EQ(doc.pose.local[1].rotation, target.local[1].rotation);
  EXPECT_FALSE(h.redo(doc));
}

TEST(History, ADragIsOneStep) {
  // The IK tool changes the pose on every mouse move; the gesture is recorded once at release.
  Document doc = candy();
  History h;
  const Pose atPress = doc.pose;
  for (int move = 0; move < 20; ++move) solveCcd(doc.model, doc.pose, 1, glm::vec3(1, 0.05f * move, 0), {1});
  h.record(PoseEdit::between("drag Tip", atPress, doc.pose));
  EXPECT_TRUE(h.canUndo());
  ASSERT_TRUE(h.undo(doc));
  EXPECT_EQ(doc.pose.local, atPress.local);
  EXPECT_FALSE(h.canUndo());
}

TEST(History, NewEditDropsRedoAndSavedStateIsTracked) {
  Document doc = candy();
  History h;
  EXPECT_FALSE(h.modified());
  Pose a = doc.pose;
  a.local[1].translation.y = 1;
  h.perform(doc, PoseEdit::between("a", doc.pose, a));
  h.markSaved();
  EXPECT_FALSE(h.modified());
  h.undo(doc);
  EXPECT_TRUE(h.modified());
  Pose b = doc.pose;
  b.local[1].translation.z = 1;
  h.perform(doc, PoseEdit::between("b", doc.pose, b));
  EXPECT_FALSE(h.canRedo());
  EXPECT_TRUE(h.modified());  // the saved state is gone for good
  h.undo(doc);
  EXPECT_TRUE(h.modified());
}

TEST(History, NoEditForNoChangeAndALimit) {
  Document doc = candy();
  EXPECT_EQ(PoseEdit::between("nothing", doc.pose, doc.pose), nullptr);
  History h(3);
  for (int i = 0; i < 5; ++i) {
    Pose p = doc.pose;
    p.local[1].translation.x += 1;
    h.perform(doc, PoseEdit::between("step", doc.pose, p));
  }
  int undone = 0;
  while (h.undo(doc)) ++undone;
  EXPECT_EQ(undone, 3);
  EXPECT_FLOAT_EQ(doc.pose.local[1].translation.x, 3.0f);  // 1 + the two edits beyond the limit
}

}  // namespace
}  // namespace skin

namespace skin {
namespace {

std::unique_ptr<WeightEdit> weightEdit(const Document& doc) {
  const Primitive& p = doc.model.meshes[0].primitives[0];
  paint::VertexChange c;
  c.vertex = 0;
  c.before = paint::read(p, 0);
  c.after = {{1, 1.0f}};
  return std::make_unique<WeightEdit>("paint", std::vector<WeightEdit::Part>{{0, 0, {c}}});
}

TEST(History, EditsSayTheirKindAndSavedStatesAreKeptPerKind) {
  Document doc = candy();
  History h;
  Pose target = doc.pose;
  setRotation(target, 1, glm::angleAxis(1.0f, glm::vec3(1, 0, 0)));
  const uint64_t seen = doc.changes.latest();
  h.perform(doc, PoseEdit::between("rotate", doc.pose, target));
  EXPECT_TRUE(doc.changes.since(Change::Pose, seen));
  EXPECT_FALSE(doc.changes.since(Change::Weights, seen));
  h.perform(doc, weightEdit(doc));
  EXPECT_TRUE(doc.changes.since(Change::Weights, seen));
  EXPECT_EQ(h.undoKind(), EditKind::Weights);
  EXPECT_TRUE(h.modified(EditKind::Pose));
  EXPECT_TRUE(h.modified(EditKind::Weights));
  h.markSaved(EditKind::Weights);  // the model file saved; the pose not
  EXPECT_FALSE(h.modified(EditKind::Weights));
  EXPECT_TRUE(h.modified(EditKind::Pose));
  ASSERT_TRUE(h.undo(doc));  // the weight edit: the weights now differ from the saved file
  EXPECT_TRUE(h.modified(EditKind::Weights));
  EXPECT_EQ(h.undoKind(), EditKind::Pose);
  ASSERT_TRUE(h.undo(doc));
  EXPECT_FALSE(h.modified(EditKind::Pose));  // back at the opened pose
  // A new pose edit drops the redo branch, which held a weight edit past the saved state:
  // that saved state cannot come back.
  h.perform(doc, PoseEdit::between("rotate again", doc.pose, target));
  EXPECT_TRUE(h.modified(EditKind::Weights));
}

TEST(History, DroppingOnlyOtherKindsKeepsASavedState) {
  Document doc = candy();
  History h;
  h.markSaved(EditKind::Weights);
  Pose target = doc.pose;
  setRotation(target, 1, glm::angleAxis(1.0f, glm::vec3(1, 0, 0)));
  h.perform(doc, PoseEdit::between("rotate", doc.pose, target));
  ASSERT_TRUE(h.undo(doc));
  Pose other = doc.pose;
  setRotation(other, 1, glm::angleAxis(-1.0f, glm::vec3(1, 0, 0)));
  h.perform(doc, PoseEdit::between("rotate the other way", doc.pose, other));  // drops a pose edit only
  EXPECT_FALSE(h.modified(EditKind::Weights));
  EXPECT_TRUE(h.modified(EditKind::Pose));
}

}  // namespace
}  // namespace skin
