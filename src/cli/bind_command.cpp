// `skinlab bind MODEL --mesh NODE --skin N --method envelope|heat|bbw -o OUT`: gives an unskinned
// mesh node a skin of the file (core/weights/bind_mesh.h), saved with everything else it holds.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli/args.h"
#include "cli/commands.h"
#include "core/gltf/import.h"
#include "core/gltf/save_edited.h"
#include "core/util/text.h"
#include "core/weights/bind_mesh.h"

namespace skin::cli {
namespace {

std::string bindHelp() {
  std::string methods;
  for (const auto& m : weights::autoWeightsMethods()) methods += "    " + m.id + ": " + m.description + "\n";
  return "usage: skinlab bind MODEL --mesh NODE [--skin N] --method " + weights::autoWeightsMethodIds() +
         "\n"
         "                    [--max-influences K] [--force] -o OUT.glb|OUT.gltf\n"
         "  Binds the unskinned mesh of node NODE (an index or a node name) to skin N (default 0):\n"
         "  the node's world transform at rest is baked into its vertices (so that the bind pose is\n"
         "  what the file showed), and JOINTS_0/WEIGHTS_0 come from one of:\n" +
         methods +
         "  Keeps the K largest influences (default 4). A mesh other nodes draw too is copied for\n"
         "  this node. Progress goes to stderr; OUT is replaced only with --force, MODEL never.\n";
}

}  // namespace

int runBind(int argc, char** argv) {
  const std::string helpText = bindHelp();
  const char* help = helpText.c_str();
  if (wantsHelp(argc, argv)) return std::cout << help, 0;
  std::string error;
  auto args = parseArgs(argc, argv, 2,
                        {{"--mesh", true, "NODE"},
                         {"--skin", true, "N"},
                         {"--method", true, weights::autoWeightsMethodIds()},
                         {"--max-influences", true, "K"},
                         {"--force", false, ""},
                         {"--output", true, "OUT"}},
                        error);
  if (!args) return usageError("bind", error, help);
  if (args->positional.size() != 1) return usageError("bind", "expected one MODEL (.gltf or .glb)", help);
  if (!args->has("--mesh")) return usageError("bind", "missing --mesh NODE (a node index or name)", help);
  if (!args->has("--output")) return usageError("bind", "missing -o OUT.glb", help);
  weights::BindRequest request;
  request.method = args->get("--method").value_or("");
  if (!weights::findAutoWeightsMethod(request.method))
    return usageError("bind", "--method '" + request.method + "': expected " + weights::autoWeightsMethodIds(", "), help);
  if (auto v = args->get("--skin"); v && !parseIndex(*v, request.skin))
    return usageError("bind", "--skin '" + *v + "': expected a skin index", help);
  if (auto v = args->get("--max-influences"); v && (!parseIndex(*v, request.maxInfluences) || request.maxInfluences < 1 ||
                                                     request.maxInfluences > 8))
    return usageError("bind", "--max-influences '" + *v + "': expected 1 to 8", help);
  const std::string in = args->positional[0], out = *args->get("--output");
  const auto ext = std::filesystem::path(out).extension();
  if (ext != ".glb" && ext != ".gltf") return usageError("bind", "-o '" + out + "': expected a .glb or .gltf name", help);
  if (!outputAllowed(in, out, args->has("--force"))) return 1;

  Warnings warnings;
  auto model = importGltf(in, warnings);
  printWarningLines(warnings.items);
  if (!model) return std::cerr << "error: " << model.error().message << "\n", 1;
  const std::string file = std::filesystem::path(in).filename().string();
  const std::string key = *args->get("--mesh");
  request.node = weights::findNodeByKey(*model, key);
  if (request.node < 0)
    return std::cerr << "error: " << file << ": no node '" << key << "' (give an index below " << model->nodes.size()
                     << " or a node's name)\n",
           1;
  bool reported = false;
  auto progress = [&](float share) {
    std::fprintf(stderr, "\r%s: binding nodes[%d] %3.0f%%", request.method.c_str(), request.node, 100.0f * share);
    reported = true;
    return true;
  };
  auto binding = weights::computeBinding(*model, request, progress, file);
  if (reported) std::fprintf(stderr, "\n");
  if (!binding) return std::cerr << "error: " << binding.error().message << "\n", 1;
  for (const auto& note : binding->notes) std::cerr << "note: " << file << ": nodes[" << request.node << "]: " << note << "\n";
  weights::applyBinding(*model, *binding);
  if (Status s = saveEdited(in, *model, out); !s) return std::cerr << "error: " << s.error().message << "\n", 1;
  size_t vertices = 0;
  for (const auto& p : binding->bound.primitives) vertices += p.vertexCount();
  std::cout << out << ": nodes[" << request.node << "] '" << model->nodes[request.node].name << "' bound to skin "
            << request.skin << " (" << model->skins[request.skin].joints.size() << " joints) with " << request.method
            << " weights for " << vertices << " vertices\n";
  return 0;
}

}  // namespace skin::cli
