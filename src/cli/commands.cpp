#include "cli/commands.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli/args.h"
#include "cli/method_options.h"
#include "core/anim/sample.h"
#include "core/gltf/export.h"
#include "core/gltf/file_types.h"
#include "core/gltf/import.h"
#include "core/mesh/obj_writer.h"
#include "core/model_info.h"
#include "core/rig/generate.h"
#include "core/rig/large_rig.h"
#include "core/skinning/skin_model.h"
#include "core/weights/methods.h"
#include "core/util/text.h"

namespace skin::cli {
namespace {

const char* kInfoHelp =
    "usage: skinlab info MODEL\n"
    "  Prints scenes, nodes, meshes and primitives (vertex and triangle counts), skins (joint\n"
    "  counts, maximum influences per vertex), animations (names, channels, durations) and the\n"
    "  warnings the importer raised. Exit 0 on success, 1 when the model cannot be loaded.\n";

std::string methodList() {
  std::string s;
  for (Method m : skinningMethods()) s += "                  " + m.id() + ": " + m->longName + "\n";
  return s;
}

std::string bakeHelp() {
  return "usage: skinlab bake MODEL [--method " + methodIds() + "] [--animation INDEX|NAME] [--time SECONDS]\n"
    "                   [--reference] [--threads N] [--METHOD-PARAMETER X...] -o OUT.obj\n"
    "  Writes the skinned mesh in world space as Wavefront OBJ: one 'o node<N>_prim<P>' per\n"
    "  skinned (node, primitive) of the default scene, ascending; 'v' per vertex in accessor\n"
    "  order (9 significant digits), 'vn' unit normals where the primitive has normals, 'f'\n"
    "  triangles with 1-based indices over all 'v' lines.\n"
    "  --method      the skinning method (default lbs):\n" + methodList() +
    "  --animation   animation index or name; without it the pose is the rest pose\n"
    "  --time        seconds on the animation's timeline (default: its start); clamps to its keys\n"
    "  --reference   use the reference kernels instead of the fast ones\n"
    "  --threads     worker threads for the fast kernels (default 1, 0 = all cores)\n" +
    methodParameterHelp();
}

const char* kMakeRigsHelp =
    "usage: skinlab make-rigs [--output-dir DIR] [--large N]\n"
    "  Writes the project's own rigs into DIR (default: assets): candy_wrapper.glb (two-joint\n"
    "  cylinder; animation 0 'twist' 0-180 degrees, 1 'bend' 0-150 degrees),\n"
    "  eight_influences.glb (8 influences per vertex over JOINTS_0 and JOINTS_1) and\n"
    "  gloved_arm.glb (the cylinder as two primitives of one mesh, a sleeve and a glove, seamed at x = 1.25).\n"
    "  --large N   instead, only large_rig_N.glb: a standing figure of about N vertices (N from\n"
    "              2000 to 20000000) with a 50-joint skeleton, 4 smooth influences per vertex and a\n"
    "              'walk' clip, for measuring how costs grow with the mesh (not committed).\n";


}  // namespace

int findAnimation(const Model& m, const std::string& key, std::string& error) {
  int index = -1;
  if (parseIndex(key, index)) {
    if (index < static_cast<int>(m.animations.size())) return index;
    error = "--animation " + key + ": the model has " + std::to_string(m.animations.size()) + " animations";
    return -1;
  }
  for (size_t i = 0; i < m.animations.size(); ++i)
    if (m.animations[i].name == key) return static_cast<int>(i);
  error = "--animation '" + key + "': no animation of that name; the model has:";
  for (size_t i = 0; i < m.animations.size(); ++i)
    error += " " + std::to_string(i) + (m.animations[i].name.empty() ? "" : " '" + m.animations[i].name + "'");
  if (m.animations.empty()) error += " none";
  return -1;
}


const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
      {"view", [](int argc, char** argv) { return runView(argc, argv, 2); },
       "  view [MODEL]               the viewer (see view --help)\n"},
      {"info", runInfo, "  info MODEL                 what the model holds, and the importer's warnings\n"},
      {"bake", runBake,
       "  bake MODEL -o OUT.obj      the skinned mesh at a pose, as OBJ (see bake --help)\n"
       "                             --method " + methodIds() + "\n"},
      {"render", runRender,
       "  render MODEL -o OUT.png    a GPU-skinned picture, headless (see render --help)\n"
       "                             --method one of those, or several: " + methodIds(",") + "\n"},
      {"weights", runWeights, "  weights MODEL -o OUT.glb   smooth, normalize, prune, limit weights (see weights --help)\n"},
      {"autoweights", runAutoweights,
       "  autoweights MODEL -o OUT.glb  weights from the skeleton (see autoweights --help)\n"
       "                             --method " + weights::autoWeightsMethodIds() + "\n"},
      {"bind", runBind, "  bind MODEL --mesh NODE -o OUT.glb  give an unskinned mesh a skin (see bind --help)\n"},
      {"sweep", runSweep,
       "  sweep MODEL -o OUT.csv     turn a joint through a range, measure every method (see sweep --help)\n"
       "                             [--plot OUT.png] the volume, section and bulge charts\n"},
      {"retarget", runRetarget,
       "  retarget RIG MOTION.bvh -o OUT.glb  motion capture onto a rig, as a new clip (see retarget --help)\n"},
      {"make-rigs", runMakeRigs, "  make-rigs [--output-dir D] write the project's own test rigs ([--large N]: a figure of N vertices)\n"},
  };
  return table;
}

const Command* findCommand(const std::string& name) {
  for (const Command& c : commands())
    if (name == c.name) return &c;
  return nullptr;
}

void printUsage() {
  std::cout << "skinlab: skinning methods side by side on rigged glTF 2.0 models\n\n"
               "usage: skinlab [MODEL] [--script FILE]   the viewer (the candy-wrapper rig without MODEL)\n"
               "       skinlab COMMAND [ARGS]           (skinlab COMMAND --help for details)\n";
  for (const Command& c : commands()) std::cout << c.usage;
}

int runInfo(int argc, char** argv) {
  if (wantsHelp(argc, argv)) return std::cout << kInfoHelp, 0;
  std::string error;
  auto args = parseArgs(argc, argv, 2, {}, error);
  if (!args) return usageError("info", error, kInfoHelp);
  if (args->positional.size() != 1) return usageError("info", "expected one MODEL (" + modelFileList() + ")", kInfoHelp);
  Warnings warnings;
  auto model = importGltf(args->positional[0], warnings);
  if (!model) {
    printWarningLines(warnings.items);
    std::cerr << "error: " << model.error().message << "\n";
    return 1;
  }
  std::cout << describeModel(*model, warnings);
  return 0;
}

int runBake(int argc, char** argv) {
  const std::string help = bakeHelp();
  const char* kBakeHelp = help.c_str();
  if (wantsHelp(argc, argv)) return std::cout << kBakeHelp, 0;
  std::string error;
  std::vector<OptionSpec> options = {{"--method", true, methodIds()},  {"--animation", true, "INDEX|NAME"},
                                     {"--time", true, "SECONDS"},     {"--output", true, "OUT.obj"},
                                     {"--reference", false, ""},      {"--threads", true, "N"}};
  for (auto& o : methodParameterOptions()) options.push_back(o);
  auto args = parseArgs(argc, argv, 2, options, error);
  if (!args) return usageError("bake", error, kBakeHelp);
  if (args->positional.size() != 1) return usageError("bake", "expected one MODEL (" + modelFileList() + ")", kBakeHelp);
  if (!args->has("--output")) return usageError("bake", "missing -o OUT.obj", kBakeHelp);
  DeformOptions opt;
  const std::string method = args->get("--method").value_or(Method::Lbs.id());
  if (auto m = findMethod(method)) opt.method = *m;
  else return usageError("bake", "--method '" + method + "': expected " + methodChoices(), kBakeHelp);
  if (!readMethodParameters(*args, opt.settings, error)) return usageError("bake", error, kBakeHelp);
  if (args->has("--reference")) opt.kernel = Kernel::Reference;
  if (auto t = args->get("--threads")) {
    if (!parseIndex(*t, opt.threads) || opt.threads > 256)
      return usageError("bake", "--threads '" + *t + "': expected a whole number from 0 to 256", kBakeHelp);
  }
  double time = 0;
  bool hasTime = false;
  if (auto t = args->get("--time")) {
    char* end = nullptr;
    time = std::strtod(t->c_str(), &end);
    if (t->empty() || *end || !std::isfinite(time))
      return usageError("bake", "--time '" + *t + "': expected a number of seconds", kBakeHelp);
    if (!args->has("--animation")) return usageError("bake", "--time needs --animation", kBakeHelp);
    hasTime = true;
  }
  Warnings warnings;
  auto model = importGltf(args->positional[0], warnings);
  printWarningLines(warnings.items);
  if (!model) return std::cerr << "error: " << model.error().message << "\n", 1;
  Pose pose = restPose(*model);
  if (auto a = args->get("--animation")) {
    int index = findAnimation(*model, *a, error);
    if (index < 0) return usageError("bake", error, kBakeHelp);
    const Animation& anim = model->animations[index];
    applyAnimation(*model, anim, hasTime ? static_cast<float>(time) : anim.start, pose);
  }
  auto draws = skinnedDraws(*model);
  if (draws.empty()) std::cerr << "warning: " << fileNameOf(model->path) << ": the default scene has no skinned mesh\n";
  auto deformed = deformDraws(*model, draws, pose, opt);
  std::string out = *args->get("--output");
  Status s = writeFileAtomic(out, formatObj(*model, draws, deformed));
  if (!s) return std::cerr << "error: " << s.error().message << "\n", 1;
  size_t verts = 0;
  for (const auto& d : deformed) verts += d.positions.size();
  std::cout << "wrote " << out << ": " << draws.size() << " skinned primitive" << (draws.size() == 1 ? "" : "s") << ", "
            << verts << " vertices (" << opt.method.id();
  if (const std::string p = describeMethodParameters(opt.settings, opt.method); !p.empty()) std::cout << "; " << p;
  std::cout << ")\n";
  return 0;
}

int runMakeRigs(int argc, char** argv) {
  if (wantsHelp(argc, argv)) return std::cout << kMakeRigsHelp, 0;
  std::string error;
  auto args = parseArgs(argc, argv, 2, {{"--output-dir", true, "DIR"}, {"--large", true, "N"}}, error);
  if (!args) return usageError("make-rigs", error, kMakeRigsHelp);
  if (!args->positional.empty()) return usageError("make-rigs", "takes no positional arguments", kMakeRigsHelp);
  int large = 0;
  if (auto n = args->get("--large")) {
    if (!parseIndex(*n, large) || large < static_cast<int>(LargeRigShape::kMinVertices) || large > 20000000)
      return usageError("make-rigs", "--large '" + *n + "': expected a vertex count from 2000 to 20000000", kMakeRigsHelp);
  }
  std::string dir = args->get("--output-dir").value_or("assets");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  std::vector<std::pair<std::string, Model>> rigs;
  if (large) {
    rigs.emplace_back("large_rig_" + std::to_string(large) + ".glb", makeLargeRig(static_cast<size_t>(large)));
  } else {
    rigs.emplace_back("candy_wrapper.glb", makeCandyWrapperRig());
    rigs.emplace_back("eight_influences.glb", makeEightInfluenceRig());
    rigs.emplace_back("gloved_arm.glb", makeGlovedArmRig());
  }
  for (const auto& [name, model] : rigs) {
    std::string path = dir + "/" + name;
    Status s = exportGltf(model, path);
    if (!s) return std::cerr << "error: " << s.error().message << "\n", 1;
    std::cout << "wrote " << path << "\n";
  }
  return 0;
}

}  // namespace skin::cli
