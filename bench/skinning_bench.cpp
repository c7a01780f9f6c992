// The skinning kernels on each instruction-set path (isa: reference, avx2, avx512; a path the
// CPU lacks skips), with positions and normals, against a memcpy of the same bytes.
//
// A vertex is 24 bytes of positions and normals in, K u16 joints and K float weights in, and 24
// bytes of positions and normals out: 72 bytes at K = 4, 96 at K = 8. BM_Memcpy/V/K copies that
// many bytes per vertex (the kernel's reads plus writes, as one stream). Each kernel row has two
// ratios, taken right after the row (each the fastest of a few runs, which holds steadier than
// raw times on a shared machine): x_memcpy, its time over that of the copy of its own bytes, and
// x_lbs4, its time over LBS at K = 4 on the same path, vertex count and threads. Run with e.g.
// --benchmark_min_time=0.2 --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// (benchmark 1.7 takes seconds, no unit). Rows also report _min over the repetitions, which a
// busy machine disturbs less than the median.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <map>
#include <memory>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/skinning/fast.h"
#include "core/skinning/reference.h"

namespace {
using namespace skin;

size_t vertexBytes(int k) { return 24 + k * (sizeof(uint16_t) + sizeof(float)) + 24; }
constexpr int kJoints = 64;

enum class Stretch { Rigid, Uniform, General };

std::vector<glm::mat4> makeJoints(Stretch stretch) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), scale(0.5f, 2.0f);
  std::vector<glm::mat4> m(kJoints);
  for (auto& j : m) {
    glm::quat q = glm::normalize(glm::quat(u(rng), u(rng), u(rng), u(rng)));
    j = glm::translate(glm::mat4(1.0f), glm::vec3(u(rng), u(rng), u(rng))) * glm::mat4_cast(q);
    if (stretch == Stretch::Uniform) j = glm::scale(j, glm::vec3(100.0f));
    if (stretch == Stretch::General) j = glm::scale(j, glm::vec3(scale(rng), scale(rng), scale(rng)));
  }
  return m;
}

struct Mesh {
  std::vector<glm::vec3> positions, normals, outPositions, outNormals;
  std::vector<uint16_t> joints;
  std::vector<float> weights;
  SkinningJob job;
};

// Built once per shape: making a million vertices takes longer than a benchmark run.
const Mesh& mesh(size_t vertices, int k) {
  static std::map<std::pair<size_t, int>, std::unique_ptr<Mesh>> cache;
  std::unique_ptr<Mesh>& m = cache[{vertices, k}];
  if (m) return *m;
  m = std::make_unique<Mesh>();
  std::mt19937 rng(static_cast<unsigned>(vertices + k));
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), w01(0.01f, 1.0f);
  std::vector<uint16_t> all(kJoints);
  std::iota(all.begin(), all.end(), uint16_t(0));
  for (size_t v = 0; v < vertices; ++v) {
    m->positions.emplace_back(u(rng), u(rng), u(rng));
    m->normals.push_back(glm::normalize(glm::vec3(u(rng), u(rng), u(rng))));
    // k distinct joints with random weights summing to 1.
    std::shuffle(all.begin(), all.end(), rng);
    std::vector<float> w(k);
    for (float& x : w) x = w01(rng);
    float sum = std::accumulate(w.begin(), w.end(), 0.0f);
    for (int i = 0; i < k; ++i) {
      m->joints.push_back(all[i]);
      m->weights.push_back(w[i] / sum);
    }
  }
  m->outPositions.resize(vertices);
  m->outNormals.resize(vertices);
  SkinningJob& job = m->job;
  job.vertexCount = vertices;
  job.influences = k;
  job.positions = m->positions.data();
  job.normals = m->normals.data();
  job.joints = m->joints.data();
  job.weights = m->weights.data();
  job.outPositions = m->outPositions.data();
  job.outNormals = m->outNormals.data();
  return *m;
}

// The fastest of `runs` calls of fn, in seconds.
template <class Fn>
double bestSeconds(int runs, Fn&& fn) {
  double best = 1e30;
  for (int i = 0; i < runs; ++i) {
    auto t0 = std::chrono::steady_clock::now();
    fn();
    benchmark::ClobberMemory();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

double memcpySeconds(size_t vertices, int k) {
  std::vector<char> src(vertexBytes(k) * vertices, 1), dst(src.size(), 0);
  return bestSeconds(10, [&] { std::memcpy(dst.data(), src.data(), src.size()); });
}

double lbs4Seconds(KernelIsa isa, size_t vertices, int threads) {
  const Mesh& m = mesh(vertices, 4);
  const std::vector<glm::mat4> joints = makeJoints(Stretch::Rigid);
  return bestSeconds(5, [&] { skinLbsOn(isa, m.job, joints, threads); });
}

// The path of a row (its argument `arg`), labelled; a path the CPU lacks runs (as skinLbsOn
// does) the next one below it, which the label names.
KernelIsa pathOf(benchmark::State& state, int arg) {
  auto isa = static_cast<KernelIsa>(state.range(arg));
  if (!kernelIsaSupported(isa)) {
    std::string wanted = kernelIsaName(isa);
    while (!kernelIsaSupported(isa)) isa = static_cast<KernelIsa>(static_cast<int>(isa) - 1);
    state.SetLabel(std::string(kernelIsaName(isa)) + " (no " + wanted + ")");
  } else {
    state.SetLabel(kernelIsaName(isa));
  }
  return isa;
}

// Runs skin() as the benchmark loop and reports vertices per second, x_memcpy and x_lbs4.
template <class Fn>
void run(benchmark::State& state, const SkinningJob& job, KernelIsa isa, int threads, Fn&& skin) {
  auto start = std::chrono::steady_clock::now();
  for (auto _ : state) {
    skin();
    benchmark::ClobberMemory();
  }
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / state.iterations();
  state.SetItemsProcessed(state.iterations() * job.vertexCount);
  state.counters["x_memcpy"] = seconds / memcpySeconds(job.vertexCount, job.influences);
  state.counters["x_lbs4"] = seconds / lbs4Seconds(isa, job.vertexCount, threads);
}

void BM_Memcpy(benchmark::State& state) {
  const size_t vertices = state.range(0);
  std::vector<char> src(vertexBytes(static_cast<int>(state.range(1))) * vertices, 1), dst(src.size(), 0);
  for (auto _ : state) {
    std::memcpy(dst.data(), src.data(), src.size());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * vertices);
  state.SetBytesProcessed(state.iterations() * src.size());
}

void BM_Lbs(benchmark::State& state) {
  const Mesh& m = mesh(state.range(0), static_cast<int>(state.range(1)));
  const std::vector<glm::mat4> joints = makeJoints(Stretch::Rigid);
  const int threads = static_cast<int>(state.range(2));
  const KernelIsa isa = pathOf(state, 3);
  run(state, m.job, isa, threads, [&] { skinLbsOn(isa, m.job, joints, threads); });
}

void BM_Dqs(benchmark::State& state, Stretch stretch) {
  const Mesh& m = mesh(state.range(0), static_cast<int>(state.range(1)));
  const DqsPalette palette = makeDqsPalette(makeJoints(stretch));
  const StretchKind expected[] = {StretchKind::Identity, StretchKind::Uniform, StretchKind::General};
  if (palette.stretchKind != expected[static_cast<int>(stretch)]) return state.SkipWithError("unexpected stretch kind");
  const int threads = static_cast<int>(state.range(2));
  const KernelIsa isa = pathOf(state, 3);
  run(state, m.job, isa, threads, [&] { skinDqsOn(isa, m.job, palette, threads); });
}

// V, K, threads and isa (0 reference, 1 avx2, 2 avx512); the reference path on one thread only.
// Wall time throughout: the threaded runs spend most of their CPU time off the calling thread.
void kernelShapes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"V", "K", "threads", "isa"});
  for (int64_t v : {100'000, 1'000'000})
    for (int64_t k : {4, 8})
      for (int64_t isa : {2, 1, 0})
        for (int64_t threads : {1, 2})
          if (isa != 0 || threads == 1) b->Args({v, k, threads, isa});
}

double fastest(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end()); }

BENCHMARK(BM_Memcpy)->ArgNames({"V", "K"})->ArgsProduct({{100'000, 1'000'000}, {4, 8}})->UseRealTime()->ComputeStatistics("min", fastest);
BENCHMARK(BM_Lbs)->Apply(kernelShapes)->UseRealTime()->ComputeStatistics("min", fastest);
BENCHMARK_CAPTURE(BM_Dqs, rigid, Stretch::Rigid)->Apply(kernelShapes)->UseRealTime()->ComputeStatistics("min", fastest);
BENCHMARK_CAPTURE(BM_Dqs, uniform, Stretch::Uniform)->Apply(kernelShapes)->UseRealTime()->ComputeStatistics("min", fastest);
BENCHMARK_CAPTURE(BM_Dqs, general, Stretch::General)->Apply(kernelShapes)->UseRealTime()->ComputeStatistics("min", fastest);

}  // namespace

BENCHMARK_MAIN();
