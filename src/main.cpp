// skinlab: parse the command and hand over; everything else lives in the layers below.
#include <iostream>
#include <string>

#include "cli/commands.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    skin::cli::printUsage();
    return 0;
  }
  const std::string command = argv[1];
  if (command == "info") return skin::cli::runInfo(argc, argv);
  if (command == "bake") return skin::cli::runBake(argc, argv);
  if (command == "make-rigs") return skin::cli::runMakeRigs(argc, argv);
  if (command == "render") return skin::cli::runRender(argc, argv);
  if (command == "--help" || command == "-h" || command == "help") {
    skin::cli::printUsage();
    return 0;
  }
  std::cerr << "skinlab: unknown command '" << command << "'\n";
  skin::cli::printUsage();
  return 2;
}
