#include "app/gpu_mirror.h"

#include <iostream>

#include "app/method_data.h"

namespace skin::app {

bool GpuMirror::remakeIfRestructured(ViewerState& s, std::unique_ptr<render::GpuModel>& gpu) {
  // Its draws are per node and primitive, and a bound mesh is skinned now.
  if (seen_ == 0 || !s.doc.changes.since(Change::Model, seen_)) return true;
  Warnings w;
  auto made = render::GpuModel::upload(s.doc.model, w);
  if (!made) {
    s.error = made.error().message;
    return false;
  }
  gpu = std::move(*made);
  for (const auto& line : w.items) std::cerr << "skinlab: warning: " << line << "\n";
  s.doc.touched.clear();  // the new upload has every weight
  seen_ = 0;              // sync() refreshes everything
  return true;
}

void GpuMirror::sync(ViewerState& s, render::GpuModel& gpu, bool deferLarge) {
  size_t touched = 0;
  for (const WeightTouch& t : s.doc.touched) touched += size_t(t.last - t.first) + 1;
  // Painted vertices: only the ranges that changed.
  if (!deferLarge || touched <= kLargeUpload) {
    for (const WeightTouch& t : s.doc.touched)
      gpu.updateInfluences(s.doc.model, s.draws, t.mesh, t.primitive, t.first, t.last);
    s.doc.touched.clear();
  }
  // The precomputations come from the viewer's deferred cache, made by a background job.
  pumpMethodData(s);
  gpu.shareMethodData(&s.methodData);
  if (s.doc.changes.since(Change::Weights, seen_)) gpu.invalidateMethodData();
  const std::vector<Method> methods = measuredMethods(s.view);
  gpu.prepareMethods(s.doc.model, methods, s.view.methodSettings);
  if (s.doc.changes.anySince(seen_) || settings_ != s.view.methodSettings || methodData_ != s.methodData.generation()) {
    gpu.update(s.doc.model, s.doc.pose, methods, s.view.methodSettings);
    seen_ = s.doc.changes.latest();
    settings_ = s.view.methodSettings;
    methodData_ = s.methodData.generation();
  }
}

}  // namespace skin::app
