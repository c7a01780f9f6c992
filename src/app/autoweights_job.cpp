#include "app/autoweights_job.h"

#include "core/weights/bbw.h"

namespace skin::app {

const AutoMethod AutoMethod::Envelope{*weights::findAutoWeightsMethod("envelope")};
const AutoMethod AutoMethod::Heat{*weights::findAutoWeightsMethod("heat")};
const AutoMethod AutoMethod::Bbw{*weights::findAutoWeightsMethod("bbw")};

const char* autoMethodName(AutoMethod m) { return m->label.c_str(); }

AutoWeightsJob::AutoWeightsJob(AutoMethod method, std::vector<weights::Bone> bones, std::map<Key, Primitive> primitives,
                               int maxInfluences, std::vector<weights::Envelope> envelopes,
                               paint::ComputedWeightsOptions apply)
    : method_(method), bones_(std::move(bones)), primitives_(std::move(primitives)), maxInfluences_(maxInfluences),
      envelopes_(std::move(envelopes)), apply_(std::move(apply)) {
  thread_ = std::thread([this] { run(); });
}

AutoWeightsJob::AutoWeightsJob(AutoMethod method, std::vector<weights::Bone> bones, std::shared_ptr<const Model> model,
                               std::vector<Key> keys, int maxInfluences, std::vector<weights::Envelope> envelopes,
                               EnvelopeMaker makeEnvelopes, paint::ComputedWeightsOptions apply)
    : method_(method), bones_(std::move(bones)), model_(std::move(model)), keys_(std::move(keys)), maxInfluences_(maxInfluences),
      envelopes_(std::move(envelopes)), makeEnvelopes_(std::move(makeEnvelopes)), apply_(std::move(apply)) {
  thread_ = std::thread([this] { run(); });
}

AutoWeightsJob::~AutoWeightsJob() {
  cancel_.store(true);
  if (thread_.joinable()) thread_.join();
}

bool AutoWeightsJob::takeChanges(const Key& key, std::vector<paint::VertexChange>& out) {
  auto it = changes_.find(key);
  if (!done() || it == changes_.end()) return false;
  out = std::move(it->second);
  changes_.erase(it);
  return true;
}

void AutoWeightsJob::run() {
  if (makeEnvelopes_) envelopes_ = makeEnvelopes_();
  std::vector<std::pair<Key, const Primitive*>> parts;
  for (const auto& [key, prim] : primitives_) parts.push_back({key, &prim});
  for (const Key& key : keys_)
    if (model_ && key.first >= 0 && key.first < static_cast<int>(model_->meshes.size()) && key.second >= 0 &&
        key.second < static_cast<int>(model_->meshes[key.first].primitives.size()))
      parts.push_back({key, &model_->meshes[key.first].primitives[key.second]});
  size_t index = 0;
  const size_t count = parts.size();
  for (const auto& [key, primPtr] : parts) {
    const Primitive& prim = *primPtr;
    auto progress = [&](float share) {
      progress_.store((static_cast<float>(index) + share) / static_cast<float>(count));
      return !cancel_.load();
    };
    // Envelopes: the given ones, or (none given) each primitive's defaults.
    weights::WeightResult r = method_->compute(prim, bones_, envelopes_, maxInfluences_, progress);
    for (const auto& note : r.notes)
      notes_.push_back("meshes[" + std::to_string(key.first) + "].primitives[" + std::to_string(key.second) + "]: " + note);
    if (cancel_.load()) break;
    changes_[key] = paint::computedWeightChanges(prim, r.weights, apply_);
    result_[key] = std::move(r.weights);
    ++index;
    progress_.store(static_cast<float>(index) / static_cast<float>(count));
  }
  done_.store(true);
}

}  // namespace skin::app
