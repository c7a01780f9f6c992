// libFuzzer target over the glTF importer: GLB or JSON bytes with their external files served
// from memory (bundle.h), never from the disk. A model that imports is then used the way the
// program uses one (rest pose, animations, both skinning kernels, the pose file round trip), so
// that whatever validation lets through is known to be safe downstream too.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>

#include "bundle.h"
#include "core/anim/sample.h"
#include "core/gltf/import.h"
#include "core/rig/pose.h"
#include "core/rig/pose_file.h"
#include "core/skinning/skin_model.h"

namespace {

// Skinning is linear in the vertex count; beyond this an input only slows the fuzzer down.
constexpr size_t kMaxSkinnedVertices = 1 << 16;

void useModel(const skin::Model& model) {
  skin::Pose pose = skin::restPose(model);
  for (const auto& a : model.animations) {
    skin::applyAnimation(model, a, a.start, pose);
    skin::applyAnimation(model, a, 0.5f * (a.start + a.end), pose);
    skin::applyAnimation(model, a, a.end + 1.0f, pose);
  }
  auto world = skin::worldTransforms(model, pose);
  for (size_t s = 0; s < model.skins.size(); ++s) skin::jointMatrices(model, static_cast<int>(s), world);

  auto draws = skin::skinnedDraws(model);
  size_t vertices = 0;
  for (const auto& d : draws) vertices += model.meshes[model.nodes[d.node].mesh].primitives[d.primitive].vertexCount();
  if (vertices <= kMaxSkinnedVertices)
    for (skin::Method m : {skin::Method::Lbs, skin::Method::Dqs})
      for (skin::Kernel k : {skin::Kernel::Reference, skin::Kernel::Fast})
        skin::deformDraws(model, draws, pose, {m, k, 1, nullptr});

  skin::Warnings ignored;
  skin::Pose back = skin::restPose(model);
  (void)skin::poseFromJson(model, skin::poseToJson(model, pose), "fuzz.json", back, ignored);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  skin::fuzz::Bundle b = skin::fuzz::decodeBundle(data, size);
  skin::Warnings warnings;
  auto model = skin::importGltfFromMemory("fuzz.gltf", std::move(b.document), b.files, warnings);
  // SKINLAB_FUZZ_VERBOSE=1 fuzz_importer FILE shows what the importer said (triage, seeds).
  static const bool verbose = std::getenv("SKINLAB_FUZZ_VERBOSE") != nullptr;
  if (verbose) {
    for (const auto& w : warnings.items) std::cerr << "warning: " << w << "\n";
    std::cerr << (model ? "imported: " + std::to_string(model->nodes.size()) + " nodes" : "error: " + model.error().message)
              << "\n";
  }
  if (model) useModel(*model);
  return 0;
}
