// Properties of the reference kernels: a single influence is exact in both methods, the bind
// pose reproduces the rest positions, and scale in the joint matrices does not break DQS.
#include <gtest/gtest.h>

#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "common/compare.h"
#include "core/gltf/import.h"
#include "core/rig/generate.h"
#include "core/rig/pose.h"
#include "core/skinning/reference.h"
#include "core/skinning/skin_model.h"
#include "test_paths.h"

namespace skin {
namespace {

struct Mesh1 {
  std::vector<glm::vec3> pos, nrm, outP, outN;
  std::vector<uint16_t> joints;
  std::vector<float> weights;
  SkinningJob job(int k) {
    outP.resize(pos.size());
    outN.resize(pos.size());
    SkinningJob j;
    j.vertexCount = pos.size();
    j.influences = k;
    j.positions = pos.data();
    j.normals = nrm.data();
    j.joints = joints.data();
    j.weights = weights.data();
    j.outPositions = outP.data();
    j.outNormals = outN.data();
    return j;
  }
};

std::vector<glm::mat4> randomPalette(int n, std::mt19937& rng, float scale = 1.0f) {
  std::uniform_real_distribution<float> u(-1, 1);
  std::vector<glm::mat4> m;
  for (int i = 0; i < n; ++i) {
    glm::vec3 axis = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(1e-3f));
    m.push_back(glm::translate(glm::mat4(1), glm::vec3(u(rng), u(rng), u(rng)) * 3.0f) *
                glm::rotate(glm::mat4(1), u(rng) * 3.1f, axis) * glm::scale(glm::mat4(1), glm::vec3(scale)));
  }
  return m;
}

TEST(Skinning, SingleInfluenceIsExactInBothMethods) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1, 1);
  for (float scale : {1.0f, 0.01f, 100.0f}) {
    auto palette = randomPalette(16, rng, scale);
    Mesh1 m;
    for (int v = 0; v < 500; ++v) {
      m.pos.push_back(glm::vec3(u(rng), u(rng), u(rng)));
      m.nrm.push_back(glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(1e-3f)));
      m.joints.insert(m.joints.end(), {uint16_t(v % 16), 0, 0, 0});
      m.weights.insert(m.weights.end(), {1, 0, 0, 0});
    }
    SkinningJob job = m.job(4);
    ASSERT_EQ(job.validate(palette.size()), "");
    skinLbsReference(job, palette);
    auto lbsP = m.outP, lbsN = m.outN;
    skinDqsReference(job, makeDqsPalette(palette));
    for (size_t v = 0; v < m.pos.size(); ++v) {
      glm::vec3 want = glm::vec3(palette[v % 16] * glm::vec4(m.pos[v], 1));
      float tol = 2e-6f * std::max(1.0f, glm::length(want)) * std::max(1.0f, scale);
      EXPECT_LT(glm::length(lbsP[v] - want), tol);
      EXPECT_LT(glm::length(m.outP[v] - want), tol) << "scale " << scale;
      EXPECT_LT(glm::length(m.outN[v] - lbsN[v]), 1e-5f);
    }
  }
}

TEST(Skinning, MirroredJointFallsBackToLbs) {
  std::vector<glm::mat4> palette = {glm::mat4(1), glm::scale(glm::mat4(1), glm::vec3(-1, 1, 1))};
  DqsPalette dqs = makeDqsPalette(palette);
  EXPECT_TRUE(dqs.anyReflected);
  Mesh1 m;
  m.pos = {{1, 2, 3}};
  m.nrm = {{1, 0, 0}};
  m.joints = {0, 1, 0, 0};
  m.weights = {0.25f, 0.75f, 0, 0};
  SkinningJob job = m.job(4);
  skinDqsReference(job, dqs);
  EXPECT_LT(glm::length(m.outP[0] - glm::vec3(0.25f * 1 - 0.75f * 1, 2, 3)), 1e-6f);
}

TEST(Skinning, ValidateNamesTheBadJoint) {
  Mesh1 m;
  m.pos = {{0, 0, 0}, {1, 0, 0}};
  m.nrm = m.pos;
  m.joints = {0, 0, 0, 0, 0, 9, 0, 0};
  m.weights = {1, 0, 0, 0, 0.5f, 0.5f, 0, 0};
  EXPECT_EQ(m.job(4).validate(4), "vertex 1 uses joint 9, the palette has 4");
}

// In the bind pose every joint matrix is the identity, so both methods give back the mesh as
// stored — on the project's rig and on every shared model.
TEST(Skinning, BindPoseReproducesRestPositions) {
  std::vector<std::string> files = {"SimpleSkin/SimpleSkin.gltf", "RiggedSimple/RiggedSimple.glb",
                                    "RiggedFigure/RiggedFigure.glb", "CesiumMan/CesiumMan.glb", "Fox/Fox.glb",
                                    "BrainStem/BrainStem.glb", "RecursiveSkeletons/RecursiveSkeletons.glb",
                                    "RobotExpressive/RobotExpressive.glb"};
  std::vector<Model> models;
  models.push_back(makeCandyWrapperRig());
  models.push_back(makeEightInfluenceRig());
  for (const auto& f : files) {
    Warnings w;
    auto m = importGltf(test::assetsDir() + "/" + f, w);
    ASSERT_TRUE(m.ok()) << m.error().message;
    models.push_back(std::move(*m));
  }
  for (const Model& model : models) {
    auto draws = skinnedDraws(model);
    ASSERT_FALSE(draws.empty()) << model.path;
    for (Method method : {Method::Lbs, Method::Dqs}) {
      test::Worst worst;
      for (size_t i = 0; i < draws.size(); ++i) {
        Pose pose = bindPose(model, draws[i].skin);
        auto out = deformDraws(model, {draws[i]}, pose, {method, Kernel::Reference, 1});
        const Primitive& prim = model.meshes[model.nodes[draws[i].node].mesh].primitives[draws[i].primitive];
        ASSERT_EQ(out.size(), 1u);
        ASSERT_EQ(out[0].positions.size(), prim.vertexCount()) << model.path;
        for (size_t v = 0; v < prim.vertexCount(); ++v)
          worst.add(glm::length(out[0].positions[v] - prim.positions[v]) / std::max(1.0f, glm::length(prim.positions[v])));
      }
      EXPECT_LT(worst.value(), 1e-4) << model.path << " " << methodName(method);
      std::printf("[ bind pose ] %-24s %s: largest relative error %.2g\n", model.path.substr(model.path.rfind('/') + 1).c_str(),
                  methodName(method), worst.value());
    }
  }
}

}  // namespace
}  // namespace skin
