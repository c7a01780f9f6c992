// `skinlab retarget` in-process: the CMU walk onto RobotExpressive (automatic map) and CesiumMan
// (the committed map file) writes the rig again with the new clip appended, which loads back
// with its keys; the report ends with the two summary lines; existing outputs need --force;
// errors name the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <unistd.h>

#include "../core/test_paths.h"
#include "cli/commands.h"
#include "common/cli_run.h"
#include "core/gltf/import.h"
#include "core/motion/joint_map.h"

namespace skin {
namespace {

namespace fs = std::filesystem;

struct Captured {
  int code;
  std::string out, err;
};

Captured run(std::vector<std::string> args) {
  std::stringstream out, err;
  auto* oldOut = std::cout.rdbuf(out.rdbuf());
  auto* oldErr = std::cerr.rdbuf(err.rdbuf());
  const int code = test::runCli(std::move(args), cli::runRetarget);
  std::cout.rdbuf(oldOut);
  std::cerr.rdbuf(oldErr);
  return {code, out.str(), err.str()};
}

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("skinlab_retarget_" + std::to_string(getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

const std::string kWalk = test::sharedDir() + "/motion/131_01.bvh";
const std::string kRobot = test::assetsDir() + "/RobotExpressive/RobotExpressive.glb";
const std::string kCesium = test::assetsDir() + "/CesiumMan/CesiumMan.glb";
const std::string kCesiumMap = std::string(SKINLAB_SOURCE_TESTS) + "/data/maps/cesiumman_cmu.json";

std::vector<std::string> lines(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(RetargetCommand, WalkOntoRobotExpressiveSavesTheClip) {
  TempDir dir;
  const std::string out = dir / "robot_walk.glb", map = dir / "map.json";
  auto r = run({"skinlab", "retarget", kRobot, kWalk, "--fps", "15", "--report", "--save-map", map, "-o", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto text = lines(r.out);
  ASSERT_GE(text.size(), 3u) << r.out;
  EXPECT_EQ(text[text.size() - 2].rfind("limb direction error: mean ", 0), 0u) << r.out;
  EXPECT_EQ(text.back().rfind("foot skating: ", 0), 0u) << r.out;
  Warnings w;
  auto original = importGltf(kRobot, w);
  auto saved = importGltf(out, w);
  ASSERT_TRUE(original && saved) << (saved ? "" : saved.error().message);
  ASSERT_EQ(saved->animations.size(), original->animations.size() + 1);
  const Animation& clip = saved->animations.back();
  EXPECT_EQ(clip.name, "131_01");
  EXPECT_GE(clip.channels.size(), 16u);
  EXPECT_NEAR(clip.duration(), 993 / 120.0, 1.0 / 15);
  for (const AnimChannel& c : clip.channels) EXPECT_EQ(clip.samplers[c.sampler].times.size(), clip.samplers[0].times.size());
  // The file's own clips are still there, unchanged in count of channels.
  for (size_t i = 0; i < original->animations.size(); ++i)
    EXPECT_EQ(saved->animations[i].channels.size(), original->animations[i].channels.size()) << i;
  // The map as used loads back.
  auto m = readJointMap(map);
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_GE(m->entries.size(), 16u);
  // Once written, the output is not replaced without --force.
  auto again = run({"skinlab", "retarget", kRobot, kWalk, "--fps", "15", "-o", out});
  EXPECT_EQ(again.code, 1);
  EXPECT_NE(again.err.find(out), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("--force"), std::string::npos) << again.err;
  EXPECT_EQ(run({"skinlab", "retarget", kRobot, kWalk, "--fps", "15", "--force", "-o", out}).code, 0);
}

TEST(RetargetCommand, CesiumManThroughItsMapFile) {
  TempDir dir;
  const std::string out = dir / "cesium_walk.glb";
  auto r = run({"skinlab", "retarget", kCesium, kWalk, "--map", kCesiumMap, "--fps", "15", "--report", "-o", out});
  ASSERT_EQ(r.code, 0) << r.err;
  Warnings w;
  auto saved = importGltf(out, w);
  ASSERT_TRUE(saved) << saved.error().message;
  ASSERT_EQ(saved->animations.size(), 2u);
  EXPECT_EQ(saved->animations[1].name, "131_01");
  EXPECT_GE(saved->animations[1].channels.size(), 19u);
}

TEST(RetargetCommand, Errors) {
  TempDir dir;
  const std::string out = dir / "x.glb";
  auto missing = run({"skinlab", "retarget", kRobot, dir / "nope.bvh", "-o", out});
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.err.find("nope.bvh"), std::string::npos) << missing.err;
  // A map naming joints neither skeleton has.
  const std::string bad = dir / "bad_map.json";
  std::ofstream(bad) << R"({"pairs": {"NoSuchJoint": "Head", "Hips": "NoSuchTarget"}})";
  auto badMap = run({"skinlab", "retarget", kRobot, kWalk, "--map", bad, "-o", out});
  EXPECT_EQ(badMap.code, 1);
  for (const char* part : {"bad_map.json", "'NoSuchJoint'", "'NoSuchTarget'"})
    EXPECT_NE(badMap.err.find(part), std::string::npos) << badMap.err;
  const std::string broken = dir / "broken.json";
  std::ofstream(broken) << "{ nope";
  auto brokenMap = run({"skinlab", "retarget", kRobot, kWalk, "--map", broken, "-o", out});
  EXPECT_EQ(brokenMap.code, 1);
  EXPECT_NE(brokenMap.err.find("broken.json"), std::string::npos) << brokenMap.err;
  EXPECT_EQ(run({"skinlab", "retarget", kRobot, kWalk, "--scale", "big", "-o", out}).code, 2);
  EXPECT_EQ(run({"skinlab", "retarget", kRobot, kWalk, "--fps", "0", "-o", out}).code, 2);
  EXPECT_EQ(run({"skinlab", "retarget", kRobot, kWalk}).code, 2);  // no -o
  EXPECT_EQ(run({"skinlab", "retarget", kRobot, "-o", out}).code, 2);  // no motion
  auto skin = run({"skinlab", "retarget", kRobot, kWalk, "--skin", "7", "-o", out});
  EXPECT_EQ(skin.code, 1);
  EXPECT_NE(skin.err.find("skin 7"), std::string::npos) << skin.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace skin
