#pragma once
// The methods' comparison (core/skinning/compare.h) off the UI thread: CPU-skinning every
// measured method, their distances, volumes and joint measures cost milliseconds at 30k
// vertices and far more at a million, so the frame never waits for them. The job reads a model
// shared with the viewer (immutable: the viewer replaces its snapshot rather than change it),
// its own copy of the pose and a copy of the methods' precomputations (the map of shared data,
// not the data), and hands back the figures, the comparer it made if it had none, and what the
// precomputations lacked (for the viewer's method-data job to make).
#include <atomic>
#include <memory>
#include <thread>
#include <vector>

#include "core/model.h"
#include "core/rig/pose.h"
#include "core/skinning/compare.h"
#include "core/skinning/skin_model.h"

namespace skin::app {

class ComparisonJob {
 public:
  // What the figures are for: the viewer's current comparison is this, or stale.
  struct Key {
    uint64_t serial = 0;  // the document's change serial the pose and weights were taken at
    ComparisonRequest request;
    uint64_t methodData = 0;  // the precomputations' generation
  };
  struct Input {
    std::shared_ptr<const Model> model;
    std::vector<SkinnedDraw> draws;
    Pose pose;
    std::shared_ptr<const MethodComparer> comparer;  // null: made on the job's thread
    MethodDataCache methodData;                      // a copy (the viewer's is deferred: nothing made here)
    Key key;
  };
  explicit ComparisonJob(Input input);
  ~ComparisonJob();  // waits for the comparison under way (it cannot stop midway)
  ComparisonJob(const ComparisonJob&) = delete;
  ComparisonJob& operator=(const ComparisonJob&) = delete;

  bool done() const { return done_.load(); }
  // An outdated job: its result is not wanted. It still runs to its end (a comparison has no
  // point to stop at); the viewer drops it then, and starts the newest request.
  void cancel() { cancel_.store(true); }
  bool cancelled() const { return cancel_.load(); }
  const Key& key() const { return input_.key; }
  // Blocks until done (the synchronous path: tests, scripts, the CLI).
  void wait();

  // After done():
  const MethodComparison& result() const { return result_; }
  // Moves the figures out (per-vertex distances: megabytes at a million vertices).
  MethodComparison takeResult() { return std::move(result_); }
  const std::shared_ptr<const MethodComparer>& comparer() const { return input_.comparer; }
  // The precomputations the comparison asked for and the copy could not give fresh.
  const std::vector<MethodDataCache::Request>& wanted() const { return input_.methodData.wanted(); }
  double seconds() const { return seconds_; }

 private:
  void run();
  Input input_;
  std::atomic<bool> cancel_{false}, done_{false};
  MethodComparison result_;
  double seconds_ = 0;
  std::thread thread_;
};

// Whether two requests ask for the same figures.
bool sameRequest(const ComparisonRequest& a, const ComparisonRequest& b);

}  // namespace skin::app
