#include "app/autoweights_job.h"

#include "core/weights/bbw.h"

namespace skin::app {

const char* autoMethodName(AutoMethod m) {
  switch (m) {
    case AutoMethod::Envelope: return "Envelope";
    case AutoMethod::Heat: return "Bone heat";
    case AutoMethod::Bbw: return "Bounded biharmonic";
  }
  return "";
}

AutoWeightsJob::AutoWeightsJob(AutoMethod method, std::vector<weights::Bone> bones, std::map<Key, Primitive> primitives,
                               int maxInfluences, std::vector<weights::Envelope> envelopes)
    : method_(method), bones_(std::move(bones)), primitives_(std::move(primitives)), maxInfluences_(maxInfluences),
      envelopes_(std::move(envelopes)) {
  thread_ = std::thread([this] { run(); });
}

AutoWeightsJob::~AutoWeightsJob() {
  cancel_.store(true);
  if (thread_.joinable()) thread_.join();
}

void AutoWeightsJob::run() {
  size_t index = 0;
  const size_t count = primitives_.size();
  for (auto& [key, prim] : primitives_) {
    auto progress = [&](float share) {
      progress_.store((static_cast<float>(index) + share) / static_cast<float>(count));
      return !cancel_.load();
    };
    weights::WeightResult r;
    switch (method_) {
      case AutoMethod::Envelope:
        r = weights::envelopeWeights(bones_, envelopes_.size() == bones_.size() ? envelopes_
                                                                                : weights::defaultEnvelopes(bones_, prim.positions),
                                     prim.positions, maxInfluences_);
        break;
      case AutoMethod::Heat: r = weights::heatWeights(prim, bones_, maxInfluences_, progress); break;
      case AutoMethod::Bbw: r = weights::bbwWeights(prim, bones_, maxInfluences_, progress); break;
    }
    for (const auto& note : r.notes)
      notes_.push_back("meshes[" + std::to_string(key.first) + "].primitives[" + std::to_string(key.second) + "]: " + note);
    if (cancel_.load()) break;
    result_[key] = std::move(r.weights);
    ++index;
    progress_.store(static_cast<float>(index) / static_cast<float>(count));
  }
  done_.store(true);
}

}  // namespace skin::app
