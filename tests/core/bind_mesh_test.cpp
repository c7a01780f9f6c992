// Binding an unskinned mesh to a skin: at rest the bound mesh is exactly where the rigid one was
// drawn (positions and normals, morph targets included, mirrored transforms, IBMs that do not
// match the rest pose), its weights are valid, posing deforms it, saving keeps it, and every
// case that cannot be bound says why.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include <glm/gtc/matrix_transform.hpp>

#include "common/compare.h"
#include "core/gltf/export.h"
#include "core/gltf/import.h"
#include "core/gltf/save_edited.h"
#include "core/mesh/bounds.h"
#include "core/mesh/morph.h"
#include "core/paint/influences.h"
#include "core/rig/generate.h"
#include "core/skinning/skin_model.h"
#include "core/weights/bind_mesh.h"
#include "test_paths.h"

namespace skin {
namespace {

namespace fs = std::filesystem;

std::string fixture() { return test::projectAssets() + "/../tests/data/unbound_candy_wrapper.glb"; }

std::vector<char> bytesOf(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

struct World {
  std::vector<glm::vec3> positions, normals;
};

// The rigid mesh of `node` as drawn at rest: morphed, then the node's world transform.
World rigidWorld(const Model& m, int node) {
  const Pose rest = restPose(m);
  const glm::mat4 w = worldTransforms(m, rest)[node];
  const glm::mat3 nm = glm::transpose(glm::inverse(glm::mat3(w)));
  World out;
  for (const auto& prim : m.meshes[m.nodes[node].mesh].primitives) {
    MorphedAttributes morphed;
    const bool has = applyMorphTargets(prim, rest.morphWeights[node], morphed);
    const auto& pos = has ? morphed.positions : prim.positions;
    const auto& nor = has && !morphed.normals.empty() ? morphed.normals : prim.normals;
    for (const auto& p : pos) out.positions.push_back(glm::vec3(w * glm::vec4(p, 1)));
    for (const auto& n : nor) out.normals.push_back(glm::normalize(nm * n));
  }
  return out;
}

// The skinned draws of `node` deformed at `pose`.
World skinnedWorld(const Model& m, int node, const Pose& pose, Method method = Method::Lbs) {
  std::vector<SkinnedDraw> draws;
  for (const auto& d : skinnedDraws(m))
    if (d.node == node) draws.push_back(d);
  World out;
  for (const auto& d : deformDraws(m, draws, pose, {method, Kernel::Reference, 1})) {
    out.positions.insert(out.positions.end(), d.positions.begin(), d.positions.end());
    out.normals.insert(out.normals.end(), d.normals.begin(), d.normals.end());
  }
  return out;
}

float sizeOf(const World& w) { return std::max(boundsOf(w.positions).diagonal(), 1e-6f); }

void expectSameAtRest(const World& want, const World& got, float relative = 1e-5f) {
  ASSERT_EQ(want.positions.size(), got.positions.size());
  test::Worst pos, nor;
  for (size_t v = 0; v < want.positions.size(); ++v) pos.add(glm::length(want.positions[v] - got.positions[v]));
  EXPECT_LT(pos.value(), relative * sizeOf(want));
  if (want.normals.empty()) return;
  ASSERT_EQ(want.normals.size(), got.normals.size());
  for (size_t v = 0; v < want.normals.size(); ++v) nor.add(glm::length(want.normals[v] - glm::normalize(got.normals[v])));
  EXPECT_LT(nor.value(), 1e-4);
}

void expectValidWeights(const Mesh& mesh, size_t joints, int k) {
  for (const auto& prim : mesh.primitives) {
    ASSERT_GT(prim.influences, 0);
    for (size_t v = 0; v < prim.vertexCount(); ++v) {
      const auto list = paint::read(prim, v);
      ASSERT_FALSE(list.empty()) << "vertex " << v;
      EXPECT_LE(static_cast<int>(list.size()), k);
      EXPECT_NEAR(paint::sum(list), 1.0f, 1e-5f) << "vertex " << v;
      for (const auto& in : list) {
        EXPECT_LT(in.joint, joints);
        EXPECT_GE(in.weight, 0.0f);
      }
    }
  }
}

TEST(BindFixture, CommittedFileMatchesTheGenerator) {
  const fs::path dir = fs::temp_directory_path() / ("skinlab-bind-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  ASSERT_TRUE(exportGltf(makeUnboundCandyWrapperRig(), (dir / "unbound_candy_wrapper.glb").string()).ok());
  EXPECT_EQ(bytesOf(dir / "unbound_candy_wrapper.glb"), bytesOf(fixture()))
      << "tests/data/unbound_candy_wrapper.glb differs from makeUnboundCandyWrapperRig(): copy "
      << (dir / "unbound_candy_wrapper.glb") << " over it";
  Warnings w;
  auto m = importGltf(fixture(), w);
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_TRUE(w.empty()) << w.items[0];
  EXPECT_EQ(m->nodes[2].skin, -1);
  EXPECT_EQ(m->meshes[0].primitives[0].influences, 0);
  ASSERT_EQ(m->meshes[0].primitives[0].targets.size(), 1u);
  EXPECT_TRUE(skinnedDraws(*m).empty());
}

class BindEachMethod : public ::testing::TestWithParam<std::string> {};

TEST_P(BindEachMethod, RestPoseIsWhatWasDrawnAndPosingDeforms) {
  const Model m = makeUnboundCandyWrapperRig();
  weights::BindRequest r;
  r.node = 2;
  r.method = GetParam();
  auto bound = weights::bindMesh(m, r);
  ASSERT_TRUE(bound.ok()) << bound.error().message;
  EXPECT_EQ(bound->nodes[2].skin, 0);
  EXPECT_EQ(bound->meshes.size(), 1u);  // the mesh was the node's alone
  EXPECT_EQ(bound->nodes[2].rest, Trs{});  // nothing else used the node's transform
  expectValidWeights(bound->meshes[0], 2, 4);
  const World want = rigidWorld(m, 2);
  for (Method method : skinningMethods()) expectSameAtRest(want, skinnedWorld(*bound, 2, restPose(*bound), method));
  // Tip turned a quarter about z: the far end follows it, the near end stays.
  Pose bent = restPose(*bound);
  bent.local[1].rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1));
  const World posed = skinnedWorld(*bound, 2, bent);
  const glm::mat4 turn = glm::translate(glm::mat4(1), glm::vec3(1, 0, 0)) * glm::mat4_cast(bent.local[1].rotation) *
                         glm::translate(glm::mat4(1), glm::vec3(-1, 0, 0));
  size_t far = 0, near = 0;
  for (size_t v = 0; v < want.positions.size(); ++v) {
    const glm::vec3 p = want.positions[v];
    if (p.x > 1.8f) {
      // Turned with Tip (automatic weights leave Base a little there): about 1 unit away from rest.
      EXPECT_LT(glm::length(posed.positions[v] - glm::vec3(turn * glm::vec4(p, 1))), 0.1f) << v;
      EXPECT_GT(glm::length(posed.positions[v] - p), 0.8f) << v;
      ++far;
    } else if (p.x < 0.3f) {
      EXPECT_LT(glm::length(posed.positions[v] - p), 0.05f) << v;
      ++near;
    }
  }
  EXPECT_GT(far, 10u);
  EXPECT_GT(near, 10u);
}

INSTANTIATE_TEST_SUITE_P(Methods, BindEachMethod, ::testing::Values("envelope", "heat", "bbw"));

TEST(Bind, MirroringTransformKeepsTheSurfaceFacingOut) {
  Model m = makeUnboundCandyWrapperRig();
  m.nodes[2].rest.scale.x = -m.nodes[2].rest.scale.x;  // a mirror; the cylinder moves but stays a cylinder
  m.nodes[2].restMatrix = toMatrix(m.nodes[2].rest);
  weights::BindRequest r;
  r.node = 2;
  r.method = "envelope";
  auto binding = weights::computeBinding(m, r);
  ASSERT_TRUE(binding.ok()) << binding.error().message;
  Model bound = m;
  weights::applyBinding(bound, *binding);
  const World want = rigidWorld(m, 2);
  expectSameAtRest(want, skinnedWorld(bound, 2, restPose(bound)));
  // Every side triangle's face normal (from its winding) agrees with its vertices' normals.
  const Primitive& p = bound.meshes[0].primitives[0];
  const auto tris = p.triangles();
  size_t agree = 0, total = 0;
  for (size_t t = 0; t + 2 < tris.size(); t += 3) {
    const glm::vec3 a = p.positions[tris[t]], b = p.positions[tris[t + 1]], c = p.positions[tris[t + 2]];
    const glm::vec3 face = glm::cross(b - a, c - a);
    if (glm::length(face) < 1e-9f) continue;
    ++total;
    agree += glm::dot(face, p.normals[tris[t]] + p.normals[tris[t + 1]] + p.normals[tris[t + 2]]) > 0;
  }
  EXPECT_EQ(agree, total);
}

TEST(Bind, SharedMeshGetsItsOwnCopy) {
  Model m = makeUnboundCandyWrapperRig();
  Node other = m.nodes[2];
  other.name = "Second";
  other.rest.translation += glm::vec3(0, 1, 0);
  other.restMatrix = toMatrix(other.rest);
  m.nodes.push_back(other);
  m.nodeOrder.push_back(3);
  m.scenes[0].roots.push_back(3);
  const Mesh before = m.meshes[0];
  weights::BindRequest r;
  r.node = 3;
  r.method = "envelope";
  auto bound = weights::bindMesh(m, r);
  ASSERT_TRUE(bound.ok()) << bound.error().message;
  ASSERT_EQ(bound->meshes.size(), 2u);
  EXPECT_EQ(bound->nodes[2].mesh, 0);
  EXPECT_EQ(bound->nodes[2].skin, -1);
  EXPECT_EQ(bound->meshes[0].primitives[0].positions, before.primitives[0].positions);
  EXPECT_EQ(bound->nodes[3].mesh, 1);
  EXPECT_EQ(bound->meshes[1].copyOf, 0);
  expectSameAtRest(rigidWorld(m, 3), skinnedWorld(*bound, 3, restPose(*bound)));
}

TEST(Bind, InverseBindMatricesThatDoNotMatchTheRestPose) {
  // The skeleton was moved after its bind: Tip's IBM says x = 0.8, its rest pose x = 1. The
  // user saw the mesh beside the skeleton at rest; at rest it must stay where it was drawn.
  Model m = makeUnboundCandyWrapperRig();
  m.skins[0].inverseBind[1] = glm::translate(glm::mat4(1), glm::vec3(-0.8f, 0, 0)) *
                              glm::mat4_cast(glm::angleAxis(0.3f, glm::vec3(0, 1, 0)));
  weights::BindRequest r;
  r.node = 2;
  r.method = "heat";
  auto binding = weights::computeBinding(m, r);
  ASSERT_TRUE(binding.ok()) << binding.error().message;
  EXPECT_TRUE(binding->bindPoseDiffers);
  Model bound = m;
  weights::applyBinding(bound, *binding);
  EXPECT_EQ(bound.skins[0].inverseBind, m.skins[0].inverseBind);  // the file's IBMs stay
  expectSameAtRest(rigidWorld(m, 2), skinnedWorld(bound, 2, restPose(bound), Method::Lbs));
}

TEST(Bind, SavedFileKeepsTheBindingAndEverythingElse) {
  Warnings w;
  auto m = importGltf(fixture(), w);
  ASSERT_TRUE(m.ok()) << m.error().message;
  weights::BindRequest r;
  r.node = 2;
  r.method = "envelope";
  auto bound = weights::bindMesh(*m, r, {}, "unbound_candy_wrapper.glb");
  ASSERT_TRUE(bound.ok()) << bound.error().message;
  const fs::path out = fs::temp_directory_path() / ("skinlab-bound-" + std::to_string(::getpid()) + ".glb");
  ASSERT_TRUE(saveEdited(fixture(), *bound, out.string()).ok());
  Warnings w2;
  auto again = importGltf(out.string(), w2);
  fs::remove(out);
  ASSERT_TRUE(again.ok()) << again.error().message;
  EXPECT_TRUE(w2.empty()) << w2.items[0];
  EXPECT_EQ(again->nodes[2].skin, 0);
  EXPECT_EQ(again->nodes[2].rest, Trs{});
  EXPECT_EQ(again->animations.size(), m->animations.size());
  ASSERT_EQ(again->meshes[0].primitives[0].targets.size(), 1u);
  EXPECT_EQ(again->meshes[0].primitives[0].texcoords, m->meshes[0].primitives[0].texcoords);
  expectValidWeights(again->meshes[0], 2, 4);
  expectSameAtRest(rigidWorld(*m, 2), skinnedWorld(*again, 2, restPose(*again)));
}

TEST(Bind, SavedCopyOfASharedMeshAndAMirror) {
  // Two nodes draw the mesh; the bound one mirrors: the file gains a mesh with its own indices.
  Model src = makeUnboundCandyWrapperRig();
  Node other = src.nodes[2];
  other.name = "Mirrored";
  other.rest.scale.y = -other.rest.scale.y;
  other.restMatrix = toMatrix(other.rest);
  src.nodes.push_back(other);
  src.nodeOrder.push_back(3);
  src.scenes[0].roots.push_back(3);
  const fs::path dir = fs::temp_directory_path() / ("skinlab-bind-shared-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  ASSERT_TRUE(exportGltf(src, (dir / "two.gltf").string()).ok());
  Warnings w;
  auto m = importGltf((dir / "two.gltf").string(), w);
  ASSERT_TRUE(m.ok()) << m.error().message;
  weights::BindRequest r;
  r.node = 3;
  r.method = "envelope";
  auto bound = weights::bindMesh(*m, r);
  ASSERT_TRUE(bound.ok()) << bound.error().message;
  ASSERT_TRUE(saveEdited((dir / "two.gltf").string(), *bound, (dir / "bound.glb").string()).ok());
  Warnings w2;
  auto again = importGltf((dir / "bound.glb").string(), w2);
  fs::remove_all(dir);
  ASSERT_TRUE(again.ok()) << again.error().message;
  EXPECT_TRUE(w2.empty()) << w2.items[0];
  ASSERT_EQ(again->meshes.size(), 2u);
  EXPECT_EQ(again->nodes[2].mesh, 0);
  EXPECT_EQ(again->nodes[2].skin, -1);
  EXPECT_EQ(again->meshes[0].primitives[0].positions, m->meshes[0].primitives[0].positions);
  EXPECT_EQ(again->nodes[3].mesh, 1);
  EXPECT_EQ(again->nodes[3].skin, 0);
  EXPECT_EQ(again->meshes[1].primitives[0].indices, bound->meshes[1].primitives[0].indices);
  expectSameAtRest(rigidWorld(*m, 3), skinnedWorld(*again, 3, restPose(*again)));
}

TEST(Bind, RefusesWhatCannotBeBound) {
  const Model m = makeUnboundCandyWrapperRig();
  auto message = [&](const Model& model, int node, int skin, const std::string& method = "envelope") {
    weights::BindRequest r;
    r.node = node;
    r.skin = skin;
    r.method = method;
    auto b = weights::computeBinding(model, r, {}, "rig.glb");
    return b.ok() ? std::string("bound") : b.error().message;
  };
  EXPECT_EQ(message(m, 0, 0), "rig.glb: nodes[0] 'Base' draws no mesh");
  EXPECT_EQ(message(m, 9, 0), "rig.glb: nodes[9]: no such node (the file has 3)");
  EXPECT_EQ(message(m, 2, 3), "rig.glb: skins[3]: no such skin (the file has 1)");
  EXPECT_NE(message(m, 2, 0, "magic").find("'magic' is not an automatic-weight method (envelope, heat, bbw)"),
            std::string::npos);
  const Model skinned = makeCandyWrapperRig();
  EXPECT_NE(message(skinned, 2, 0).find("nodes[2] 'Cylinder' is already skinned (skin 0)"), std::string::npos);
  Model lines = m;
  lines.meshes[0].primitives[0].mode = PrimitiveMode::Lines;
  EXPECT_NE(message(lines, 2, 0).find("meshes[0].primitives[0] draws lines: only triangle meshes can be bound"),
            std::string::npos);
  Model noSkins = m;
  noSkins.skins.clear();
  EXPECT_EQ(message(noSkins, 2, 0), "rig.glb: the file has no skin to bind nodes[2] 'Cylinder' to");
  Model flat = m;
  flat.nodes[2].rest.scale = glm::vec3(1, 0, 1);
  flat.nodes[2].restMatrix = toMatrix(flat.nodes[2].rest);
  EXPECT_NE(message(flat, 2, 0).find("singular"), std::string::npos);
  // Cancelled from the progress callback: an error, and nothing half done.
  weights::BindRequest r;
  r.node = 2;
  r.method = "heat";
  auto cancelled = weights::computeBinding(m, r, [](float) { return false; });
  ASSERT_FALSE(cancelled.ok());
  EXPECT_NE(cancelled.error().message.find("cancelled"), std::string::npos);
}

TEST(Bind, FindsNodesByIndexOrName) {
  const Model m = makeUnboundCandyWrapperRig();
  EXPECT_EQ(weights::findNodeByKey(m, "2"), 2);
  EXPECT_EQ(weights::findNodeByKey(m, "Cylinder"), 2);
  EXPECT_EQ(weights::findNodeByKey(m, "7"), -1);
  EXPECT_EQ(weights::findNodeByKey(m, "Nope"), -1);
  EXPECT_EQ(weights::findNodeByKey(m, "99999999999999"), -1);
}

// A real file: RobotExpressive's Torso is a rigid mesh under a joint, beside two skins.
TEST(Bind, RobotExpressiveTorso) {
  Warnings w;
  const std::string path = test::assetsDir() + "/RobotExpressive/RobotExpressive.glb";
  auto m = importGltf(path, w);
  ASSERT_TRUE(m.ok()) << m.error().message;
  const int torso = weights::findNodeByKey(*m, "Torso");
  ASSERT_GE(torso, 0);
  ASSERT_EQ(m->nodes[torso].skin, -1);
  weights::BindRequest r;
  r.node = torso;
  r.skin = 0;
  r.method = "envelope";
  auto binding = weights::computeBinding(*m, r);
  ASSERT_TRUE(binding.ok()) << binding.error().message;
  EXPECT_TRUE(binding->resetTransform);  // a leaf nothing animates: its transform becomes the identity
  Model bound = *m;
  weights::applyBinding(bound, *binding);
  expectValidWeights(bound.meshes[bound.nodes[torso].mesh], m->skins[0].joints.size(), 4);
  expectSameAtRest(rigidWorld(*m, torso), skinnedWorld(bound, torso, restPose(bound)));
  const fs::path out = fs::temp_directory_path() / ("skinlab-robot-" + std::to_string(::getpid()) + ".glb");
  ASSERT_TRUE(saveEdited(path, bound, out.string()).ok());
  Warnings w2;
  auto again = importGltf(out.string(), w2);
  fs::remove(out);
  ASSERT_TRUE(again.ok()) << again.error().message;
  EXPECT_EQ(again->nodes[torso].skin, 0);
  expectSameAtRest(rigidWorld(*m, torso), skinnedWorld(*again, torso, restPose(*again)));
}

}  // namespace
}  // namespace skin
