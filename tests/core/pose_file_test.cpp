// Saving and loading poses as JSON by joint name.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/rig/generate.h"
#include "core/rig/pose_file.h"

namespace skin {
namespace {

TEST(PoseFile, RoundTripsEveryJoint) {
  Model m = makeEightInfluenceRig();
  Pose pose = restPose(m);
  setRotation(pose, 3, glm::angleAxis(0.7f, glm::normalize(glm::vec3(1, 2, 3))));
  pose.local[5].translation = glm::vec3(0.1f, 0.6f, -0.2f);
  pose.local[6].scale = glm::vec3(1.5f);
  const auto path = std::filesystem::temp_directory_path() / ("skinlab-pose-" + std::to_string(::getpid()) + ".json");
  ASSERT_TRUE(savePose(m, pose, path.string()).ok());
  Pose back = restPose(m);
  Warnings w;
  ASSERT_TRUE(loadPose(m, path.string(), back, w).ok());
  EXPECT_TRUE(w.empty());
  for (int j = 0; j < 8; ++j) {
    EXPECT_LT(glm::length(back.local[j].translation - pose.local[j].translation), 1e-6f) << j;
    EXPECT_GT(std::abs(glm::dot(back.local[j].rotation, pose.local[j].rotation)), 1 - 1e-6f) << j;
    EXPECT_LT(glm::length(back.local[j].scale - pose.local[j].scale), 1e-6f) << j;
  }
  std::filesystem::remove(path);
}

TEST(PoseFile, UnknownJointsWarnAndBadValuesFailWholly) {
  Model m = makeCandyWrapperRig();
  Pose pose = restPose(m);
  Warnings w;
  ASSERT_TRUE(poseFromJson(m, R"({"joints":{"Nobody":{"rotation":[0,0,0,1]},"Tip":{"translation":[2,0,0]}}})",
                           "p.json", pose, w)
                  .ok());
  ASSERT_EQ(w.items.size(), 1u);
  EXPECT_NE(w.items[0].find("joints.Nobody"), std::string::npos);
  EXPECT_EQ(pose.local[1].translation, glm::vec3(2, 0, 0));
  Pose before = pose;
  Status bad = poseFromJson(m, R"({"joints":{"Base":{"rotation":[0,0,1]},"Tip":{"translation":[9,9,9]}}})", "p.json",
                            pose, w);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("p.json: joints.Base.rotation"), std::string::npos) << bad.error().message;
  EXPECT_EQ(pose.local[1].translation, before.local[1].translation);  // nothing applied
  EXPECT_FALSE(poseFromJson(m, "[1,2]", "p.json", pose, w).ok());
}


// Limits and poles on the eight-joint tube (its joints are named, one name each).
IkSetup someSetup() {
  IkSetup ik;
  ik.limits.set(4, JointLimit::hinge(glm::normalize(glm::vec3(1, 0.2f, 0)), -0.1f, 2.5f));
  ik.limits.set(3, JointLimit::cone(glm::vec3(0, 1, 0), 1.2f, -0.7f, 0.4f));
  ik.poles[7] = glm::vec3(0.3f, 2.0f, -1.5f);
  ik.poles[5] = glm::vec3(-1, 0, 0.25f);
  return ik;
}

void expectSameSetup(const IkSetup& a, const IkSetup& b) {
  ASSERT_EQ(a.limits.size(), b.limits.size());
  for (const auto& [node, l] : a.limits.entries()) {
    const JointLimit* k = b.limits.find(node);
    ASSERT_NE(k, nullptr) << node;
    EXPECT_EQ(k->kind, l.kind) << node;
    EXPECT_LT(glm::length(k->axis - l.axis), 1e-6f) << node;
    EXPECT_EQ(k->minAngle, l.minAngle);
    EXPECT_EQ(k->maxAngle, l.maxAngle);
    EXPECT_EQ(k->swing, l.swing);
    EXPECT_EQ(k->minTwist, l.minTwist);
    EXPECT_EQ(k->maxTwist, l.maxTwist);
  }
  EXPECT_EQ(a.poles, b.poles);
}

std::string readAll(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(PoseFile, RoundTripsLimitsAndPolesByJointName) {
  Model m = makeEightInfluenceRig();
  Pose pose = restPose(m);
  setRotation(pose, 4, glm::angleAxis(0.5f, glm::vec3(1, 0, 0)));
  const IkSetup ik = someSetup();
  const auto dir = std::filesystem::temp_directory_path() / ("skinlab-ik-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "pose.json";
  ASSERT_TRUE(savePose(m, pose, ik, path.string()).ok());
  ASSERT_TRUE(savePose(m, pose, ik, path.string()).ok());  // over the file: replaced, not appended to
  // Atomic: one file, no temporary left beside it.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator{}), 1);
  const std::string text = readAll(path);
  EXPECT_NE(text.find("\"ik\""), std::string::npos);
  EXPECT_NE(text.find("\"" + m.nodes[4].name + "\""), std::string::npos);
  Pose back = restPose(m);
  IkSetup loaded;
  Warnings w;
  ASSERT_TRUE(loadPose(m, path.string(), back, loaded, w).ok());
  EXPECT_TRUE(w.empty()) << w.items[0];
  expectSameSetup(ik, loaded);
  EXPECT_GT(std::abs(glm::dot(back.local[4].rotation, pose.local[4].rotation)), 1 - 1e-6f);
  // The plain loader reads the same file's pose and ignores the rest.
  Pose plain = restPose(m);
  Warnings w2;
  ASSERT_TRUE(loadPose(m, path.string(), plain, w2).ok());
  EXPECT_TRUE(w2.empty());
  for (size_t j = 0; j < plain.local.size(); ++j) EXPECT_EQ(plain.local[j], back.local[j]) << j;
  std::filesystem::remove_all(dir);
}

TEST(PoseFile, AnOldFileLoadsAsBeforeAndLeavesTheSetup) {
  Model m = makeEightInfluenceRig();
  Pose pose = restPose(m);
  setRotation(pose, 2, glm::angleAxis(0.3f, glm::vec3(0, 0, 1)));
  pose.local[6].translation = glm::vec3(0.1f, 0.4f, 0);
  // What savePose wrote before IK setups existed, and a file written by hand in that format.
  for (const std::string& old : {poseToJson(m, pose), std::string(R"({"skinlabPose": 1, "joints": {")") + m.nodes[2].name +
                                                          R"(": {"rotation": [0, 0, 0.14943813, 0.98877108]}}})"}) {
    Pose a = restPose(m), b = restPose(m);
    Warnings wa, wb;
    IkSetup ik = someSetup();
    ASSERT_TRUE(poseFromJson(m, old, "old.json", a, wa).ok());
    ASSERT_TRUE(poseFromJson(m, old, "old.json", b, ik, wb).ok());
    for (size_t j = 0; j < a.local.size(); ++j) EXPECT_EQ(a.local[j], b.local[j]) << j;
    EXPECT_EQ(wa.items, wb.items);
    expectSameSetup(someSetup(), ik);  // untouched
  }
  EXPECT_EQ(poseToJson(m, pose).find("\"ik\""), std::string::npos);  // and the plain writer writes none
}

TEST(PoseFile, LimitsGoOverTheSetupJointByJoint) {
  Model m = makeEightInfluenceRig();
  const std::string j3 = m.nodes[3].name, j4 = m.nodes[4].name, j6 = m.nodes[6].name;
  IkSetup ik = someSetup();  // limits on 3 and 4, poles on 5 and 7
  Pose pose = restPose(m);
  Warnings w;
  const std::string text = R"({"joints": {}, "ik": {"limits": {")" + j3 + R"(": {"type": "none"}, ")" + j6 +
                           R"(": {"type": "hinge", "axis": [0, 0, 2], "min": 0, "max": 1.5}}, "poles": {")" + j6 +
                           R"(": [1, 2, 3]}}})";
  ASSERT_TRUE(poseFromJson(m, text, "p.json", pose, ik, w).ok());
  EXPECT_TRUE(w.empty());
  EXPECT_EQ(ik.limits.find(3), nullptr);  // freed
  ASSERT_NE(ik.limits.find(4), nullptr);  // not named: kept
  ASSERT_NE(ik.limits.find(6), nullptr);
  EXPECT_EQ(ik.limits.find(6)->axis, glm::vec3(0, 0, 1));  // normalised
  EXPECT_EQ(ik.poles.size(), 3u);
  EXPECT_EQ(ik.poles[6], glm::vec3(1, 2, 3));
}

TEST(PoseFile, MalformedLimitsAndPolesAreWarningsNamingFileAndEntry) {
  Model m = makeEightInfluenceRig();
  const std::string a = m.nodes[1].name, b = m.nodes[2].name, c = m.nodes[3].name, d = m.nodes[4].name,
                    e = m.nodes[5].name, f = m.nodes[6].name, g = m.nodes[7].name;
  const std::string text = R"({"joints": {")" + a + R"(": {"translation": [0, 0.7, 0]}},
    "ik": {"limits": {
      ")" + a + R"(": {"type": "hinge", "axis": [0, 0, 0], "min": 0, "max": 1},
      ")" + b + R"(": {"type": "hinge", "axis": [1, 0, 0], "min": 1, "max": 0},
      ")" + c + R"(": {"type": "twisty"},
      ")" + d + R"(": {"type": "cone", "axis": [0, 1, 0], "swing": "wide", "twist": [0, 1]},
      ")" + e + R"(": [1, 2, 3],
      ")" + f + R"(": {"type": "hinge", "axis": [1, 0, 0], "min": -5, "max": 1},
      "Nobody": {"type": "none"},
      ")" + g + R"(": {"type": "cone", "axis": [0, 1, 0], "swing": 1, "twist": [-0.5, 0.5]}},
    "poles": {")" + g + R"(": [1, "x", 3], ")" + a + R"(": {"x": 1}, "Nobody": [0, 0, 0]}}})";
  Pose pose = restPose(m);
  IkSetup ik;
  Warnings w;
  ASSERT_TRUE(poseFromJson(m, text, "p.json", pose, ik, w).ok());
  EXPECT_EQ(pose.local[1].translation, glm::vec3(0, 0.7f, 0));  // the pose applies
  // Only the good entry is taken.
  EXPECT_EQ(ik.limits.size(), 1u);
  EXPECT_NE(ik.limits.find(7), nullptr);
  EXPECT_TRUE(ik.poles.empty());
  ASSERT_EQ(w.items.size(), 10u);
  auto warned = [&](const std::string& entry, const std::string& why) {
    for (const auto& item : w.items)
      if (item.find("p.json: " + entry + ":") == 0 && item.find(why) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(warned("ik.limits." + a, "axis"));
  EXPECT_TRUE(warned("ik.limits." + b, "min > max"));
  EXPECT_TRUE(warned("ik.limits." + c, "twisty"));
  EXPECT_TRUE(warned("ik.limits." + d, "swing"));
  EXPECT_TRUE(warned("ik.limits." + e, "object"));
  EXPECT_TRUE(warned("ik.limits." + f, "[-pi, pi]"));
  EXPECT_TRUE(warned("ik.limits.Nobody", "no joint"));
  EXPECT_TRUE(warned("ik.poles." + g, "3 finite numbers"));
  EXPECT_TRUE(warned("ik.poles." + a, "3 finite numbers"));
  EXPECT_TRUE(warned("ik.poles.Nobody", "no joint"));

  // Sections of the wrong shape: warnings too.
  Warnings w2;
  ASSERT_TRUE(poseFromJson(m, R"({"joints": {}, "ik": [1]})", "q.json", pose, ik, w2).ok());
  ASSERT_EQ(w2.items.size(), 1u);
  EXPECT_EQ(w2.items[0].find("q.json: ik:"), 0u);
  Warnings w3;
  ASSERT_TRUE(poseFromJson(m, R"({"joints": {}, "ik": {"limits": 3, "poles": []}})", "q.json", pose, ik, w3).ok());
  EXPECT_EQ(w3.items.size(), 2u);

  // A bad transform fails the whole load: neither the pose nor the setup changes.
  IkSetup before = ik;
  Pose posed = pose;
  Warnings w4;
  const std::string bad = R"({"joints": {")" + a + R"(": {"scale": [1, 1]}}, "ik": {"limits": {")" + b +
                          R"(": {"type": "hinge", "axis": [1, 0, 0], "min": 0, "max": 1}}}})";
  EXPECT_FALSE(poseFromJson(m, bad, "r.json", posed, ik, w4).ok());
  expectSameSetup(before, ik);
  EXPECT_EQ(posed.local[1], pose.local[1]);
}

}  // namespace
}  // namespace skin
