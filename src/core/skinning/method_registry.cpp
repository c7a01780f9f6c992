#include "core/skinning/method.h"

#include <algorithm>
#include <cassert>

namespace skin {

const DqsPalette& JointFrame::dqs() const {
  if (!dqs_) dqs_ = makeDqsPalette(matrices_);
  return *dqs_;
}

namespace {
std::vector<Method>& registry() {
  // The list of built-in methods: one line per method.
  static std::vector<Method> methods = {
      Method::Lbs,
      Method::Dqs,
  };
  return methods;
}
}  // namespace

const std::vector<Method>& skinningMethods() { return registry(); }

void registerSkinningMethod(const SkinningMethod& method) {
  assert(method.reference && !method.id.empty() && !findMethod(method.id));
  if (findMethod(method.id)) return;
  registry().push_back(Method(method));
}

std::optional<Method> findMethod(const std::string& id) {
  for (Method m : registry())
    if (m.id() == id) return m;
  return std::nullopt;
}

int methodIndex(Method m) {
  const auto& r = registry();
  return static_cast<int>(std::find(r.begin(), r.end(), m) - r.begin());
}

std::string methodIds(const std::string& separator) {
  std::string s;
  for (Method m : registry()) s += (s.empty() ? "" : separator) + m.id();
  return s;
}

std::string methodChoices() {
  const auto& r = registry();
  std::string s;
  for (size_t i = 0; i < r.size(); ++i) s += (i == 0 ? "" : i + 1 == r.size() ? " or " : ", ") + r[i].id();
  return s;
}

void runMethod(Method m, const SkinningJob& job, const JointFrame& joints, const MethodData* data, bool reference,
               int threads) {
  const auto kernel = reference || !m->fast ? m->reference : m->fast;
  kernel(job, joints, data, threads);
}

}  // namespace skin
