// `skinlab weights MODEL [--smooth N] [--normalize] [--prune T] [--max-influences K] -o OUT`:
// the viewer's whole-mesh weight operations, headless, saved with everything else kept.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "cli/args.h"
#include "cli/commands.h"
#include "core/gltf/file_types.h"
#include "core/gltf/import.h"
#include "core/gltf/save_edited.h"
#include "core/gltf/source_file.h"
#include "core/paint/mesh_ops.h"
#include "core/util/text.h"

namespace skin::cli {
namespace {

const char* kWeightsHelp =
    "usage: skinlab weights MODEL [--smooth N] [--normalize] [--prune T] [--max-influences K]\n"
    "                       [--force] -o OUT.glb|OUT.gltf|OUT.vrm\n"
    "  Runs whole-mesh weight operations on every skinned primitive, in this order: smooth N\n"
    "  iterations, normalize, prune weights below T (0..1), keep the K largest influences (1..32),\n"
    "  then writes OUT with everything but the skin attributes as MODEL had it. OUT is never\n"
    "  replaced unless --force is given, and never MODEL itself.\n";

}  // namespace

int runWeights(int argc, char** argv) {
  if (wantsHelp(argc, argv)) return std::cout << kWeightsHelp, 0;
  std::string error;
  auto args = parseArgs(argc, argv, 2,
                        {{"--smooth", true, "N"},
                         {"--normalize", false, ""},
                         {"--prune", true, "T"},
                         {"--max-influences", true, "K"},
                         {"--force", false, ""},
                         {"--output", true, "OUT"}},
                        error);
  if (!args) return usageError("weights", error, kWeightsHelp);
  if (args->positional.size() != 1) return usageError("weights", "expected one MODEL (" + modelFileList() + ")", kWeightsHelp);
  if (!args->has("--output")) return usageError("weights", "missing -o OUT.glb", kWeightsHelp);
  const std::string in = args->positional[0], out = *args->get("--output");
  if (const ModelFileType* t = modelFileTypeOf(out); !t || !t->writable)
    return usageError("weights", "-o '" + out + "': expected a " + modelFileList() + " name", kWeightsHelp);
  int smooth = 0, limitTo = 0;
  float prune = -1;
  if (auto v = args->get("--smooth"); v && (!parseIndex(*v, smooth) || smooth > 10000))
    return usageError("weights", "--smooth '" + *v + "': expected a whole number of iterations", kWeightsHelp);
  if (auto v = args->get("--max-influences"); v && (!parseIndex(*v, limitTo) || limitTo < 1 || limitTo > 32))
    return usageError("weights", "--max-influences '" + *v + "': expected 1 to 32", kWeightsHelp);
  if (auto v = args->get("--prune")) {
    char* end = nullptr;
    prune = std::strtof(v->c_str(), &end);
    if (v->empty() || *end || !(prune >= 0.0f && prune <= 1.0f))
      return usageError("weights", "--prune '" + *v + "': expected a weight from 0 to 1", kWeightsHelp);
  }
  if (!outputAllowed(in, out, args->has("--force"))) return 1;

  Warnings warnings;
  // The model and the file saved from it come from one read of MODEL (source_file.h).
  auto source = readSourceFile(in);
  if (!source) return std::cerr << "error: " << source.error().message << "\n", 1;
  auto model = importSource(*source, warnings);
  printWarningLines(warnings.items);
  if (!model) return std::cerr << "error: " << model.error().message << "\n", 1;
  paint::Rules rules;
  rules.maxInfluences = 0;  // no limit unless asked
  size_t primitives = 0, changed[4] = {0, 0, 0, 0};
  for (auto& mesh : model->meshes)
    for (auto& prim : mesh.primitives) {
      if (prim.influences == 0) continue;
      ++primitives;
      if (smooth > 0) {
        const auto c = paint::smoothAll(prim, paint::weldTopology(prim), smooth, rules);
        changed[0] += c.size();
        paint::applyChanges(prim, c);
      }
      if (args->has("--normalize")) {
        const auto c = paint::normalizeAll(prim, rules);
        changed[1] += c.size();
        paint::applyChanges(prim, c);
      }
      if (prune >= 0) {
        const auto c = paint::pruneAll(prim, prune, rules);
        changed[2] += c.size();
        paint::applyChanges(prim, c);
      }
      if (limitTo > 0) {
        const auto c = paint::limitAll(prim, limitTo, rules);
        changed[3] += c.size();
        paint::applyChanges(prim, c);
      }
    }
  if (primitives == 0) std::cerr << "warning: " << in << ": no skinned primitive; the file is written unchanged\n";
  SaveReport saved;
  if (Status s = saveEdited(*source, *model, out, &saved); !s) return std::cerr << "error: " << s.error().message << "\n", 1;
  for (const auto& note : saved.notes) std::cerr << "note: " << out << ": " << note << "\n";
  std::cout << out << ": " << primitives << " skinned primitive(s); vertices changed: smooth " << changed[0]
            << ", normalize " << changed[1] << ", prune " << changed[2] << ", limit " << changed[3] << "\n";
  return 0;
}

}  // namespace skin::cli
