#pragma once
// A pose: a local TRS for every node (joints and the rest), plus morph weights per node.
// Forward kinematics turns it into world transforms and per-skin joint matrices.
#include <vector>

#include <glm/glm.hpp>

#include "core/math/transform.h"
#include "core/model.h"

namespace skin {

struct Pose {
  std::vector<Trs> local;                        // one per model node
  std::vector<std::vector<float>> morphWeights;  // one per node (empty for nodes without a mesh)
};

// The file's node transforms: the rest pose.
Pose restPose(const Model& model);

// The pose in which every joint of `skinIndex` sits where its inverse bind matrix says
// (worldFromJoint = inverse(IBM)); other nodes keep their rest transforms.
Pose bindPose(const Model& model, int skinIndex);

// worldFromNode for every node, walking model.nodeOrder (parents before children).
std::vector<glm::mat4> worldTransforms(const Model& model, const Pose& pose);

// Recomputes world transforms of `node` and its descendants only (a joint drag changes one
// subtree); `world` must hold valid transforms for every other node.
void updateSubtree(const Model& model, const Pose& pose, int node, std::vector<glm::mat4>& world);

// Joint matrices of a skin: worldFromJoint[j] * inverseBind[j] (glTF 2.0; the skinned mesh
// node's own transform is ignored). One extra entry at the end is the skeleton root's matrix,
// which vertices marked kFollowRoot use.
std::vector<glm::mat4> jointMatrices(const Model& model, int skinIndex, const std::vector<glm::mat4>& world);

// The skin's root joint (index into skin.joints): the first joint none of whose ancestors is a
// joint of the skin. `roots` receives every such joint (more than one: no common root).
int findRootJoint(const Model& model, const Skin& skin, std::vector<int>* roots = nullptr);

// Per node, whether its transform moves anything drawn: a skin's joint, a node drawing a mesh
// rigidly (no skin, or primitives without influences), or an ancestor of either. A skinned
// mesh's own node is not (glTF ignores its transform), nor a camera or an empty leaf.
std::vector<char> posableNodes(const Model& model);

// Setters the viewer's joint drag goes through; rotations are kept unit length.
void setLocal(Pose& pose, int node, const Trs& trs);
void setRotation(Pose& pose, int node, const glm::quat& rotation);

}  // namespace skin
