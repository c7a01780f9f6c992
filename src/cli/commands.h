#pragma once
// The headless commands of `skinlab`. Each returns the process exit code: 0 success,
// 1 a file or model problem (message on stderr), 2 a usage error.
namespace skin::cli {

int runInfo(int argc, char** argv);
int runBake(int argc, char** argv);
int runMakeRigs(int argc, char** argv);
int runRender(int argc, char** argv);
void printUsage();

}  // namespace skin::cli
