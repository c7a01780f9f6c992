#pragma once
// Computing automatic weights off the UI thread: the job copies what it needs (the skin's bones
// and its primitives), reports progress, can be cancelled, and hands back per-vertex weights
// that the viewer applies as one undo step (for every joint, or only the selected one).
#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "core/model.h"
#include "core/paint/computed_weights.h"
#include "core/paint/influences.h"
#include "core/weights/envelope.h"
#include "core/weights/methods.h"

namespace skin::app {

// An entry of the automatic-weight table (core/weights/methods.h), cheap to copy and compare.
class AutoMethod {
 public:
  explicit AutoMethod(const weights::AutoWeightsMethod& m) : m_(&m) {}
  const weights::AutoWeightsMethod* operator->() const { return m_; }
  bool operator==(const AutoMethod& o) const { return m_ == o.m_; }
  bool operator!=(const AutoMethod& o) const { return m_ != o.m_; }
  // The table's entries by id, for the code and tests that mean exactly them.
  static const AutoMethod Envelope, Heat, Bbw;

 private:
  const weights::AutoWeightsMethod* m_;
};
const char* autoMethodName(AutoMethod m);

class AutoWeightsJob {
 public:
  using Key = std::pair<int, int>;  // mesh, primitive
  // `envelopes` (per bone) for the envelope method; empty: the defaults for each primitive.
  // `apply`: how the weights go onto the primitives; the job makes the changes (against its copy
  // of them) on its thread, see takeChanges().
  AutoWeightsJob(AutoMethod method, std::vector<weights::Bone> bones, std::map<Key, Primitive> primitives, int maxInfluences,
                 std::vector<weights::Envelope> envelopes = {}, paint::ComputedWeightsOptions apply = {});
  // The same on the document's shared snapshot (no copy of the primitives: 100 MB at 1M
  // vertices), its primitives named by `keys`, with the envelopes made first on the job's
  // thread when `makeEnvelopes` is given (the skin's defaults measure every vertex against
  // every bone: a third of a second at 1M vertices).
  using EnvelopeMaker = std::function<std::vector<weights::Envelope>()>;
  AutoWeightsJob(AutoMethod method, std::vector<weights::Bone> bones, std::shared_ptr<const Model> model,
                 std::vector<Key> keys, int maxInfluences, std::vector<weights::Envelope> envelopes,
                 EnvelopeMaker makeEnvelopes, paint::ComputedWeightsOptions apply);
  ~AutoWeightsJob();  // cancels and waits
  AutoWeightsJob(const AutoWeightsJob&) = delete;
  AutoWeightsJob& operator=(const AutoWeightsJob&) = delete;

  float progress() const { return progress_.load(); }
  bool done() const { return done_.load(); }
  void cancel() { cancel_.store(true); }
  bool cancelled() const { return cancel_.load(); }
  // After done(): the weights per primitive and vertex, and what the methods had to say.
  const std::map<Key, std::vector<paint::Influences>>& result() const { return result_; }
  // After done(): the changes that put result() on the primitives as they were when the job
  // started, valid while their weights have not changed since (otherwise make them again with
  // paint::computedWeightChanges against the current weights).
  // Moves them out (false: none for `key`).
  bool takeChanges(const Key& key, std::vector<paint::VertexChange>& out);
  const paint::ComputedWeightsOptions& applyOptions() const { return apply_; }
  const std::vector<std::string>& notes() const { return notes_; }
  AutoMethod method() const { return method_; }

 private:
  void run();
  AutoMethod method_;
  std::vector<weights::Bone> bones_;
  std::map<Key, Primitive> primitives_;   // copies, or
  std::shared_ptr<const Model> model_;   // the snapshot's, at keys_
  std::vector<Key> keys_;
  int maxInfluences_;
  std::vector<weights::Envelope> envelopes_;
  EnvelopeMaker makeEnvelopes_;
  paint::ComputedWeightsOptions apply_;
  std::atomic<float> progress_{0};
  std::atomic<bool> cancel_{false}, done_{false};
  std::map<Key, std::vector<paint::Influences>> result_;
  std::map<Key, std::vector<paint::VertexChange>> changes_;
  std::vector<std::string> notes_;
  std::thread thread_;
};

}  // namespace skin::app
