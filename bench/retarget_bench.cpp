// Retargeting the CMU walk (131_01.bvh, 994 frames at 120 fps, 31 joints) at its full frame rate
// onto the shared humanoids: Godette (68 joints, the largest real humanoid rig here; the issue's
// bound is 100 ms for a 65-joint rig), RobotExpressive (43 joints per skin, feet moved with the
// legs) and CesiumMan (19 joints, through its map file). The automatic joint map is timed apart.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "core/gltf/import.h"
#include "core/motion/bvh_model.h"
#include "core/motion/joint_map.h"
#include "core/motion/retarget.h"

namespace {
using namespace skin;

const std::string kShared = SKINLAB_SHARED_DIR;

const BvhImport* walk() {
  static std::unique_ptr<BvhImport> cached;
  if (!cached) {
    Warnings w;
    auto b = importBvh(kShared + "/motion/131_01.bvh", 0, w);
    if (!b) return nullptr;
    cached = std::make_unique<BvhImport>(std::move(*b));
  }
  return cached.get();
}

const Model* rig(const std::string& path) {
  static std::map<std::string, std::unique_ptr<Model>> cache;
  auto& m = cache[path];
  if (!m) {
    Warnings w;
    auto loaded = importGltf(kShared + "/" + path, w);
    if (!loaded) return nullptr;
    m = std::make_unique<Model>(std::move(*loaded));
  }
  return m.get();
}

void BM_Retarget(benchmark::State& state, const std::string& path, const std::string& mapFile) {
  const BvhImport* source = walk();
  const Model* target = rig(path);
  if (!source || !target || source->model.animations.empty()) return state.SkipWithError("shared data missing");
  JointMap map = autoMap(source->model, *target);
  if (!mapFile.empty()) {
    auto file = readJointMap(std::string(SKINLAB_SOURCE_DIR) + "/tests/data/maps/" + mapFile);
    if (!file) return state.SkipWithError(file.error().message.c_str());
    map = overrideJointMap(map, *file);
  }
  int frames = 0;
  for (auto _ : state) {
    auto r = retarget(source->model, source->model.animations[0], *target, map);
    if (!r) return state.SkipWithError(r.error().message.c_str());
    frames = r->report.frames;
    benchmark::DoNotOptimize(r->clip.samplers.data());
  }
  size_t joints = 0;
  for (const Skin& s : target->skins) joints = std::max(joints, s.joints.size());
  state.counters["frames"] = frames;
  state.counters["target_joints"] = static_cast<double>(joints);
  state.counters["mapped"] = static_cast<double>(map.entries.size());
}

void BM_AutoMap(benchmark::State& state, const std::string& path) {
  const BvhImport* source = walk();
  const Model* target = rig(path);
  if (!source || !target) return state.SkipWithError("shared data missing");
  for (auto _ : state) benchmark::DoNotOptimize(autoMap(source->model, *target).entries.data());
}

BENCHMARK_CAPTURE(BM_Retarget, Godette, std::string("real-world/Godette/Godette_vrm_v4.vrm"), std::string())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Retarget, RobotExpressive, std::string("assets/RobotExpressive/RobotExpressive.glb"), std::string())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Retarget, CesiumMan, std::string("assets/CesiumMan/CesiumMan.glb"), std::string("cesiumman_cmu.json"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AutoMap, Godette, std::string("real-world/Godette/Godette_vrm_v4.vrm"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_AutoMap, RobotExpressive, std::string("assets/RobotExpressive/RobotExpressive.glb"))
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
