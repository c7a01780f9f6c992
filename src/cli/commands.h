#pragma once
// The headless commands of `skinlab`. Each returns the process exit code: 0 success,
// 1 a file or model problem (message on stderr), 2 a usage error.
#include <string>
#include <vector>

#include "core/model.h"

namespace skin::cli {

// An animation by index or exact name; -1 with `error` saying what the model has.
int findAnimation(const Model& model, const std::string& key, std::string& error);


int runInfo(int argc, char** argv);
int runBake(int argc, char** argv);
int runMakeRigs(int argc, char** argv);
int runRender(int argc, char** argv);
int runWeights(int argc, char** argv);
int runAutoweights(int argc, char** argv);
int runBind(int argc, char** argv);
int runSweep(int argc, char** argv);
int runRetarget(int argc, char** argv);
// The viewer, with arguments from argv[first].
int runView(int argc, char** argv, int first);
void printUsage();

// The table `skinlab COMMAND` dispatches through: a new command is one entry here (and its
// run function in its own file). `usage` is its lines in `skinlab --help`, each ending in \n.
struct Command {
  const char* name;
  int (*run)(int argc, char** argv);
  std::string usage;
};
const std::vector<Command>& commands();
const Command* findCommand(const std::string& name);

}  // namespace skin::cli
