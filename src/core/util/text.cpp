#include "core/util/text.h"

#include <charconv>
#include <cstdio>

namespace skin {
std::string formatG9(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  // "-0" is legal but noisy in diffs; OBJ readers treat both the same.
  if (buf[0] == '-' && buf[1] == '0' && buf[2] == 0) return "0";
  return buf;
}
std::string fileNameOf(std::string_view path) {
  auto p = path.find_last_of('/');
  return std::string(p == std::string_view::npos ? path : path.substr(p + 1));
}
bool parseIndex(std::string_view s, int& out) {
  if (s.empty()) return false;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size() && out >= 0;
}
}  // namespace skin
