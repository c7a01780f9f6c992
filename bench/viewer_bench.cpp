// What the viewer does on the CPU each frame the pose changes, on the largest shared model
// (BrainStem, 34k vertices) and the candy-wrapper rig: the LBS/DQS comparison behind the
// metrics panel and the difference legend, and forward kinematics for picking. A memcpy of the
// model's positions and normals is measured beside them, so ratios hold on a noisy machine.
#include <benchmark/benchmark.h>

#include <cstring>
#include <filesystem>

#include "core/anim/sample.h"
#include "core/gltf/import.h"
#include "core/rig/generate.h"
#include "core/skinning/compare.h"

namespace {

using namespace skin;

Model loadOrSkip(benchmark::State& state, const std::string& name) {
  if (name == "candy_wrapper") return makeCandyWrapperRig();
  const auto path = std::filesystem::path(SKINLAB_SHARED_DIR) / "assets" / name / (name + ".glb");
  Warnings w;
  auto m = importGltf(path.string(), w);
  if (!m) state.SkipWithError(("cannot load " + path.string()).c_str());
  return m ? std::move(*m) : Model{};
}

Pose animatedPose(const Model& m) {
  Pose p = restPose(m);
  if (!m.animations.empty()) applyAnimation(m, m.animations[0], 0.5f * (m.animations[0].start + m.animations[0].end), p);
  return p;
}

void BM_Comparison(benchmark::State& state, std::string name) {
  const Model m = loadOrSkip(state, name);
  const auto draws = skinnedDraws(m);
  const MethodComparer comparer(m, draws);
  const Pose pose = animatedPose(m);
  size_t vertices = 0;
  for (const auto& d : draws) vertices += m.meshes[m.nodes[d.node].mesh].primitives[d.primitive].positions.size();
  for (auto _ : state) benchmark::DoNotOptimize(comparer.compare(m, draws, pose));
  state.counters["vertices"] = static_cast<double>(vertices);
}

void BM_MemcpyOfVertices(benchmark::State& state, std::string name) {
  const Model m = loadOrSkip(state, name);
  size_t vertices = 0;
  for (const auto& d : skinnedDraws(m)) vertices += m.meshes[m.nodes[d.node].mesh].primitives[d.primitive].positions.size();
  // Positions and normals in and out, for each of the two methods.
  std::vector<char> a(vertices * 24 * 2), b(a.size());
  for (auto _ : state) {
    std::memcpy(b.data(), a.data(), a.size());
    benchmark::ClobberMemory();
  }
}

void BM_WorldTransforms(benchmark::State& state, std::string name) {
  const Model m = loadOrSkip(state, name);
  const Pose pose = animatedPose(m);
  for (auto _ : state) benchmark::DoNotOptimize(worldTransforms(m, pose));
}

}  // namespace

BENCHMARK_CAPTURE(BM_Comparison, brainstem, std::string("BrainStem"))->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_MemcpyOfVertices, brainstem, std::string("BrainStem"))->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Comparison, candy_wrapper, std::string("candy_wrapper"))->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_WorldTransforms, brainstem, std::string("BrainStem"))->UseRealTime();
BENCHMARK_MAIN();
