#include "app/paint_surface_job.h"

#include "core/paint/point_locator.h"

namespace skin::app {

size_t surfaceTriangles(const Model& model, const std::vector<SkinnedDraw>& draws) {
  size_t n = 0;
  for (const auto& d : draws) n += model.meshes[model.nodes[d.node].mesh].primitives[d.primitive].triangleCount();
  return n;
}

PaintSurfaceJob::PaintSurfaceJob(std::shared_ptr<const Model> model, std::vector<SkinnedDraw> draws, Pose pose,
                                 Method method, uint64_t serial)
    : model_(std::move(model)), draws_(std::move(draws)), pose_(std::move(pose)), method_(method), serial_(serial) {
  triangleCount_ = surfaceTriangles(*model_, draws_);
  thread_ = std::thread([this] { run(); });
}

PaintSurfaceJob::~PaintSurfaceJob() {
  cancel_.store(true);
  wait();
}

void PaintSurfaceJob::wait() {
  if (thread_.joinable()) thread_.join();
}

void PaintSurfaceJob::run() {
  PaintSurface s;
  // The same calls, in the same order, as PaintSession makes them lazily on the UI thread, so
  // the surface is the one it would have made.
  s.posed = deformDraws(*model_, draws_, pose_, {method_, Kernel::Fast, 0});
  for (size_t d = 0; d < draws_.size() && !cancel_.load(); ++d) {
    const Primitive& prim = model_->meshes[model_->nodes[draws_[d].node].mesh].primitives[draws_[d].primitive];
    s.triangles.push_back(prim.triangles());
    s.trees.push_back(TriangleBvh::fromIndexList(s.posed[d].positions, s.triangles.back()));
  }
  for (const PaintGroup& group : paintGroups(*model_, draws_)) {
    if (cancel_.load()) break;
    if (s.topology.count(group.keys)) continue;
    const paint::Parts parts = partsOf(*model_, group);
    const auto& topo = s.topology.emplace(group.keys, paint::weldParts(parts)).first->second;
    s.loose.emplace(group.keys, paint::loosePoints(topo, joinTriangles(group, s.triangles, parts)));
  }
  if (!cancel_.load()) surface_ = std::move(s);
  done_.store(true);
}

}  // namespace skin::app
