// PaintSession's automatic weights: the skin's bones and envelopes (their defaults measured on
// a thread on large meshes), the job that computes the weights, and landing its result as one
// undo step.
#include <algorithm>

#include "app/paint_session.h"
#include "app/viewer_state.h"
#include "core/weights/bones.h"

namespace skin::app {
using Key = PrimitiveKey;

std::vector<weights::Bone> PaintSession::bones(const ViewerState& s) const {
  const int skin = activeSkin(s);
  if (skin < 0) return {};
  weights::BoneOptions bo;
  bo.leafLength = s.paint.leafLength;
  bo.childChoice = s.paint.childChoice;
  return weights::skinBones(s.doc.model, s.doc.model.skins[skin], bo);
}

bool PaintSession::defaultsCurrent(const ViewerState& s, const std::vector<weights::Bone>& bones) const {
  return defaultsFor_ != 0 && !s.doc.changes.since(Change::Model, defaultsFor_) && defaultEnvelopes_.size() == bones.size();
}

namespace {

// The skin's default envelopes with the ones the user edited in their place.
std::vector<weights::Envelope> withEdits(std::vector<weights::Envelope> defaults, const std::map<int, weights::Envelope>& edited) {
  for (const auto& [joint, e] : edited)
    if (joint >= 0 && joint < static_cast<int>(defaults.size())) defaults[joint] = e;
  return defaults;
}

}  // namespace

std::vector<weights::Envelope> PaintSession::envelopes(const ViewerState& s, const std::vector<weights::Bone>& bones) {
  if (!defaultsCurrent(s, bones)) {
    defaultEnvelopes_ = weights::skinDefaultEnvelopes(s.doc.model, activeSkin(s), bones);
    defaultsFor_ = s.doc.changes.latest();
  }
  return withEdits(defaultEnvelopes_, s.paint.envelopes);
}

std::vector<weights::Envelope> PaintSession::envelopesIfReady(ViewerState& s, const std::vector<weights::Bone>& bones) {
  if (defaultsJob_ && defaultsJob_->done()) {
    auto made = defaultsJob_->take();
    defaultsJob_.reset();
    // Made for the skin as it was: kept unless the meshes or the skeleton changed since.
    if (!s.doc.changes.since(Change::Model, defaultsJobAt_) && made.size() == bones.size()) {
      defaultEnvelopes_ = std::move(made);
      defaultsFor_ = defaultsJobAt_;
    }
  }
  if (defaultsCurrent(s, bones)) return withEdits(defaultEnvelopes_, s.paint.envelopes);
  if (surfaceTriangles(s.doc.model, s.draws) < s.paint.backgroundFrom) return envelopes(s, bones);
  if (!defaultsJob_) {
    // Every vertex against every bone: a third of a second at 1M vertices.
    defaultsJobAt_ = s.doc.changes.latest();
    defaultsJob_ = std::make_unique<BackgroundValue<std::vector<weights::Envelope>>>(
        [snapshot = sharedModel(s), skin = activeSkin(s), bones] { return weights::skinDefaultEnvelopes(*snapshot, skin, bones); });
  }
  return {};
}

void PaintSession::startAutoWeights(ViewerState& s) {
  if (job_ && !job_->done()) return;  // one at a time
  const int skin = activeSkin(s);
  if (skin < 0) return;
  // The job reads the primitives from the document's shared snapshot (made once per weight
  // change, shared with the comparison and precomputation jobs): nothing copied here.
  const std::shared_ptr<const Model> snapshot = sharedModel(s);
  std::vector<AutoWeightsJob::Key> keys;
  for (const auto& d : s.draws)
    if (d.skin == skin && std::find(keys.begin(), keys.end(), primitiveKey(s.doc.model, d)) == keys.end()) keys.push_back(primitiveKey(s.doc.model, d));
  jobSkin_ = skin;
  jobSelectedOnly_ = s.paint.autoSelectedOnly && s.selected >= 0;
  if (jobSelectedOnly_) {
    const int slot = skinSlotOf(s.doc.model.skins[skin], s.selected);
    if (slot < 0) jobSelectedOnly_ = false;
    else jobJoint_ = static_cast<uint16_t>(slot);
  }
  autoNotes_.clear();
  const auto b = bones(s);
  // How the result goes on: as the user asked when the job started (selection, locks).
  paint::ComputedWeightsOptions apply;
  apply.selectedOnly = jobSelectedOnly_;
  apply.joint = jobJoint_;
  apply.rules = s.paint.rules;
  jobStartedAt_ = s.doc.changes.latest();
  // The skin's default envelopes, when not made yet, are made by the job from the snapshot.
  AutoWeightsJob::EnvelopeMaker make;
  if (!defaultsCurrent(s, b))
    make = [snapshot, skin, b, edited = s.paint.envelopes] {
      return withEdits(weights::skinDefaultEnvelopes(*snapshot, skin, b), edited);
    };
  job_ = std::make_shared<AutoWeightsJob>(s.paint.autoMethod, b, snapshot, std::move(keys), s.paint.rules.maxInfluences,
                                          make ? std::vector<weights::Envelope>{} : envelopes(s, b), std::move(make),
                                          std::move(apply));
}

void PaintSession::poll(ViewerState& s) {
  // Not in the middle of a stroke: the two undo steps would interleave.
  if (!job_ || !job_->done() || stroking_) return;
  Releasing job(s.offThread, std::move(job_));  // its weights: 70 MB at 1M vertices
  autoNotes_ = job->notes();
  if (job->cancelled()) {
    s.info = "Computing weights cancelled: nothing changed";
    return;
  }
  std::map<Key, std::vector<paint::VertexChange>> parts;
  size_t changed = 0;
  const bool weightsMoved = s.doc.changes.since(Change::Weights, jobStartedAt_) || s.doc.changes.since(Change::Model, jobStartedAt_);
  for (const auto& [key, rows] : job->result()) {
    if (key.first >= static_cast<int>(s.doc.model.meshes.size()) ||
        key.second >= static_cast<int>(s.doc.model.meshes[key.first].primitives.size()))
      continue;  // another model was opened meanwhile
    Primitive& prim = s.doc.model.meshes[key.first].primitives[key.second];
    if (rows.size() != prim.vertexCount()) continue;
    // The job made the changes against its copy of the weights; they hold while the weights
    // have not changed since (a stroke, an undo meanwhile: made again against the current ones).
    std::vector<paint::VertexChange> c;
    if (weightsMoved || !job->takeChanges(key, c)) c = paint::computedWeightChanges(prim, rows, job->applyOptions());
    const int slotsBefore = prim.influences;
    paint::applyChanges(prim, c);
    touch(s.doc, key.first, key.second, c, slotsBefore);
    changed += c.size();
    parts[key] = std::move(c);
  }
  record(s, std::string(autoMethodName(job->method())) + " weights", std::move(parts));
  if (changed) weightsChanged(s);
  s.info = std::string(autoMethodName(job->method())) + " weights: " + std::to_string(changed) + " vertices changed" +
           (autoNotes_.empty() ? "" : " (" + std::to_string(autoNotes_.size()) + " notes in the panel)");
}

}  // namespace skin::app
