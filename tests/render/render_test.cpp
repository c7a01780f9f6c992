// Pictures, as a user sees them: golden images from a table of cases, every shared model drawn
// without GL errors and covering a fair share of the frame, and the candy wrapper's LBS and DQS
// images differing where they should, at the joint.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <set>

#include <glm/gtc/quaternion.hpp>

#include "../core/test_paths.h"
#include "core/anim/sample.h"
#include "core/gltf/import.h"
#include "core/mesh/bounds.h"
#include "gl_test_context.h"
#include "render/gl/program.h"
#include "render/gpu_model.h"
#include "render/renderer.h"

namespace skin {
namespace {

namespace fs = std::filesystem;

struct Shot {
  render::RgbaImage image;
  render::Camera camera;
};

// Bends every joint of the model's skins by `degrees` about an axis across its bone (the
// direction to its first child), on top of the animation: LBS loses volume at every joint and
// DQS does not, so the two methods' pictures differ widely.
void bendEveryJoint(const Model& model, Pose& pose, float degrees) {
  std::set<int> joints;
  for (const Skin& skin : model.skins) joints.insert(skin.joints.begin(), skin.joints.end());
  for (int j : joints) {
    const Node& n = model.nodes[j];
    if (n.children.empty()) continue;
    const glm::vec3 bone = pose.local[n.children[0]].translation;
    if (glm::length(bone) < 1e-8f) continue;
    const glm::vec3 along = glm::normalize(bone);
    const glm::vec3 across =
        glm::normalize(glm::cross(along, std::abs(along.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0)));
    pose.local[j].rotation = glm::normalize(pose.local[j].rotation * glm::angleAxis(glm::radians(degrees), across));
  }
}

Shot shoot(const std::string& path, int animation, float time, const render::DrawSettings& settings, int w = 320,
           int h = 240, float bend = 0.0f) {
  test::glContext();
  Warnings warnings;
  auto model = importGltf(path, warnings);
  EXPECT_TRUE(model.ok()) << model.error().message;
  if (!model.ok()) return {};
  auto gpu = render::GpuModel::upload(*model, warnings);
  auto renderer = render::Renderer::create();
  EXPECT_TRUE(gpu.ok() && renderer.ok());
  Pose pose = restPose(*model);
  // Models without animations (Godette) are shot at rest.
  if (animation >= 0 && animation < static_cast<int>(model->animations.size()))
    applyAnimation(*model, model->animations[animation], time, pose);
  if (bend != 0.0f) bendEveryJoint(*model, pose, bend);
  (*gpu)->update(*model, pose);
  Bounds b = posedBounds(*model, pose, Method::Lbs);
  Shot s;
  s.camera = render::frame(b, 30.0f, 15.0f, float(w) / float(h));
  auto im = (*renderer)->renderImage(*model, **gpu, pose, s.camera, settings, w, h);
  EXPECT_TRUE(im.ok()) << im.error().message;
  EXPECT_EQ(render::gl::errorString(), "");
  if (im.ok()) s.image = std::move(*im);
  return s;
}

// Share of pixels that differ from the background.
double coverage(const render::RgbaImage& im) {
  const glm::u8vec4 bg = im.at(0, 0);
  size_t covered = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      glm::u8vec4 c = im.at(x, y);
      covered += std::abs(c.x - bg.x) + std::abs(c.y - bg.y) + std::abs(c.z - bg.z) > 6;
    }
  return double(covered) / (double(im.width) * im.height);
}

struct GoldenCase {
  const char* name;
  const char* file;  // relative to assets/ (project) or shared assets when it has a '/'
  int animation;
  float time;
  Method method;
  bool weights;
  bool skeleton;
  float bend = 0.0f;  // degrees every joint is bent on top of the animation (bendEveryJoint)
};

std::string resolve(const std::string& f) {
  return f.find('/') == std::string::npos ? test::projectAssets() + "/" + f : test::assetsDir() + "/" + f;
}

// Why these thresholds: llvmpipe draws the same pixels for the same input, but another Mesa
// version may rasterise edges or round shading a little differently. A real regression (a wrong
// pose, method, colour or camera) changes thousands of pixels by far more.
constexpr double kMaxMeanDifference = 1.5;     // per channel, of 255
constexpr double kMaxShareOfBadPixels = 0.01;  // pixels off by more than 24 in some channel

// A case named after a method (..._lbs, ..._dqs) must pin it (see kPinMargin): its pose makes the
// two methods' pictures differ widely, by the animation alone (the candy wrapper) or with every
// joint bent on top. RobotExpressive is skinned only in its hands, too small in the frame for
// any pose to make the methods differ much: its case is about the wave (morph targets, two skins,
// rigid parts) and is not named after a method.
const GoldenCase kGoldens[] = {
    {"candy_twist180_lbs", "candy_wrapper.glb", 0, 2.0f, Method::Lbs, false, false},
    {"candy_twist180_dqs", "candy_wrapper.glb", 0, 2.0f, Method::Dqs, false, false},
    {"candy_bend150_lbs", "candy_wrapper.glb", 1, 2.0f, Method::Lbs, false, true},
    {"candy_bend150_dqs", "candy_wrapper.glb", 1, 2.0f, Method::Dqs, false, true},
    {"candy_weights", "candy_wrapper.glb", 1, 1.0f, Method::Lbs, true, false},
    {"eight_wave_bent60_dqs", "eight_influences.glb", 0, 0.6f, Method::Dqs, false, true, 60.0f},
    {"cesiumman_bent120_lbs", "CesiumMan/CesiumMan.glb", 0, 1.0f, Method::Lbs, false, false, 120.0f},
    {"fox_walk_bent120_dqs", "Fox/Fox.glb", 1, 0.3f, Method::Dqs, false, false, 120.0f},
    {"robot_wave", "RobotExpressive/RobotExpressive.glb", 12, 0.9f, Method::Dqs, false, false},
};

// Only SKINLAB_UPDATE_GOLDEN=1 rewrites the goldens (and skips the comparisons); any other value,
// 0 included, compares as usual.
bool updatingGoldens() {
  const char* v = std::getenv("SKINLAB_UPDATE_GOLDEN");
  return v && std::string(v) == "1";
}

class Golden : public ::testing::TestWithParam<GoldenCase> {};

struct Difference {
  double mean = 0;   // per channel, of 255
  double share = 0;  // of pixels off by more than 24 in some channel
  bool matches() const { return mean <= kMaxMeanDifference && share <= kMaxShareOfBadPixels; }
};

Difference difference(const render::RgbaImage& got, const render::RgbaImage& want, render::RgbaImage* diff = nullptr) {
  double sum = 0;
  size_t bad = 0;
  for (int y = 0; y < got.height; ++y)
    for (int x = 0; x < got.width; ++x) {
      glm::ivec4 a(got.at(x, y)), b(want.at(x, y));
      glm::ivec4 d = glm::abs(a - b);
      int m = std::max({d.x, d.y, d.z});
      sum += d.x + d.y + d.z;
      bad += m > 24;
      if (diff) diff->set(x, y, glm::u8vec4(std::min(255, m * 8), m > 24 ? 255 : 0, 0, 255));
    }
  const double pixels = double(got.width) * got.height;
  return {sum / (3.0 * pixels), double(bad) / pixels};
}

// A case named after a method pins it: the other method's picture of the same pose must miss
// the golden by this many times a threshold, so that rendering with the wrong method fails.
constexpr double kPinMargin = 3.0;

std::string nameSuffix(const std::string& name) { return name.substr(name.rfind('_') + 1); }

TEST_P(Golden, MatchesTheStoredImage) {
  const GoldenCase& c = GetParam();
  render::DrawSettings s;
  s.method = c.method;
  s.weightView = c.weights;
  s.skeleton = c.skeleton;
  if (c.weights) s.weightNode = 1;  // the candy wrapper's Tip
  Shot shot = shoot(resolve(c.file), c.animation, c.time, s, 320, 240, c.bend);
  ASSERT_GT(shot.image.width, 0);
  const fs::path golden = fs::path(SKINLAB_GOLDEN_DIR) / (std::string(c.name) + ".png");
  if (updatingGoldens()) {
    ASSERT_TRUE(render::writePng(shot.image, golden.string()).ok());
    GTEST_SKIP() << "wrote " << golden;
  }
  auto want = render::readPng(golden.string());
  ASSERT_TRUE(want.ok()) << want.error().message << " (SKINLAB_UPDATE_GOLDEN=1 writes it)";
  ASSERT_EQ(want->width, shot.image.width);
  ASSERT_EQ(want->height, shot.image.height);
  render::RgbaImage diff(shot.image.width, shot.image.height);
  const Difference d = difference(shot.image, *want, &diff);
  std::printf("[ golden ] %-22s mean difference %.3f, %.4f%% pixels off\n", c.name, d.mean, 100 * d.share);
  if (!d.matches()) {
    fs::create_directories(SKINLAB_OUTPUT_DIR);
    const std::string base = std::string(SKINLAB_OUTPUT_DIR) + "/" + c.name;
    render::writePng(shot.image, base + ".actual.png");
    render::writePng(diff, base + ".diff.png");
    ADD_FAILURE() << c.name << ": mean difference " << d.mean << ", " << 100 * d.share << "% of pixels off; wrote "
                  << base << ".actual.png and .diff.png";
  }

  // Named after its method: the other method must not pass for it.
  const std::string suffix = nameSuffix(c.name);
  if (suffix == "lbs" || suffix == "dqs") {
    ASSERT_EQ(suffix, methodName(c.method)) << "the case's name and method disagree";
    s.method = c.method == Method::Lbs ? Method::Dqs : Method::Lbs;
    Shot other = shoot(resolve(c.file), c.animation, c.time, s, 320, 240, c.bend);
    ASSERT_EQ(other.image.width, want->width);
    const Difference o = difference(other.image, *want);
    std::printf("[ golden ] %-22s with %s instead: mean difference %.3f, %.4f%% pixels off\n", c.name,
                methodName(s.method), o.mean, 100 * o.share);
    EXPECT_TRUE(o.mean > kPinMargin * kMaxMeanDifference || o.share > kPinMargin * kMaxShareOfBadPixels)
        << c.name << " does not pin its method: drawn with " << methodName(s.method) << " it is off by a mean of "
        << o.mean << " and " << 100 * o.share << "% of pixels, within " << kPinMargin
        << " times the thresholds; pick a pose where the methods differ more";
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, Golden, ::testing::ValuesIn(kGoldens),
                         [](const ::testing::TestParamInfo<GoldenCase>& i) { return std::string(i.param.name); });

// The candy wrapper at 180 degrees: LBS pinches the joint to a point, DQS keeps its width. Both
// pictures share the camera, so the difference is measured where the joint projects.
TEST(Render, CandyWrapperMethodsDifferAtTheJoint) {
  render::DrawSettings s;
  s.method = Method::Lbs;
  Shot lbs = shoot(test::projectAssets() + "/candy_wrapper.glb", 0, 2.0f, s, 400, 300);
  s.method = Method::Dqs;
  Shot dqs = shoot(test::projectAssets() + "/candy_wrapper.glb", 0, 2.0f, s, 400, 300);
  // Project the joint (x = 1 on the axis) and count covered pixels in a column strip around it.
  const glm::mat4 vp = lbs.camera.projection(400.0f / 300.0f) * lbs.camera.view();
  glm::vec4 clip = vp * glm::vec4(1, 0, 0, 1);
  const int jx = static_cast<int>((clip.x / clip.w * 0.5f + 0.5f) * 400);
  auto height = [&](const render::RgbaImage& im) {
    const glm::u8vec4 bg = im.at(0, 0);
    int covered = 0;
    for (int y = 0; y < im.height; ++y) {
      glm::u8vec4 c = im.at(jx, y);
      covered += std::abs(c.x - bg.x) + std::abs(c.y - bg.y) + std::abs(c.z - bg.z) > 6;
    }
    return covered;
  };
  const int hl = height(lbs.image), hd = height(dqs.image);
  std::printf("[ candy wrapper ] covered pixels in the joint's column: LBS %d, DQS %d\n", hl, hd);
  EXPECT_LT(hl * 5, hd);  // the pinch is under a fifth of the tube's width
  EXPECT_GT(hd, 20);
}

class EveryModel : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryModel, RendersAndCoversTheFrame) {
  render::DrawSettings s;
  for (Method m : {Method::Lbs, Method::Dqs}) {
    s.method = m;
    Shot shot = shoot(GetParam(), 0, 0.3f, s);
    ASSERT_GT(shot.image.width, 0);
    double cov = coverage(shot.image);
    std::printf("[ coverage ] %-24s %s %.1f%% of the frame\n", fs::path(GetParam()).filename().c_str(), methodName(m),
                100 * cov);
    EXPECT_GT(cov, 0.03);
    EXPECT_LT(cov, 0.95);
  }
}

std::vector<std::string> sharedModels() { return test::sharedModelFiles(); }

INSTANTIATE_TEST_SUITE_P(Shared, EveryModel, ::testing::ValuesIn(sharedModels()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n = fs::path(info.param).filename().string() + "_" + std::to_string(info.index);
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace skin
