// Automatic weights on generated closed tubes with a chain of 20 bones along them: about 35k
// vertices (BrainStem's size) and 100k. Envelope, bone heat (visibility tests, cotangent
// Laplacian, one sparse factorisation, 20 solves) and bounded biharmonic weights (one shared
// factorisation, then an active-set method per bone on its support). The tube hides BBW's cost,
// since its bounds stay almost inactive; the generated 67-joint humanoid (humanoid_rig.h, ~30k
// vertices, separate fingers) is where they bite, so heat and BBW run on it side by side:
// BM_Bbw/humanoid67 over BM_Heat/humanoid67 is the ratio to watch.
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/weights/bbw.h"
#include "humanoid_rig.h"

namespace {

using namespace skin;

struct Tube {
  Primitive prim;
  std::vector<weights::Bone> bones;
};

// `rings` x `around` vertices on a tube of length 10 along x, radius 0.5, capped at both ends.
Tube makeTube(int rings, int around, int boneCount) {
  Tube t;
  Primitive& p = t.prim;
  for (int r = 0; r < rings; ++r)
    for (int a = 0; a < around; ++a) {
      const float ang = 6.2831853f * a / around, x = 10.0f * r / (rings - 1);
      p.positions.push_back({x, 0.5f * std::cos(ang), 0.5f * std::sin(ang)});
    }
  for (int r = 0; r + 1 < rings; ++r)
    for (int a = 0; a < around; ++a) {
      const uint32_t i = r * around + a, j = r * around + (a + 1) % around;
      p.indices.insert(p.indices.end(), {i, j, i + static_cast<uint32_t>(around), j, j + static_cast<uint32_t>(around),
                                         i + static_cast<uint32_t>(around)});
    }
  const uint32_t c0 = static_cast<uint32_t>(p.positions.size());
  p.positions.push_back({0, 0, 0});
  p.positions.push_back({10, 0, 0});
  for (int a = 0; a < around; ++a) {
    const uint32_t i = a, j = (a + 1) % around, last = (rings - 1) * around;
    p.indices.insert(p.indices.end(), {c0, j, i, c0 + 1, last + i, last + j});
  }
  for (int b = 0; b < boneCount; ++b)
    t.bones.push_back({b, {10.0f * b / boneCount, 0, 0}, {10.0f * (b + 1) / boneCount, 0, 0}});
  return t;
}

void BM_Envelope(benchmark::State& state) {
  const Tube t = makeTube(static_cast<int>(state.range(0)), 100, 20);
  const auto env = weights::defaultEnvelopes(t.bones, t.prim.positions);
  for (auto _ : state) benchmark::DoNotOptimize(weights::envelopeWeights(t.bones, env, t.prim.positions, 4));
  state.counters["vertices"] = static_cast<double>(t.prim.vertexCount());
}

void BM_Heat(benchmark::State& state) {
  const Tube t = makeTube(static_cast<int>(state.range(0)), 100, 20);
  for (auto _ : state) benchmark::DoNotOptimize(weights::heatWeights(t.prim, t.bones, 4));
  state.counters["vertices"] = static_cast<double>(t.prim.vertexCount());
}

void BM_Bbw(benchmark::State& state) {
  const Tube t = makeTube(static_cast<int>(state.range(0)), 100, 20);
  int iterations = 0;
  for (auto _ : state) {
    const auto r = weights::bbwWeights(t.prim, t.bones, 4);
    iterations = r.activeSetIterations;
  }
  state.counters["vertices"] = static_cast<double>(t.prim.vertexCount());
  state.counters["active_set_iterations"] = iterations;
}

const bench::HumanoidRig& humanoid() {
  static const bench::HumanoidRig rig = bench::makeHumanoid();
  return rig;
}

void BM_HeatHumanoid(benchmark::State& state) {
  const bench::HumanoidRig& h = humanoid();
  for (auto _ : state) benchmark::DoNotOptimize(weights::heatWeights(h.prim, h.bones, 4));
  state.counters["vertices"] = static_cast<double>(h.prim.vertexCount());
  state.counters["bones"] = static_cast<double>(h.bones.size());
}

void BM_BbwHumanoid(benchmark::State& state) {
  const bench::HumanoidRig& h = humanoid();
  weights::BbwResult r;
  for (auto _ : state) r = weights::bbwWeights(h.prim, h.bones, 4);
  state.counters["vertices"] = static_cast<double>(h.prim.vertexCount());
  state.counters["bones"] = static_cast<double>(h.bones.size());
  state.counters["active_set_iterations"] = r.activeSetIterations;
  state.counters["bound_violation"] = r.worstBoundViolation;
  if (r.worstBoundViolation > 0) state.SkipWithError("BBW left the bounds");
}

}  // namespace

BENCHMARK(BM_HeatHumanoid)->Name("BM_Heat/humanoid67")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);
BENCHMARK(BM_BbwHumanoid)->Name("BM_Bbw/humanoid67")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_Envelope)->ArgName("rings")->Arg(350)->Arg(1000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Heat)->ArgName("rings")->Arg(350)->Arg(1000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);
BENCHMARK(BM_Bbw)->ArgName("rings")->Arg(350)->Arg(1000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_MAIN();
