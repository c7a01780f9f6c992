// skinlab: parse the command and hand over; everything else lives in the layers below.
#include <iostream>
#include <string>

#include "cli/commands.h"

int main(int argc, char** argv) {
  if (argc < 2) return skin::cli::runView(argc, argv, 1);  // the viewer, with the built-in rig
  const std::string command = argv[1];
  if (const skin::cli::Command* c = skin::cli::findCommand(command)) return c->run(argc, argv);
  if (command == "--help" || command == "-h" || command == "help") {
    skin::cli::printUsage();
    return 0;
  }
  // A model file or viewer options: the viewer.
  if (command.rfind("--", 0) == 0 || command.find('.') != std::string::npos || command.find('/') != std::string::npos)
    return skin::cli::runView(argc, argv, 1);
  std::cerr << "skinlab: unknown command '" << command << "'\n";
  skin::cli::printUsage();
  return 2;
}
