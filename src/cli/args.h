#pragma once
// A small command-line parser: `COMMAND POSITIONAL... --option VALUE --flag -o OUT`.
// Every option is declared, so a typo is an error that says what was expected.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace skin::cli {

struct OptionSpec {
  std::string name;   // "--method"
  bool takesValue;
  std::string help;   // "lbs|dqs"
};

struct ParsedArgs {
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;  // option -> value ("" for flags)
  bool has(const std::string& o) const { return values.count(o) > 0; }
  std::optional<std::string> get(const std::string& o) const {
    auto it = values.find(o);
    if (it == values.end()) return std::nullopt;
    return it->second;
  }
};

// Parses argv[first..]; "-o" is an alias of "--output". On error returns nullopt and sets `error`.
std::optional<ParsedArgs> parseArgs(int argc, char** argv, int first, const std::vector<OptionSpec>& specs,
                                    std::string& error);

// Shared by the commands: `--help` anywhere after the command, a usage error (exit 2) with the
// command's help, warnings on stderr.
bool wantsHelp(int argc, char** argv);
int usageError(const std::string& command, const std::string& message, const char* help);
void printWarningLines(const std::vector<std::string>& lines);
// Commands that write a model: never over the input, never over a file unless `force`.
// True when OUT may be written; otherwise the reason is on stderr.
bool outputAllowed(const std::string& in, const std::string& out, bool force);

}  // namespace skin::cli
