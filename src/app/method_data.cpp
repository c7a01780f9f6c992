#include "app/method_data.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

namespace skin::app {

void pumpMethodData(ViewerState& s) {
  s.methodData.setDeferred(true);
  // Requests for parameter values no longer chosen (a slider moved on) are not worth making.
  auto current = [&](const MethodDataCache::Request& r) { return r.values == s.view.methodSettings.values(r.method); };
  s.methodData.keepWanted(current);
  bool outdated = s.methodJob && (s.doc.changes.since(Change::Weights, s.methodJob->serial()) ||
                                  s.doc.changes.since(Change::Model, s.methodJob->serial()));
  if (s.methodJob && !outdated)
    for (const auto& r : s.methodJob->requests()) outdated = outdated || !current(r);
  if (s.methodJob && outdated) s.methodJob->cancel();  // its copy has the old weights: restart later
  if (s.methodJob && s.methodJob->done()) {
    Releasing job(s.offThread, std::move(s.methodJob));
    if (!job->cancelled() && !outdated) {
      for (const auto& r : job->results())
        if (r.data) s.methodData.put(r.request.method, r.request.draw, r.request.values, r.data, r.vertexCount);
      s.methodDataSeconds = job->seconds();
      for (const auto& r : job->results())
        if (r.data && !r.data->summary.empty()) s.methodDataNotes[r.request.method.id()] = r.data->summary;
    }
  }
  // A stroke changes the weights every dab: the data is made once it ends.
  if (s.methodJob || s.painter->stroking() || s.methodData.wanted().empty()) return;
  s.methodJob = std::make_shared<MethodDataJob>(sharedModel(s), s.draws,
                                                s.methodData.wanted(), s.doc.changes.latest());
}

std::string methodDataStatus(const ViewerState& s, Method m) {
  if (!m->precompute) return "";
  if (s.methodJob && s.methodJob->makes(m)) {
    char text[48];
    std::snprintf(text, sizeof text, "computing %d%%", static_cast<int>(std::lround(100.0f * s.methodJob->progress())));
    return text;
  }
  // Current only when every draw has data made for the values chosen now.
  const MethodParameterValues values = s.view.methodSettings.values(m);
  bool current = s.methodData.fresh(m);
  for (size_t d = 0; d < s.draws.size() && current; ++d) current = s.methodData.find(m, d, values) != nullptr;
  if (current) return "";
  return s.painter->stroking() ? "stale: updates after the stroke" : "stale: update pending";
}

bool waitForMethodData(ViewerState& s, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (true) {
    pumpMethodData(s);
    if (!s.methodJob && s.methodData.wanted().empty()) return true;
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace skin::app
