// The fast skinning kernels, with positions and normals, against a memcpy of the vertex stream.
//
// With 4 influences a vertex is 72 bytes of stream (position, normal, 4 u16 joints, 4 float
// weights in; position and normal out), so BM_Memcpy copies 72 bytes per vertex, the yardstick
// for 8 influences too. Each kernel row also has x_memcpy: its time over that of the same copy
// (the fastest of ten, timed right after the row), which holds steadier than raw times on a
// shared machine. Run with e.g. --benchmark_min_time=0.2 (benchmark 1.7 takes seconds, no unit).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <map>
#include <memory>
#include <numeric>
#include <random>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/skinning/fast.h"
#include "core/skinning/reference.h"

namespace {
using namespace skin;

constexpr size_t kVertexBytes = 72;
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

double memcpySeconds(size_t vertices) {
  std::vector<char> src(kVertexBytes * vertices, 1), dst(src.size(), 0);
  double best = 1e30;
  for (int i = 0; i < 10; ++i) {
    auto t0 = std::chrono::steady_clock::now();
    std::memcpy(dst.data(), src.data(), src.size());
    benchmark::ClobberMemory();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

// Runs skin() as the benchmark loop and reports vertices per second and x_memcpy.
template <class Fn>
void run(benchmark::State& state, size_t vertices, Fn&& skin) {
  auto start = std::chrono::steady_clock::now();
  for (auto _ : state) {
    skin();
    benchmark::ClobberMemory();
  }
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  state.SetItemsProcessed(state.iterations() * vertices);
  state.counters["x_memcpy"] = seconds / state.iterations() / memcpySeconds(vertices);
}

void BM_Memcpy(benchmark::State& state) {
  const size_t vertices = state.range(0);
  std::vector<char> src(kVertexBytes * vertices, 1), dst(src.size(), 0);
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
  run(state, m.job.vertexCount, [&] { skinLbs(m.job, joints, threads); });
}

void BM_Dqs(benchmark::State& state, Stretch stretch) {
  const Mesh& m = mesh(state.range(0), static_cast<int>(state.range(1)));
  const DqsPalette palette = makeDqsPalette(makeJoints(stretch));
  const StretchKind expected[] = {StretchKind::Identity, StretchKind::Uniform, StretchKind::General};
  if (palette.stretchKind != expected[static_cast<int>(stretch)]) return state.SkipWithError("unexpected stretch kind");
  const int threads = static_cast<int>(state.range(2));
  run(state, m.job.vertexCount, [&] { skinDqs(m.job, palette, threads); });
}

// The reference kernels, for scale.
void BM_LbsReference(benchmark::State& state) {
  const Mesh& m = mesh(state.range(0), static_cast<int>(state.range(1)));
  const std::vector<glm::mat4> joints = makeJoints(Stretch::Rigid);
  run(state, m.job.vertexCount, [&] { skinLbsReference(m.job, joints); });
}

void BM_DqsReference(benchmark::State& state) {
  const Mesh& m = mesh(state.range(0), static_cast<int>(state.range(1)));
  const DqsPalette palette = makeDqsPalette(makeJoints(Stretch::Rigid));
  run(state, m.job.vertexCount, [&] { skinDqsReference(m.job, palette); });
}

// Wall time throughout: the threaded runs spend most of their CPU time off the calling thread.
const std::vector<std::vector<int64_t>> kShapes = {{100'000, 1'000'000}, {4, 8}, {1, 2}};

BENCHMARK(BM_Memcpy)->ArgName("V")->Arg(100'000)->Arg(1'000'000)->UseRealTime();
BENCHMARK(BM_Lbs)->ArgNames({"V", "K", "threads"})->ArgsProduct(kShapes)->UseRealTime();
BENCHMARK_CAPTURE(BM_Dqs, rigid, Stretch::Rigid)->ArgNames({"V", "K", "threads"})->ArgsProduct(kShapes)->UseRealTime();
BENCHMARK_CAPTURE(BM_Dqs, uniform, Stretch::Uniform)->ArgNames({"V", "K", "threads"})->ArgsProduct(kShapes)->UseRealTime();
BENCHMARK_CAPTURE(BM_Dqs, general, Stretch::General)->ArgNames({"V", "K", "threads"})->ArgsProduct(kShapes)->UseRealTime();
BENCHMARK(BM_LbsReference)->ArgNames({"V", "K"})->Args({1'000'000, 4})->UseRealTime();
BENCHMARK(BM_DqsReference)->ArgNames({"V", "K"})->Args({1'000'000, 4})->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
