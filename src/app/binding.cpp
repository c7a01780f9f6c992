#include "app/binding.h"

#include <filesystem>

#include "core/doc/bind_edit.h"

namespace skin::app {

bool bindable(const ViewerState& s, int node) {
  const Model& m = s.doc.model;
  return node >= 0 && node < static_cast<int>(m.nodes.size()) && m.nodes[node].mesh >= 0 && m.nodes[node].skin < 0 &&
         !m.skins.empty();
}

Status startBind(ViewerState& s, int node, int skin, const std::string& method) {
  if (s.bindJob) return Error{"a binding is being computed: wait for it or cancel it"};
  if (!weights::findAutoWeightsMethod(method))
    return Error{"bind needs a method: " + weights::autoWeightsMethodIds(", ")};
  const std::string file = s.path.empty() ? s.displayName : std::filesystem::path(s.path).filename().string();
  if (Status st = weights::checkBindable(s.doc.model, node, skin, file); !st) return st;
  weights::BindRequest r;
  r.node = node;
  r.skin = skin;
  r.method = method;
  r.maxInfluences = s.paint.rules.maxInfluences;
  r.bones.leafLength = s.paint.leafLength;  // child choices are the active skin's, not necessarily this one's
  s.bindNotes.clear();
  s.bindJob = std::make_shared<BindJob>(s.doc.model, r, file);
  return Ok{};
}

void cancelBind(ViewerState& s) {
  if (s.bindJob) s.bindJob->cancel();
}

void modelChanged(ViewerState& s) {
  s.draws = skinnedDraws(s.doc.model);
  s.posable = posableNodes(s.doc.model);
  s.comparer.reset();
  s.methodData.invalidate();
  s.painter->forgetGeometry();
  s.vertexSelection.clear();  // flags per vertex of meshes that changed
  s.restBounds = posedBounds(s.doc.model, restPose(s.doc.model), Method::Lbs);
  poseChanged(s);
}

void pollBind(ViewerState& s) {
  // Not in the middle of a stroke or a drag: the undo steps would interleave.
  if (!s.bindJob || !s.bindJob->done() || s.painter->stroking() || gestureActive(s)) return;
  auto job = std::move(s.bindJob);
  if (job->cancelled()) {
    s.info = "Binding cancelled: nothing changed";
    return;
  }
  const auto& result = job->result();
  if (!result) {
    s.error = result.error().message;
    return;
  }
  const weights::MeshBinding& b = result.value();
  // The model may have changed meanwhile (another binding, an undo): bind only what it was made for.
  const Model& m = s.doc.model;
  if (b.node >= static_cast<int>(m.nodes.size()) || m.nodes[b.node].skin >= 0 ||
      (b.newMesh && b.mesh != static_cast<int>(m.meshes.size())) || (!b.newMesh && m.nodes[b.node].mesh != b.mesh)) {
    s.error = "the model changed while the binding was computed: bind again";
    return;
  }
  s.bindNotes = b.notes;
  auto edit = std::make_unique<BindEdit>(s.doc.model, b);
  const std::string label = edit->label();
  s.history.perform(s.doc, std::move(edit));
  modelChanged(s);
  s.weightsModified = true;
  s.info = label + " (" + job->request().method + " weights" +
           (b.notes.empty() ? ")" : ", " + std::to_string(b.notes.size()) + " notes in the panel)");
}

}  // namespace skin::app
