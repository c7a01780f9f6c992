#include "cli/args.h"

#include <cctype>
#include <filesystem>
#include <iostream>

namespace skin::cli {

std::optional<ParsedArgs> parseArgs(int argc, char** argv, int first, const std::vector<OptionSpec>& specs,
                                    std::string& error) {
  ParsedArgs out;
  for (int i = first; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "-o") a = "--output";
    if (a.size() > 1 && a[0] == '-' && !(a.size() > 1 && (std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.'))) {
      std::string value;
      bool inlineValue = false;
      if (auto eq = a.find('='); eq != std::string::npos) {
        value = a.substr(eq + 1);
        a = a.substr(0, eq);
        inlineValue = true;
      }
      const OptionSpec* spec = nullptr;
      for (const auto& s : specs)
        if (s.name == a) spec = &s;
      if (!spec) {
        error = "unknown option '" + a + "'; expected one of:";
        for (const auto& s : specs) error += " " + s.name;
        return std::nullopt;
      }
      if (spec->takesValue && !inlineValue) {
        if (i + 1 >= argc) {
          error = "option " + a + " expects a value (" + spec->help + ")";
          return std::nullopt;
        }
        value = argv[++i];
      } else if (!spec->takesValue && inlineValue) {
        error = "option " + a + " takes no value";
        return std::nullopt;
      }
      if (out.values.count(a)) {
        error = "option " + a + " given twice";
        return std::nullopt;
      }
      out.values[a] = value;
    } else {
      out.positional.push_back(a);
    }
  }
  return out;
}

bool wantsHelp(int argc, char** argv) {
  for (int i = 2; i < argc; ++i)
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") return true;
  return false;
}

int usageError(const std::string& command, const std::string& message, const char* help) {
  std::cerr << "skinlab " << command << ": " << message << "\n" << help;
  return 2;
}

bool outputAllowed(const std::string& in, const std::string& out, bool force) {
  std::error_code ec;
  if (std::filesystem::equivalent(in, out, ec)) {
    std::cerr << "error: " << out << ": that is the model itself; write a new file (the viewer's Save replaces it)\n";
    return false;
  }
  if (std::filesystem::exists(out, ec) && !force) {
    std::cerr << "error: " << out << ": the file exists; add --force to replace it\n";
    return false;
  }
  return true;
}

void printWarningLines(const std::vector<std::string>& lines) {
  for (const auto& line : lines) std::cerr << "warning: " << line << "\n";
}

}  // namespace skin::cli
