// `skinlab autoweights MODEL --method envelope|heat|bbw [--skin N] [--max-influences K] -o OUT`:
// initial skinning weights computed from the skeleton and the mesh, saved with everything else
// the file holds.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli/args.h"
#include "cli/commands.h"
#include "core/gltf/file_types.h"
#include "core/gltf/import.h"
#include "core/gltf/save_edited.h"
#include "core/gltf/source_file.h"
#include "core/skinning/skin_model.h"
#include "core/util/text.h"
#include "core/weights/methods.h"

namespace skin::cli {
namespace {

std::string autoweightsHelp() {
  std::string methods;
  for (const auto& m : weights::autoWeightsMethods()) methods += "    " + m.id + ": " + m.description + "\n";
  return "usage: skinlab autoweights MODEL --method " + weights::autoWeightsMethodIds() +
         " [--skin N] [--max-influences K]\n"
         "                           [--force] -o OUT.glb|OUT.gltf|OUT.vrm\n"
         "  Computes skinning weights for every primitive skin N (default 0) deforms, from its bones\n"
         "  (joint to child; see the README), with one of:\n" +
         methods +
         "  Keeps the K largest influences (default 4).\n"
         "  Progress goes to stderr; OUT is replaced only with --force, MODEL never.\n";
}

// "envelope, heat or bbw"
std::string methodChoices() {
  const auto& t = weights::autoWeightsMethods();
  std::string s;
  for (size_t i = 0; i < t.size(); ++i) s += (i == 0 ? "" : i + 1 == t.size() ? " or " : ", ") + t[i].id;
  return s;
}

}  // namespace

int runAutoweights(int argc, char** argv) {
  const std::string help = autoweightsHelp();
  const char* kAutoweightsHelp = help.c_str();
  if (wantsHelp(argc, argv)) return std::cout << kAutoweightsHelp, 0;
  std::string error;
  auto args = parseArgs(argc, argv, 2,
                        {{"--method", true, weights::autoWeightsMethodIds()},
                         {"--skin", true, "N"},
                         {"--max-influences", true, "K"},
                         {"--force", false, ""},
                         {"--output", true, "OUT"}},
                        error);
  if (!args) return usageError("autoweights", error, kAutoweightsHelp);
  if (args->positional.size() != 1) return usageError("autoweights", "expected one MODEL (" + modelFileList() + ")", kAutoweightsHelp);
  if (!args->has("--output")) return usageError("autoweights", "missing -o OUT.glb", kAutoweightsHelp);
  const std::string method = args->get("--method").value_or("");
  const weights::AutoWeightsMethod* chosen = weights::findAutoWeightsMethod(method);
  if (!chosen) return usageError("autoweights", "--method '" + method + "': expected " + methodChoices(), kAutoweightsHelp);
  int skinIndex = 0, k = 4;
  if (auto v = args->get("--skin"); v && !parseIndex(*v, skinIndex))
    return usageError("autoweights", "--skin '" + *v + "': expected a skin index", kAutoweightsHelp);
  if (auto v = args->get("--max-influences"); v && (!parseIndex(*v, k) || k < 1 || k > 8))
    return usageError("autoweights", "--max-influences '" + *v + "': expected 1 to 8", kAutoweightsHelp);
  const std::string in = args->positional[0], out = *args->get("--output");
  if (const ModelFileType* t = modelFileTypeOf(out); !t || !t->writable)
    return usageError("autoweights", "-o '" + out + "': expected a " + modelFileList() + " name", kAutoweightsHelp);
  if (!outputAllowed(in, out, args->has("--force"))) return 1;

  Warnings warnings;
  // The model and the file saved from it come from one read of MODEL (source_file.h).
  auto source = readSourceFile(in);
  if (!source) return std::cerr << "error: " << source.error().message << "\n", 1;
  auto model = importSource(*source, warnings);
  printWarningLines(warnings.items);
  if (!model) return std::cerr << "error: " << model.error().message << "\n", 1;
  if (skinIndex >= static_cast<int>(model->skins.size()))
    return std::cerr << "error: " << in << ": the model has " << model->skins.size() << " skins, no skin " << skinIndex << "\n", 1;
  const Skin& skin = model->skins[skinIndex];
  const auto bones = weights::skinBones(*model, skin);
  const auto primitives = skinnedPrimitives(*model, skinIndex);
  if (primitives.empty()) return std::cerr << "error: " << in << ": skin " << skinIndex << " deforms no primitive\n", 1;
  // One set of default radii for the whole skin, as the viewer has.
  const auto envelopes = chosen->usesEnvelopes ? weights::skinDefaultEnvelopes(*model, skinIndex, bones)
                                               : std::vector<weights::Envelope>{};
  size_t done = 0, vertices = 0;
  for (const auto& [m, p] : primitives) {
    Primitive& prim = model->meshes[m].primitives[p];
    const std::string where = "meshes[" + std::to_string(m) + "].primitives[" + std::to_string(p) + "]";
    bool reported = false;
    auto progress = [&](float share) {
      std::fprintf(stderr, "\r%s: %s %3.0f%% (primitive %zu of %zu)", method.c_str(), where.c_str(), 100.0f * share,
                   done + 1, primitives.size());
      reported = true;
      return true;
    };
    const weights::WeightResult result = chosen->compute(prim, bones, envelopes, k, progress);
    if (reported) std::fprintf(stderr, "\n");
    for (const auto& note : result.notes) std::cerr << "note: " << where << ": " << note << "\n";
    for (size_t v = 0; v < prim.vertexCount(); ++v) paint::write(prim, v, result.weights[v]);
    vertices += prim.vertexCount();
    ++done;
  }
  SaveReport saved;
  if (Status s = saveEdited(*source, *model, out, &saved); !s) return std::cerr << "error: " << s.error().message << "\n", 1;
  for (const auto& note : saved.notes) std::cerr << "note: " << out << ": " << note << "\n";
  std::cout << out << ": " << method << " weights for " << vertices << " vertices of " << primitives.size()
            << " primitive(s), " << bones.size() << " bones, at most " << k << " influences\n";
  return 0;
}

}  // namespace skin::cli
