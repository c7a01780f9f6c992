// `skinlab retarget`: motion capture (BVH) or another rig's clip onto a glTF rig, saved as a new
// animation of the rig (the rig's file written again with the clip appended, everything else kept).
#include <cmath>
#include <iostream>

#include "cli/args.h"
#include "cli/commands.h"
#include "core/gltf/file_types.h"
#include "core/gltf/import.h"
#include "core/gltf/save_edited.h"
#include "core/motion/bvh_model.h"
#include "core/motion/joint_map.h"
#include "core/motion/retarget.h"
#include "core/util/text.h"

namespace skin::cli {
namespace {

const char* kRetargetHelp =
    "usage: skinlab retarget RIG MOTION [--map MAP.json] [--skin N] [--scale auto|S] [--fps F] [--report]\n"
    "                       [--save-map MAP.json] [--motion-scale M] [--animation INDEX|NAME] -o OUT.glb [--force]\n"
    "  Retargets MOTION (a .bvh capture, or a glTF model's animation) onto RIG and writes RIG again\n"
    "  as OUT with the result appended as a new animation named after the motion.\n"
    "  Joints are mapped automatically through the humanoid bones both skeletons have (names of\n"
    "  the Mixamo, CMU/3ds Max/MotionBuilder, Blender .L/.R, _l/_r and Ready Player Me conventions,\n"
    "  resolved by the chains from the hips; a VRM's own humanoid bones).\n"
    "  --map          a joint map file (JSON) whose entries replace the automatic ones they name\n"
    "  --save-map     write the map used (automatic plus --map) as JSON\n"
    "  --skin         drive only that skin's joints (default: every skin's)\n"
    "  --scale        root motion: target units per source unit (default auto: leg length ratio)\n"
    "  --fps          keys per second of the new clip (default: the motion's frame rate)\n"
    "  --report       per mapped joint, the mean and largest angle between the source's and the\n"
    "                 target's bone direction; ends with the lines\n"
    "                   limb direction error: mean M deg, max X deg\n"
    "                   foot skating: S leg lengths per second\n"
    "  --motion-scale a BVH's metres per file unit (default: guessed from the skeleton's height)\n"
    "  --animation    a glTF MOTION's animation, index or name (default 0)\n"
    "  --force        replace existing output files\n";

int usage(const std::string& m) { return usageError("retarget", m, kRetargetHelp); }

bool parsePositive(const std::string& text, double& out) {
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return !text.empty() && !*end && std::isfinite(out) && out > 0;
}

bool isBvh(const std::string& path) {
  const std::string name = fileNameOf(path);
  if (name.size() < 4) return false;
  std::string ext = name.substr(name.size() - 4);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".bvh";
}

}  // namespace

int runRetarget(int argc, char** argv) {
  if (wantsHelp(argc, argv)) return std::cout << kRetargetHelp, 0;
  std::string error;
  const std::vector<OptionSpec> options = {
      {"--map", true, "MAP.json"},    {"--skin", true, "N"},          {"--scale", true, "auto|S"},
      {"--fps", true, "F"},           {"--report", false, ""},        {"--save-map", true, "MAP.json"},
      {"--motion-scale", true, "M"},  {"--animation", true, "INDEX|NAME"}, {"--output", true, "OUT.glb"},
      {"--force", false, ""}};
  auto args = parseArgs(argc, argv, 2, options, error);
  if (!args) return usage(error);
  if (args->positional.size() != 2) return usage("expected RIG (" + modelFileList() + ") and MOTION (.bvh or a model)");
  if (!args->has("--output")) return usage("missing -o OUT.glb");
  RetargetOptions opt;
  if (auto s = args->get("--skin"); s && !parseIndex(*s, opt.skin)) return usage("--skin '" + *s + "': expected a skin index");
  if (auto s = args->get("--scale"); s && *s != "auto" && !parsePositive(*s, opt.scale))
    return usage("--scale '" + *s + "': expected auto or a positive number");
  if (auto s = args->get("--fps"); s && (!parsePositive(*s, opt.fps) || opt.fps > 1000))
    return usage("--fps '" + *s + "': expected a number of keys per second above 0, at most 1000");
  double motionScale = 0;
  if (auto s = args->get("--motion-scale"); s && !parsePositive(*s, motionScale))
    return usage("--motion-scale '" + *s + "': expected metres per file unit (a positive number)");
  const std::string rigPath = args->positional[0], motionPath = args->positional[1], out = *args->get("--output");
  const std::string saveMap = args->get("--save-map").value_or("");
  if (args->has("--animation") && isBvh(motionPath)) return usage("--animation is for a glTF MOTION (a BVH holds one)");
  const bool force = args->has("--force");
  if (!outputAllowed(rigPath, out, force) || !outputAllowed(motionPath, out, force)) return 1;
  if (!saveMap.empty() && (saveMap == out || !outputAllowed(rigPath, saveMap, force))) {
    if (saveMap == out) return usage("--save-map and -o name the same file");
    return 1;
  }

  Warnings warnings;
  auto rig = importGltf(rigPath, warnings);
  printWarningLines(warnings.items);
  if (!rig) return std::cerr << "error: " << rig.error().message << "\n", 1;
  warnings = {};
  Model source;
  Animation motion;
  if (isBvh(motionPath)) {
    auto bvh = importBvh(motionPath, motionScale, warnings);
    printWarningLines(warnings.items);
    if (!bvh) return std::cerr << "error: " << bvh.error().message << "\n", 1;
    if (bvh->model.animations.empty())
      return std::cerr << "error: " << fileNameOf(motionPath) << ": the file has no frames to retarget\n", 1;
    source = std::move(bvh->model);
  } else {
    auto m = importGltf(motionPath, warnings);
    printWarningLines(warnings.items);
    if (!m) return std::cerr << "error: " << m.error().message << "\n", 1;
    if (m->animations.empty()) return std::cerr << "error: " << fileNameOf(motionPath) << ": the model has no animation\n", 1;
    source = std::move(*m);
  }
  int clip = 0;
  if (auto a = args->get("--animation")) {
    clip = findAnimation(source, *a, error);
    if (clip < 0) return usage(error);
  }
  motion = source.animations[clip];

  JointMap map = autoMap(source, *rig, opt.skin);
  if (auto m = args->get("--map")) {
    auto file = readJointMap(*m);
    if (!file) return std::cerr << "error: " << file.error().message << "\n", 1;
    map = overrideJointMap(map, *file);
    if (Status v = validateJointMap(map, source, *rig, fileNameOf(*m)); !v)
      return std::cerr << "error: " << v.error().message << "\n", 1;
  }
  auto result = retarget(source, motion, *rig, map, opt);
  if (!result) return std::cerr << "error: " << result.error().message << "\n", 1;
  for (const std::string& n : result->notes) std::cerr << "note: " << n << "\n";
  if (!saveMap.empty())
    if (Status s = writeJointMap(map, saveMap); !s) return std::cerr << "error: " << s.error().message << "\n", 1;

  Model edited = std::move(*rig);
  edited.animations.push_back(result->clip);
  if (Status s = saveEdited(rigPath, edited, out); !s) return std::cerr << "error: " << s.error().message << "\n", 1;
  std::cout << "wrote " << out << ": animation " << edited.animations.size() - 1 << " '" << result->clip.name << "', "
            << result->report.frames << " frames at " << formatG9(result->report.fps) << " fps, " << map.entries.size()
            << " joints mapped\n";
  if (!saveMap.empty()) std::cout << "wrote " << saveMap << ": the joint map\n";
  if (args->has("--report")) std::cout << formatReport(result->report);
  return 0;
}

}  // namespace skin::cli
