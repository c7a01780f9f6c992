// The fast kernels against the reference ones, vertex by vertex, over the shapes that take
// different code paths: influence counts around the 4-slot groups, partial blocks, optional
// attributes, each DQS stretch kind, reflected joints and the threaded split; and each
// instruction-set path (skinLbsOn/skinDqsOn) on its own, where the CPU runs it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/skinning/fast.h"
#include "core/skinning/reference.h"

namespace skin {
namespace {

enum class Rig { Rigid, Uniform, General, Reflected };

std::vector<glm::mat4> makeJoints(Rig rig, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), scale(0.5f, 2.0f);
  std::vector<glm::mat4> m(24);
  for (auto& j : m) {
    glm::quat q = glm::normalize(glm::quat(u(rng), u(rng), u(rng), u(rng)));
    j = glm::translate(glm::mat4(1.0f), 2.0f * glm::vec3(u(rng), u(rng), u(rng))) * glm::mat4_cast(q);
    if (rig == Rig::Uniform) j = glm::scale(j, glm::vec3(2.5f));
    if (rig == Rig::General || rig == Rig::Reflected) {
      // Scale along a rotated frame: S has shear in the joint's own axes.
      glm::mat4 f = glm::mat4_cast(glm::normalize(glm::quat(u(rng), u(rng), u(rng), u(rng))));
      j = j * f * glm::scale(glm::mat4(1.0f), glm::vec3(scale(rng), scale(rng), scale(rng))) * glm::transpose(f);
    }
  }
  if (rig == Rig::Reflected) m[3] = glm::scale(m[3], glm::vec3(-1.0f, 1.0f, 1.0f));
  return m;
}

struct Mesh {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec4> tangents;
  std::vector<uint16_t> joints;
  std::vector<float> weights;
};

Mesh makeMesh(size_t vertices, int k, uint16_t jointCount, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), w01(0.0f, 1.0f);
  std::uniform_int_distribution<int> joint(0, jointCount - 1), kind(0, 5);
  Mesh m;
  for (size_t v = 0; v < vertices; ++v) {
    m.positions.emplace_back(u(rng), u(rng), u(rng));
    m.normals.push_back(glm::normalize(glm::vec3(u(rng), u(rng), u(rng))));
    m.tangents.emplace_back(glm::normalize(glm::vec3(u(rng), u(rng), u(rng))), v % 2 ? 1.0f : -1.0f);
    std::vector<float> w(k);
    int shape = kind(rng);
    for (int i = 0; i < k; ++i) {
      m.joints.push_back(static_cast<uint16_t>(joint(rng)));
      // Ties test the pivot rule (first of the largest); zeros the skipped influences.
      w[i] = shape == 0 ? 1.0f : shape == 1 && i % 2 ? 0.0f : w01(rng);
    }
    float sum = 0.0f;
    for (float x : w) sum += x;
    if (sum == 0.0f) w[0] = sum = 1.0f;
    for (float x : w) m.weights.push_back(x / sum);
  }
  m.normals[0] = glm::vec3(0.0f);  // the reference leaves a zero normal as it is
  return m;
}

struct Outputs {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec4> tangents;
};

SkinningJob makeJob(const Mesh& m, int k, bool normals, bool tangents, Outputs& out) {
  size_t n = m.positions.size();
  out.positions.assign(n, glm::vec3(0.0f));
  out.normals.assign(normals ? n : 0, glm::vec3(0.0f));
  out.tangents.assign(tangents ? n : 0, glm::vec4(0.0f));
  SkinningJob job;
  job.vertexCount = n;
  job.influences = k;
  job.positions = m.positions.data();
  job.normals = normals ? m.normals.data() : nullptr;
  job.tangents = tangents ? m.tangents.data() : nullptr;
  job.joints = m.joints.data();
  job.weights = m.weights.data();
  job.outPositions = out.positions.data();
  job.outNormals = normals ? out.normals.data() : nullptr;
  job.outTangents = tangents ? out.tangents.data() : nullptr;
  return job;
}

void expectSame(const Outputs& fast, const Outputs& ref) {
  // Outputs are up to about 10 long (positions up to 1, scale 2.5, translations up to 2).
  constexpr float kPositionTolerance = 1e-5f * 10.0f;
  // Unit vectors: normalising magnifies rounding where an LBS blend nearly cancels (seen: 7e-6).
  constexpr float kDirectionTolerance = 1e-4f;
  for (size_t v = 0; v < ref.positions.size(); ++v) {
    ASSERT_LT(glm::length(fast.positions[v] - ref.positions[v]), kPositionTolerance) << "position of vertex " << v;
    if (!ref.normals.empty()) {
      ASSERT_LT(glm::length(fast.normals[v] - ref.normals[v]), kDirectionTolerance) << "normal of vertex " << v;
    }
    if (!ref.tangents.empty()) {
      ASSERT_LT(glm::length(fast.tangents[v] - ref.tangents[v]), kDirectionTolerance) << "tangent of vertex " << v;
      ASSERT_EQ(fast.tangents[v].w, ref.tangents[v].w) << "handedness of vertex " << v;
    }
  }
}

struct Attributes {
  bool normals, tangents;
};
constexpr Attributes kAttributes[] = {{false, false}, {true, false}, {false, true}, {true, true}};
const std::vector<int> kInfluences = {1, 2, 4, 6, 8, 12};

// Both kernels, every influence count and attribute set, on one rig and vertex count; on the
// default path (skinLbs/skinDqs), or on `isa` where given.
void checkAll(Rig rig, size_t vertices, int threads, const std::vector<int>& influences = kInfluences,
              const KernelIsa* isa = nullptr) {
  std::mt19937 rng(static_cast<unsigned>(vertices * 31 + static_cast<int>(rig)));
  std::vector<glm::mat4> joints = makeJoints(rig, rng);
  DqsPalette palette = makeDqsPalette(joints);
  for (int k : influences) {
    Mesh mesh = makeMesh(vertices, k, static_cast<uint16_t>(joints.size()), rng);
    for (Attributes a : kAttributes) {
      SCOPED_TRACE("K=" + std::to_string(k) + " normals=" + std::to_string(a.normals) +
                   " tangents=" + std::to_string(a.tangents));
      Outputs ref, fast;
      SkinningJob refJob = makeJob(mesh, k, a.normals, a.tangents, ref);
      SkinningJob fastJob = makeJob(mesh, k, a.normals, a.tangents, fast);
      ASSERT_EQ(fastJob.validate(joints.size()), "");

      skinLbsReference(refJob, joints);
      if (isa) skinLbsOn(*isa, fastJob, joints, threads);
      else skinLbs(fastJob, joints, threads);
      {
        SCOPED_TRACE("LBS");
        expectSame(fast, ref);
      }
      skinDqsReference(refJob, palette);
      if (isa) skinDqsOn(*isa, fastJob, palette, threads);
      else skinDqs(fastJob, palette, threads);
      {
        SCOPED_TRACE("DQS");
        expectSame(fast, ref);
      }
    }
  }
}

TEST(FastKernels, PaletteKindsAreWhatTheTestsAssume) {
  std::mt19937 rng(1);
  EXPECT_EQ(makeDqsPalette(makeJoints(Rig::Rigid, rng)).stretchKind, StretchKind::Identity);
  EXPECT_EQ(makeDqsPalette(makeJoints(Rig::Uniform, rng)).stretchKind, StretchKind::Uniform);
  EXPECT_EQ(makeDqsPalette(makeJoints(Rig::General, rng)).stretchKind, StretchKind::General);
  EXPECT_TRUE(makeDqsPalette(makeJoints(Rig::Reflected, rng)).anyReflected);
}

TEST(FastKernels, RigidJoints) {
  for (size_t v : {1, 7, 8, 13, 37}) checkAll(Rig::Rigid, v, 1);
}
TEST(FastKernels, UniformScale) {
  for (size_t v : {5, 16, 29}) checkAll(Rig::Uniform, v, 1);
}
TEST(FastKernels, GeneralStretch) {
  for (size_t v : {3, 24, 45}) checkAll(Rig::General, v, 1);
}
TEST(FastKernels, ReflectedJoint) {
  for (size_t v : {6, 64, 101}) checkAll(Rig::Reflected, v, 1);
}
TEST(FastKernels, TwoThreads) {
  // Large enough to be split; odd, so that the last range ends in a partial block.
  checkAll(Rig::General, 5003, 2);
  checkAll(Rig::Reflected, 4099, 2);
}
TEST(FastKernels, AllHardwareThreads) { checkAll(Rig::Rigid, 9001, 0); }

// One path, forced: every rig, K = 1..8, vertex counts that leave tails of every length.
void checkPath(KernelIsa isa) {
  if (!kernelIsaSupported(isa)) GTEST_SKIP() << "this CPU lacks " << kernelIsaName(isa);
  SCOPED_TRACE(kernelIsaName(isa));
  const std::vector<int> k1to8 = {1, 2, 3, 4, 5, 6, 7, 8};
  for (Rig rig : {Rig::Rigid, Rig::Uniform, Rig::General, Rig::Reflected})
    for (size_t v : {1, 9, 15, 23, 29}) {
      SCOPED_TRACE("rig " + std::to_string(static_cast<int>(rig)) + ", " + std::to_string(v) + " vertices");
      checkAll(rig, v, 1, k1to8, &isa);
    }
  checkAll(Rig::General, 4101, 2, {4, 8}, &isa);
}
TEST(FastKernels, Avx2Path) { checkPath(KernelIsa::Avx2); }
TEST(FastKernels, Avx512Path) { checkPath(KernelIsa::Avx512); }

TEST(FastKernels, DefaultPathIsSupportedAndHonoursTheCap) {
  const KernelIsa isa = kernelIsa();
  EXPECT_TRUE(kernelIsaSupported(isa)) << kernelIsaName(isa);
  EXPECT_TRUE(kernelIsaSupported(KernelIsa::Reference));
  // SKINLAB_KERNEL_ISA (read once) caps the default; CI can run this binary under each word.
  if (const char* cap = std::getenv("SKINLAB_KERNEL_ISA")) {
    for (KernelIsa word : {KernelIsa::Reference, KernelIsa::Avx2, KernelIsa::Avx512}) {
      if (std::strcmp(cap, kernelIsaName(word)) == 0) {
        EXPECT_LE(static_cast<int>(isa), static_cast<int>(word));
      }
    }
  }
}

TEST(FastKernels, EmptyJob) {
  SkinningJob job;
  job.influences = 4;
  std::vector<glm::mat4> joints(1, glm::mat4(1.0f));
  skinLbs(job, joints, 2);
  skinDqs(job, makeDqsPalette(joints), 2);
}

}  // namespace
}  // namespace skin
