#pragma once
// Binding a mesh to a skin off the UI thread (bone heat and BBW take seconds on a real mesh):
// the job works on its own copy of the model, reports progress, can be cancelled, and hands
// back the binding that the viewer applies as one undo step (BindEdit).
#include <atomic>
#include <optional>
#include <string>
#include <thread>

#include "core/weights/bind_mesh.h"

namespace skin::app {

class BindJob {
 public:
  BindJob(Model model, weights::BindRequest request, std::string fileName);
  ~BindJob();  // cancels and waits
  BindJob(const BindJob&) = delete;
  BindJob& operator=(const BindJob&) = delete;

  float progress() const { return progress_.load(); }
  bool done() const { return done_.load(); }
  void cancel() { cancel_.store(true); }
  bool cancelled() const { return cancel_.load(); }
  const weights::BindRequest& request() const { return request_; }
  // After done(): the binding, or why there is none.
  const Result<weights::MeshBinding>& result() const { return *result_; }

 private:
  Model model_;
  weights::BindRequest request_;
  std::string fileName_;
  std::atomic<float> progress_{0};
  std::atomic<bool> cancel_{false}, done_{false};
  std::optional<Result<weights::MeshBinding>> result_;
  std::thread thread_;
};

}  // namespace skin::app
