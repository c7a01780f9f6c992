#pragma once
// Preparing the surface the brush works on, off the UI thread: each draw's triangle list, the
// triangle tree over its posed surface, each surface's welded topology (a node's primitives
// welded as one, app/paint_groups.h) and the points on no triangle. Made once per mesh (the trees are refitted to later poses), but at 1M vertices the
// first making takes more than a second, which entering paint mode would otherwise block on.
#include <atomic>
#include <map>
#include <memory>
#include <thread>
#include <utility>
#include <vector>

#include "app/paint_groups.h"
#include "core/mesh/raycast.h"
#include "core/mesh/topology.h"
#include "core/model.h"
#include "core/rig/pose.h"
#include "core/skinning/skin_model.h"

namespace skin::app {

// What the brush needs of the meshes, per draw (posed, triangles, trees) and per surface (the
// primitives of a PaintGroup, by their keys).
struct PaintSurface {
  using Key = std::vector<PrimitiveKey>;
  std::vector<DeformedPrimitive> posed;
  std::vector<std::vector<uint32_t>> triangles;
  std::vector<TriangleBvh> trees;  // over `posed`
  std::map<Key, Topology> topology;
  std::map<Key, std::vector<uint32_t>> loose;  // points on no triangle
};

class PaintSurfaceJob {
 public:
  // `model`: the document's shared snapshot at change serial `serial`; the surface is posed at
  // `pose` with `method`.
  PaintSurfaceJob(std::shared_ptr<const Model> model, std::vector<SkinnedDraw> draws, Pose pose, Method method,
                  uint64_t serial);
  ~PaintSurfaceJob();  // cancels and waits (at most the stage under way)
  PaintSurfaceJob(const PaintSurfaceJob&) = delete;
  PaintSurfaceJob& operator=(const PaintSurfaceJob&) = delete;

  bool done() const { return done_.load(); }
  void wait();
  uint64_t serial() const { return serial_; }
  Method method() const { return method_; }
  size_t triangles() const { return triangleCount_; }
  // After done(): moves the surface out (empty when cancelled).
  PaintSurface take() { return std::move(surface_); }

 private:
  void run();
  std::shared_ptr<const Model> model_;
  std::vector<SkinnedDraw> draws_;
  Pose pose_;
  Method method_;
  uint64_t serial_;
  size_t triangleCount_ = 0;
  std::atomic<bool> cancel_{false}, done_{false};
  PaintSurface surface_;
  std::thread thread_;
};

// The triangles the brush's surface would hold for `draws`: what decides whether preparing it
// is worth a thread.
size_t surfaceTriangles(const Model& model, const std::vector<SkinnedDraw>& draws);

}  // namespace skin::app
