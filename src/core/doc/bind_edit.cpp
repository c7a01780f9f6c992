#include "core/doc/bind_edit.h"

namespace skin {
namespace {

void changed(Document& doc) {
  // Joints and weights of the node's draws appear or vanish: the pose's morph weights stay.
  doc.changes.mark(Change::Model);
  doc.changes.mark(Change::Weights);
}

}  // namespace

BindEdit::BindEdit(const Model& model, weights::MeshBinding binding)
    : binding_(std::move(binding)), nodeBefore_(model.nodes[binding_.node]) {
  if (!binding_.newMesh) meshBefore_ = model.meshes[binding_.mesh];
  const std::string& name = nodeBefore_.name;
  label_ = "Bind " + (name.empty() ? "node" + std::to_string(binding_.node) : name) + " to skin " +
           std::to_string(binding_.skin);
}

void BindEdit::redo(Document& doc) const {
  weights::applyBinding(doc.model, binding_);
  // The rest transform may have become the identity: the pose follows (glTF ignores it now).
  if (binding_.resetTransform) doc.pose.local[binding_.node] = doc.model.nodes[binding_.node].rest;
  changed(doc);
}

void BindEdit::undo(Document& doc) const {
  if (binding_.newMesh) {
    if (static_cast<int>(doc.model.meshes.size()) == binding_.mesh + 1) doc.model.meshes.pop_back();
  } else {
    doc.model.meshes[binding_.mesh] = meshBefore_;
  }
  doc.model.nodes[binding_.node] = nodeBefore_;
  if (binding_.resetTransform) doc.pose.local[binding_.node] = nodeBefore_.rest;
  changed(doc);
}

}  // namespace skin
