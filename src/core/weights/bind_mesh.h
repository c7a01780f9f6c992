#pragma once
// Binding an unskinned mesh to a skin of the file (a Blender export before parenting): the node
// gets the skin, its primitives get JOINTS/WEIGHTS from an automatic-weight method, and the
// node's world transform at the rest pose is baked into the vertices, so that the skinned mesh
// (whose node transform glTF ignores) sits at rest exactly where the rigid mesh was.
//
// - Positions by the world transform, normals by its inverse transpose, tangents by its linear
//   part (handedness flips with a mirroring transform), morph target deltas the same way; a
//   mirroring transform also reverses the triangles' winding (strips and fans become lists).
// - The skin's inverse bind matrices stay as the file has them (other meshes may share them).
//   When they do not match the joints' rest transforms (the skeleton was posed after binding
//   its other meshes), the user saw the mesh beside the skeleton at rest: the weights are made
//   from the bones at rest, and each vertex is placed at the inverse of its blended rest joint
//   matrix, so that at rest (LBS) it is again exactly where it was drawn.
// - A mesh other nodes draw too stays theirs: this node gets its own copy (Mesh::copyOf).
// - The node's own transform becomes the identity when nothing depends on it (no children, no
//   animation of it): glTF ignores it anyway, and viewers that do not ignore it then agree.
#include <string>
#include <vector>

#include "core/model.h"
#include "core/util/result.h"
#include "core/weights/heat.h"
#include "core/weights/methods.h"

namespace skin::weights {

struct BindRequest {
  int node = -1;
  int skin = 0;
  std::string method = "heat";  // an id of autoWeightsMethods()
  int maxInfluences = 4;
  BoneOptions bones;            // leaf length, child choices
};

// What binding changes in a model, so that the viewer can apply and undo it.
struct MeshBinding {
  int node = -1, skin = -1;
  int mesh = -1;         // the mesh the node draws once bound
  bool newMesh = false;  // `mesh` is appended (a copy of the node's shared mesh)
  Mesh bound;            // the baked mesh with its weights
  bool resetTransform = false;  // the node's rest transform becomes the identity
  bool bindPoseDiffers = false; // the IBMs did not match the rest pose (see above)
  std::vector<std::string> notes;  // what the method and the binding had to say
};

// Why `node` cannot be bound to `skin`, before any work; Ok when it can. `fileName` prefixes the
// message ("lumberjack.glb: nodes[3] 'Axe': ...").
Status checkBindable(const Model& model, int node, int skin, const std::string& fileName = "");

// Computes the binding (the slow part: the weight method runs here). `progress` may cancel:
// the result is then an error saying so. Pure: the model is not changed.
Result<MeshBinding> computeBinding(const Model& model, const BindRequest& request, const Progress& progress = {},
                                   const std::string& fileName = "");

// Puts a computed binding into the model (the model it was computed for).
void applyBinding(Model& model, const MeshBinding& binding);

// Both: the bound model, or why not.
Result<Model> bindMesh(const Model& model, const BindRequest& request, const Progress& progress = {},
                       const std::string& fileName = "");

// A node by index ("3") or by exact name; -1 when none.
int findNodeByKey(const Model& model, const std::string& key);

}  // namespace skin::weights
