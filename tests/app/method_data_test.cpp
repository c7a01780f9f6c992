// The viewer's precomputations off the UI thread (app/method_data.h): a deferred cache hands
// out nothing, then stale data, never computes itself; the job makes what was asked for, lands
// only on the weights it copied, and follows the chosen parameter values. A method registered
// here records what it was made from, so each step can be seen.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "app/method_data.h"
#include "app/viewer_state.h"

namespace skin {
namespace {

struct SeenData : MethodData {
  float firstWeight = 0;  // the weight of vertex 0's first slot when it was made
  double value = 0;       // the parameter it was made with
};

std::atomic<int> made{0};
std::atomic<bool> slow{false};

std::shared_ptr<const MethodData> precomputeSeen(const Model& model, const SkinnedDraw& d,
                                                 const MethodParameterValues& values, const MethodProgress& progress) {
  ++made;
  // Slow on request, so that a test can change the weights while it runs; honours cancel.
  for (int i = 0; slow && i < 400; ++i) {
    if (progress.cancelled()) return nullptr;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  auto data = std::make_shared<SeenData>();
  data->firstWeight = model.meshes[model.nodes[d.node].mesh].primitives[d.primitive].weights[0];
  data->value = values.at(0);
  data->summary = "made with " + std::to_string(values[0]);
  return data;
}

const SkinningMethod kSeen = {
    "seen",
    "Seen",
    "a test method that records its precomputation",
    [](const SkinningJob& job, const JointFrame& joints, const MethodData*, int) {
      // The kernel itself is LBS: the tests look at the data.
      runMethod(Method::Lbs, job, joints, nullptr, true, 1);
    },
    nullptr,
    precomputeSeen,
    {"lbs", "", ""},
    {{"value", "value", "what the data is made with", 1.0, 0.0, 10.0, false}},
};

Method seen() {
  if (!findMethod("seen")) registerSkinningMethod(kSeen);
  return *findMethod("seen");
}

app::ViewerState candy() {
  app::ViewerState s;
  app::adoptModel(s, app::builtInCandyWrapper(), "");
  return s;
}

const SeenData* dataOf(app::ViewerState& s) {
  return static_cast<const SeenData*>(
      s.methodData.get(seen(), s.doc.model, s.draws, 0, s.view.methodSettings.values(seen())));
}

TEST(MethodData, TheDeferredCacheNeverComputesAndTheJobFillsIt) {
  app::ViewerState s = candy();
  Method m = seen();
  made = 0;
  app::pumpMethodData(s);  // makes the cache deferred
  EXPECT_EQ(dataOf(s), nullptr);  // asked for, not made on this thread
  EXPECT_EQ(made.load(), 0);
  EXPECT_EQ(app::methodDataStatus(s, m).empty(), false);
  ASSERT_TRUE(app::waitForMethodData(s, 20));
  ASSERT_NE(dataOf(s), nullptr);
  EXPECT_EQ(made.load(), 1);
  EXPECT_EQ(app::methodDataStatus(s, m), "");
  EXPECT_EQ(s.methodDataNotes["seen"], "made with 1.000000");
}

TEST(MethodData, AWeightEditLeavesStaleDataUntilTheNewIsMade) {
  app::ViewerState s = candy();
  app::pumpMethodData(s);
  dataOf(s);
  ASSERT_TRUE(app::waitForMethodData(s, 20));
  const float before = dataOf(s)->firstWeight;
  auto& prim = s.doc.model.meshes[s.doc.model.nodes[s.draws[0].node].mesh].primitives[s.draws[0].primitive];
  prim.weights[0] = before == 0.25f ? 0.5f : 0.25f;
  const float after = prim.weights[0];
  app::weightsChanged(s);
  // Stale: still drawn from the old data while the job runs.
  ASSERT_NE(dataOf(s), nullptr);
  EXPECT_EQ(dataOf(s)->firstWeight, before);
  EXPECT_EQ(app::methodDataStatus(s, seen()).rfind("stale", 0), 0u);
  ASSERT_TRUE(app::waitForMethodData(s, 20));
  EXPECT_EQ(dataOf(s)->firstWeight, after);
}

TEST(MethodData, AJobOnOldWeightsIsCancelledAndItsResultDropped) {
  app::ViewerState s = candy();
  slow = true;
  app::pumpMethodData(s);
  dataOf(s);
  app::pumpMethodData(s);  // starts the (slow) job
  ASSERT_NE(s.methodJob, nullptr);
  auto& prim = s.doc.model.meshes[s.doc.model.nodes[s.draws[0].node].mesh].primitives[s.draws[0].primitive];
  prim.weights[0] = 0.125f;
  app::weightsChanged(s);
  app::pumpMethodData(s);  // sees the job is on old weights
  EXPECT_TRUE(s.methodJob == nullptr || s.methodJob->cancelled());
  slow = false;
  dataOf(s);
  ASSERT_TRUE(app::waitForMethodData(s, 20));
  ASSERT_NE(dataOf(s), nullptr);
  EXPECT_EQ(dataOf(s)->firstWeight, 0.125f);
}

TEST(MethodData, NewParameterValuesAreMadeAndOldRequestsDropped) {
  app::ViewerState s = candy();
  app::pumpMethodData(s);
  dataOf(s);
  ASSERT_TRUE(app::waitForMethodData(s, 20));
  EXPECT_EQ(dataOf(s)->value, 1.0);
  made = 0;
  // Two values chosen in a row before any job ran: only the last is made.
  s.view.methodSettings.set(seen(), "value", 2.0);
  dataOf(s);
  s.view.methodSettings.set(seen(), "value", 3.0);
  dataOf(s);
  ASSERT_TRUE(app::waitForMethodData(s, 20));
  EXPECT_EQ(dataOf(s)->value, 3.0);
  EXPECT_EQ(made.load(), 1);
}

TEST(MethodData, TheComparisonFollowsTheDataThatLands) {
  app::ViewerState s = candy();
  s.view.methods[1] = seen();
  s.view.viewportCount = 2;
  app::pumpMethodData(s);
  app::refreshComparison(s, true);
  const uint64_t first = s.comparisonKey.methodData;
  ASSERT_TRUE(app::waitForMethodData(s, 20));
  app::refreshComparison(s, true);
  EXPECT_NE(s.comparisonKey.methodData, first);  // measured again once the data was there
}

}  // namespace
}  // namespace skin
