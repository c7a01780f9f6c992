// Weight painting on a 100k-vertex mesh (a 317 x 317 grid bent over two joints): picking the
// surface under the cursor alone, and one whole brush dab (pick, footprint, weight update with
// auto-normalize, the GPU upload of the touched range on the headless OSMesa context). A memcpy
// of the mesh's influence data (8 slots, 48 bytes a vertex) is measured beside them.
#include <benchmark/benchmark.h>

#include <cstring>

#include <filesystem>

#include "app/viewer_state.h"
#include "app/viewport_input.h"
#include "render/context/context.h"
#include "render/gl/gl.h"
#include "render/gpu_model.h"

namespace {

using namespace skin;

app::LoadedModel gridModel(int side) {
  app::LoadedModel l = app::builtInCandyWrapper();
  Model& m = l.model;
  Primitive& p = m.meshes[0].primitives[0];
  p = Primitive{};
  p.influences = 4;
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      const float u = 2.0f * x / (side - 1), v = (y - side / 2) * 0.5f / side;
      p.positions.push_back({u, v, 0.1f * std::sin(3.0f * u)});
      p.normals.push_back({0, 0, 1});
      const float t = std::clamp((u - 0.6f) / 0.8f, 0.0f, 1.0f);
      p.joints.insert(p.joints.end(), {0, 1, 0, 0});
      p.weights.insert(p.weights.end(), {1 - t, t, 0, 0});
    }
  for (int y = 0; y + 1 < side; ++y)
    for (int x = 0; x + 1 < side; ++x) {
      const uint32_t a = y * side + x, b = a + 1, c = a + side, d = c + 1;
      p.indices.insert(p.indices.end(), {a, b, c, b, d, c});
    }
  l.displayName = "grid";
  return l;
}

struct Fixture {
  app::ViewerState s;
  render::Camera cam;
  glm::vec2 size{1280, 800};
  Fixture() {
    app::adoptModel(s, gridModel(317), "");
    app::setAnimation(s, -1);
    app::select(s, app::findNode(s, "Tip"));
    cam.target = {1, 0, 0};
    cam.yawDegrees = 0;
    cam.pitchDegrees = 0;
    cam.distance = 2.5f;
    s.painter->refresh(s);
  }
};

void BM_Pick(benchmark::State& state) {
  Fixture f;
  for (auto _ : state) benchmark::DoNotOptimize(f.s.painter->pick(f.s, f.cam, f.size, f.size * 0.5f));
  state.counters["vertices"] = static_cast<double>(f.s.vertexCount);
}

void BM_Dab(benchmark::State& state) {
  auto ctx = render::createContext({"osmesa", 64, 64});
  if (!ctx) {
    state.SkipWithError(ctx.error().message.c_str());
    return;
  }
  Fixture f;
  Warnings w;
  auto gpu = render::GpuModel::upload(f.s.doc.model, w);
  f.s.paint.brush.mode = paint::BrushMode::Add;
  f.s.paint.brush.strength = 0.05f;  // many dabs before the weights saturate
  size_t touched = 0;
  for (auto _ : state) {
    const RayHit hit = f.s.painter->pick(f.s, f.cam, f.size, f.size * 0.5f);
    const float radius = f.s.painter->radiusAt(f.s, f.cam, f.size, hit);  // 40 px
    touched += f.s.painter->dab(f.s, hit, radius, f.cam.eye());
    for (const WeightTouch& t : f.s.doc.touched)
      (*gpu)->updateInfluences(f.s.doc.model, f.s.draws, t.mesh, t.primitive, t.first, t.last);
    f.s.doc.touched.clear();
    glFinish();  // the upload has landed
  }
  f.s.painter->endStroke(f.s);
  state.counters["vertices_per_dab"] = static_cast<double>(touched) / static_cast<double>(state.iterations());
}

// The largest shared model, framed as the viewer frames it, a dab in the middle of the view.
void BM_DabBrainStem(benchmark::State& state) {
  auto ctx = render::createContext({"osmesa", 64, 64});
  const auto path = std::filesystem::path(SKINLAB_SHARED_DIR) / "assets/BrainStem/BrainStem.glb";
  auto loaded = app::loadModelFile(path.string());
  if (!ctx || !loaded) {
    state.SkipWithError("no OSMesa context or no BrainStem");
    return;
  }
  app::ViewerState s;
  app::adoptModel(s, std::move(*loaded), path.string());
  app::setAnimation(s, 0);
  app::setTime(s, 1.0f);
  const glm::vec2 size(700, 760);
  app::frameView(s, size.x / size.y, true);
  app::select(s, s.joints[s.joints.size() / 2]);
  s.paint.brush.strength = 0.05f;
  Warnings w;
  auto gpu = render::GpuModel::upload(s.doc.model, w);
  size_t touched = 0;
  for (auto _ : state) {
    const RayHit hit = s.painter->pick(s, s.camera.camera(), size, size * 0.5f);
    touched += s.painter->dab(s, hit, s.painter->radiusAt(s, s.camera.camera(), size, hit), s.camera.camera().eye());
    for (const WeightTouch& t : s.doc.touched)
      (*gpu)->updateInfluences(s.doc.model, s.draws, t.mesh, t.primitive, t.first, t.last);
    s.doc.touched.clear();
    glFinish();
  }
  s.painter->endStroke(s);
  state.counters["vertices_per_dab"] = static_cast<double>(touched) / static_cast<double>(state.iterations());
}

void BM_MemcpyOfInfluences(benchmark::State& state) {
  std::vector<char> a(100'489 * 48), b(a.size());
  for (auto _ : state) {
    std::memcpy(b.data(), a.data(), a.size());
    benchmark::ClobberMemory();
  }
}

}  // namespace

BENCHMARK(BM_Pick)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Dab)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DabBrainStem)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MemcpyOfInfluences)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
