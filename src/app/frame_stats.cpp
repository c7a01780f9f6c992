#include "app/frame_stats.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>

namespace skin::app {

double processCpuSeconds() {
  std::ifstream in("/proc/self/stat");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto close = text.rfind(')');  // the command name may hold spaces and parentheses
  if (close == std::string::npos) return -1;
  std::istringstream fields(text.substr(close + 1));
  std::string skip;
  for (int field = 3; field < 14; ++field) fields >> skip;  // state ... cmajflt
  unsigned long long utime = 0, stime = 0;
  if (!(fields >> utime >> stime)) return -1;
  return static_cast<double>(utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

namespace {

struct Spread {
  size_t count = 0;
  double mean = 0, median = 0, p95 = 0, longest = 0;
};

// The first 5 left out (start-up: shader compiles, uploads).
Spread spreadOf(const std::vector<double>& seconds) {
  Spread s;
  if (seconds.size() <= 10) return s;
  std::vector<double> t(seconds.begin() + 5, seconds.end());
  std::sort(t.begin(), t.end());
  double sum = 0;
  for (double x : t) sum += x;
  s.count = t.size();
  s.mean = 1000 * sum / t.size();
  s.median = 1000 * t[t.size() / 2];
  s.p95 = 1000 * t[t.size() * 95 / 100];
  s.longest = 1000 * t.back();
  return s;
}

}  // namespace

std::string frameTimeSummary(const std::vector<double>& seconds, const std::vector<double>& withoutDrawing) {
  const Spread all = spreadOf(seconds);
  if (all.count == 0) return "";
  // The longest frame: how long the UI was unresponsive at worst (issue 14: at most 50 ms).
  char line[384];
  int n = std::snprintf(line, sizeof line,
                        "viewer: %zu frames, mean %.2f ms, median %.2f ms, 95th percentile %.2f ms, longest %.2f ms", all.count,
                        all.mean, all.median, all.p95, all.longest);
  if (const Spread ui = spreadOf(withoutDrawing); ui.count == all.count && n > 0 && n < static_cast<int>(sizeof line))
    std::snprintf(line + n, sizeof line - n, "; without drawing: median %.2f ms, 95th percentile %.2f ms, longest %.2f ms",
                  ui.median, ui.p95, ui.longest);
  return line;
}

}  // namespace skin::app
