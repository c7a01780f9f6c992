// `skinlab [view] [MODEL] [--script FILE] [--size WxH] [--report-frame-times]`: the viewer.
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "app/actions.h"
#include "app/viewer.h"
#include "cli/args.h"
#include "cli/commands.h"

namespace skin::cli {

static const char* kViewHelp =
    "usage: skinlab [view] [MODEL] [--script FILE] [--size WxH] [--ui-scale S] [--report-frame-times]\n"
    "                     [--measure-idle SECONDS]\n"
    "  Opens the viewer: MODEL (.gltf, .glb or .vrm), or the built-in candy-wrapper rig.\n"
    "  --script FILE          run a script of input events and commands, then quit\n"
    "                         (exit 1 when an expectation fails; see src/app/script.h)\n"
    "  --size WxH             window size (default: the last one used)\n"
    "  --ui-scale S           UI scale, 1 to 4 (default: the monitor's content scale)\n"
    "  --report-frame-times   print frame-time figures at exit (mean, median, 95th percentile,\n"
    "                         longest: the time each frame's work took, swap included)\n"
    "  --measure-idle SECONDS once start-up settles, stay idle SECONDS, print the CPU the\n"
    "                         process used meanwhile (\"idle cpu: X% of one core over S s\"), quit\n";

namespace {
// The script commands and states, from the viewer's action and query tables.
void printScriptReference() {
  std::cout << "\nScript commands (`command NAME ARG`; the same actions the menus and shortcuts call):\n";
  for (const auto& a : app::actions()) {
    const std::string head = a.name + (a.argument.empty() ? "" : " " + a.argument);
    std::printf("  %-38s %s\n", head.c_str(), a.help.c_str());
  }
  std::cout << "\nStates for `expect NAME VALUE` and `waitfor NAME VALUE FRAMES`:\n";
  for (const auto& q : app::queries()) std::printf("  %-24s %s\n", q.name.c_str(), q.help.c_str());
}
}  // namespace

int runView(int argc, char** argv, int first) {
  for (int i = first; i < argc; ++i)
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
      std::cout << kViewHelp;
      printScriptReference();
      return 0;
    }
  std::string error;
  auto args = parseArgs(argc, argv, first,
                        {{"--script", true, "FILE"}, {"--size", true, "WxH"}, {"--ui-scale", true, "S"},
                         {"--report-frame-times", false, ""}, {"--measure-idle", true, "SECONDS"}},
                        error);
  if (!args) {
    std::cerr << "skinlab: " << error << "\n" << kViewHelp;
    return 2;
  }
  if (args->positional.size() > 1) {
    std::cerr << "skinlab: expected at most one MODEL\n" << kViewHelp;
    return 2;
  }
  app::ViewerOptions o;
  if (!args->positional.empty()) o.model = args->positional[0];
  o.script = args->get("--script").value_or("");
  o.reportFrameTimes = args->has("--report-frame-times");
  if (auto size = args->get("--size")) {
    if (std::sscanf(size->c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width < 200 || o.height < 150 ||
        o.width > 16384 || o.height > 16384) {
      std::cerr << "skinlab: --size needs WxH, at least 200x150\n";
      return 2;
    }
  }
  if (auto scale = args->get("--ui-scale")) {
    char* end = nullptr;
    o.uiScale = std::strtof(scale->c_str(), &end);
    if (scale->empty() || *end != 0 || !(o.uiScale >= 1.0f && o.uiScale <= 4.0f)) {
      std::cerr << "skinlab: --ui-scale needs a number from 1 to 4\n";
      return 2;
    }
  }
  if (auto idle = args->get("--measure-idle")) {
    char* end = nullptr;
    o.measureIdle = std::strtod(idle->c_str(), &end);
    if (idle->empty() || *end != 0 || !(o.measureIdle > 0 && o.measureIdle <= 3600)) {
      std::cerr << "skinlab: --measure-idle needs seconds, more than 0 and at most 3600\n";
      return 2;
    }
  }
  return app::runViewer(o);
}

}  // namespace skin::cli
