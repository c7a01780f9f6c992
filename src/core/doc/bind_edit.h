#pragma once
// Binding a mesh node to a skin as one undoable step: redo puts the computed binding into the
// model, undo gives the node back its unskinned mesh, transform and (for a copied shared mesh)
// drops the copy. Both mark the model as changed, so every mirror (the GPU model, the painted
// surface, the comparison) rebuilds. Its kind is Weights: like weight edits, it is saved in the
// model's file.
#include "core/doc/document.h"
#include "core/weights/bind_mesh.h"

namespace skin {

class BindEdit final : public Edit {
 public:
  // `model` is the model before binding (what undo restores).
  BindEdit(const Model& model, weights::MeshBinding binding);
  EditKind kind() const override { return EditKind::Weights; }
  const std::string& label() const override { return label_; }
  void redo(Document& doc) const override;
  void undo(Document& doc) const override;
  const weights::MeshBinding& binding() const { return binding_; }

 private:
  weights::MeshBinding binding_;
  Node nodeBefore_;
  Mesh meshBefore_;  // the mesh the binding replaces in place (unused for a new copy)
  std::string label_;
};

}  // namespace skin
