// BVH import (core/motion) on the shared CMU walk (131_01.bvh: 994 frames x 96 channels, 716 kB):
// parsing from memory, turning the motion into a Model, and the whole import from the file.
// Beside them, reading the same bytes from the file and one pass over them in memory (counting
// line ends), so that ratios hold on a noisy machine. Issue 13 asks for the 1000-frame file to
// parse in under 100 ms.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/motion/bvh.h"
#include "core/motion/bvh_model.h"

namespace {

using namespace skin;

const std::string& walkPath() {
  static const std::string p = std::string(SKINLAB_SHARED_DIR) + "/motion/131_01.bvh";
  return p;
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return s;
}

const std::string& walkText() {
  static const std::string text = readAll(walkPath());
  return text;
}

bool haveText(benchmark::State& state) {
  if (walkText().empty()) state.SkipWithError(("cannot read " + walkPath()).c_str());
  return !walkText().empty();
}

void setBytes(benchmark::State& state) {
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(walkText().size()));
}

// The plain read: the file's bytes into memory (from the page cache after the first run).
void BM_ReadFileBytes(benchmark::State& state) {
  if (!haveText(state)) return;
  for (auto _ : state) {
    std::ifstream in(walkPath(), std::ios::binary);
    std::string s(walkText().size(), '\0');
    in.read(s.data(), std::streamsize(s.size()));
    benchmark::DoNotOptimize(s.data());
  }
  setBytes(state);
}

// One pass over the bytes already in memory.
void BM_ScanBytes(benchmark::State& state) {
  if (!haveText(state)) return;
  const std::string& t = walkText();
  for (auto _ : state) benchmark::DoNotOptimize(std::count(t.begin(), t.end(), '\n'));
  setBytes(state);
}

void BM_ParseBvh(benchmark::State& state) {
  if (!haveText(state)) return;
  for (auto _ : state) {
    auto m = parseBvh(walkText(), "131_01.bvh");
    if (!m) {
      state.SkipWithError(m.error().message.c_str());
      return;
    }
    benchmark::DoNotOptimize(m->values.data());
  }
  setBytes(state);
  state.counters["frames"] = 994;
}

void BM_BvhToModel(benchmark::State& state) {
  if (!haveText(state)) return;
  auto m = parseBvh(walkText(), "131_01.bvh");
  if (!m) {
    state.SkipWithError(m.error().message.c_str());
    return;
  }
  for (auto _ : state) {
    auto r = bvhToModel(*m, walkPath(), 0.0);
    benchmark::DoNotOptimize(r->model.animations.data());
  }
}

// readBvh + bvhToModel from the file.
void BM_ImportBvh(benchmark::State& state) {
  if (!haveText(state)) return;
  for (auto _ : state) {
    Warnings w;
    auto r = importBvh(walkPath(), 0.0, w);
    if (!r) {
      state.SkipWithError(r.error().message.c_str());
      return;
    }
    benchmark::DoNotOptimize(r->model.nodes.data());
  }
  setBytes(state);
}

BENCHMARK(BM_ReadFileBytes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ScanBytes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ParseBvh)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BvhToModel)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ImportBvh)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
