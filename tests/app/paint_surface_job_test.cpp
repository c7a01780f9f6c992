// The brush's surface prepared on a thread (large meshes, paint mode) is the one the session
// makes on first use: the same hits, the same dabs; a dab while it is being prepared waits for
// it; a preparation from before the pose changed is posed again, and one from before the mesh
// changed is dropped.
#include <gtest/gtest.h>

#include "app/binding.h"
#include "app/viewer_state.h"
#include "core/rig/large_rig.h"

namespace skin {
namespace {

struct Session {
  explicit Session(bool background) {
    app::LoadedModel loaded;
    loaded.model = makeLargeRig(10000);
    loaded.displayName = "large";
    app::adoptModel(s, std::move(loaded), "");
    app::setAnimation(s, -1);
    s.paintMode = true;
    // Every mesh on a thread, or none.
    s.paint.backgroundFrom = background ? 0 : static_cast<size_t>(-1);
    app::select(s, s.doc.model.skins[0].joints[3]);
    cam.target = s.restBounds.center();
    cam.distance = 1.2f * s.restBounds.diagonal();
  }
  RayHit pickAt(glm::vec2 cursor) { return s.painter->pick(s, cam, size, cursor); }
  app::ViewerState s;
  render::Camera cam;
  glm::vec2 size{400, 300};
};

void expectSameHit(const RayHit& a, const RayHit& b) {
  ASSERT_EQ(a.hit, b.hit);
  if (!a.hit) return;
  EXPECT_EQ(a.part, b.part);
  EXPECT_EQ(a.triangle, b.triangle);
  EXPECT_EQ(a.nearestVertex, b.nearestVertex);
  EXPECT_EQ(a.point, b.point);
}

// A grid over the viewport, on the figure and beside it.
std::vector<glm::vec2> cursors() {
  std::vector<glm::vec2> out;
  for (int y = 15; y < 300; y += 30)
    for (int x = 20; x < 400; x += 40) out.emplace_back(x, y);
  return out;
}
const glm::vec2 kCentre{200, 150};

TEST(PaintSurfaceJob, PicksAndDabsAsTheSurfaceMadeOnFirstUse) {
  Session lazy(false), prepared(true);
  prepared.s.painter->prepare(prepared.s);
  EXPECT_TRUE(prepared.s.painter->preparing());
  EXPECT_GT(prepared.s.painter->preparingTriangles(), 10000u);
  lazy.s.painter->prepare(lazy.s);
  EXPECT_FALSE(lazy.s.painter->preparing()) << "below its threshold: made on first use";
  prepared.s.painter->awaitSurface(prepared.s);
  EXPECT_FALSE(prepared.s.painter->preparing());
  int hits = 0;
  for (glm::vec2 c : cursors()) {
    const RayHit a = lazy.pickAt(c), b = prepared.pickAt(c);
    expectSameHit(a, b);
    hits += a.hit;
  }
  EXPECT_GE(hits, 10);
  // The same dab changes the same vertices to the same weights.
  const RayHit hit = lazy.pickAt(kCentre);
  ASSERT_TRUE(hit.hit);
  const float radius = 0.1f * lazy.s.restBounds.diagonal();
  const size_t changed = lazy.s.painter->dab(lazy.s, hit, radius, lazy.cam.eye());
  EXPECT_GT(changed, 20u);
  EXPECT_EQ(prepared.s.painter->dab(prepared.s, prepared.pickAt(kCentre), radius, prepared.cam.eye()), changed);
  const Primitive& a = lazy.s.doc.model.meshes[0].primitives[0];
  const Primitive& b = prepared.s.doc.model.meshes[0].primitives[0];
  EXPECT_EQ(a.joints, b.joints);
  EXPECT_EQ(a.weights, b.weights);
}

TEST(PaintSurfaceJob, ADabWhileItIsPreparedWaitsForIt) {
  Session lazy(false), prepared(true);
  const RayHit hit = lazy.pickAt(kCentre);
  ASSERT_TRUE(hit.hit);
  prepared.s.painter->prepare(prepared.s);
  const float radius = 0.1f * lazy.s.restBounds.diagonal();
  // The hit from the other session: picking here could find nothing until the surface lands.
  const size_t changed = prepared.s.painter->dab(prepared.s, hit, radius, prepared.cam.eye());
  EXPECT_FALSE(prepared.s.painter->preparing());
  EXPECT_EQ(changed, lazy.s.painter->dab(lazy.s, hit, radius, lazy.cam.eye()));
  EXPECT_EQ(lazy.s.doc.model.meshes[0].primitives[0].weights, prepared.s.doc.model.meshes[0].primitives[0].weights);
  // Fills wait too, and find the same island.
  prepared.s.painter->prepare(prepared.s);  // made: nothing to start
  EXPECT_FALSE(prepared.s.painter->preparing());
  EXPECT_EQ(prepared.s.painter->floodFill(prepared.s, &hit, 1.0f), lazy.s.painter->floodFill(lazy.s, &hit, 1.0f));
}

TEST(PaintSurfaceJob, APoseChangedMeanwhileIsPosedAgain) {
  Session lazy(false), prepared(true);
  prepared.s.painter->prepare(prepared.s);
  for (Session* t : {&lazy, &prepared}) {
    const int joint = t->s.doc.model.skins[0].joints[3];
    t->s.doc.pose.local[joint].rotation = glm::angleAxis(0.8f, glm::vec3(0, 0, 1));
    app::poseChanged(t->s);
  }
  prepared.s.painter->awaitSurface(prepared.s);
  for (glm::vec2 c : cursors()) expectSameHit(lazy.pickAt(c), prepared.pickAt(c));
}

TEST(PaintSurfaceJob, AMeshChangedMeanwhileIsNotPreparedFromTheOldOne) {
  Session prepared(true);
  prepared.s.painter->prepare(prepared.s);
  // The mesh moves away from the view's centre (as a binding baking a transform would).
  for (auto& p : prepared.s.doc.model.meshes[0].primitives[0].positions) p.x += 100.0f;
  app::modelChanged(prepared.s);
  EXPECT_FALSE(prepared.s.painter->preparing());
  EXPECT_FALSE(prepared.pickAt(kCentre).hit) << "trees of the old place";
  prepared.cam.target.x += 100.0f;
  EXPECT_TRUE(prepared.pickAt(kCentre).hit);
}

}  // namespace
}  // namespace skin
