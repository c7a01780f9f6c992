// How automatic weights compare with the authored weights of every shared model: a table, too
// heavy for a Debug build under the sanitizers (BrainStem alone has 34k vertices), so this
// executable links an optimized, unsanitized build of the core (see CMakeLists.txt here).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "../core/weights_agreement.h"

namespace skin {
namespace {

namespace fs = std::filesystem;

// Strip the authored weights, compute new ones, compare: the share of vertices whose dominant
// joint agrees and the mean L1 distance between the weight vectors. Printed for the record;
// the bar is only that every vertex of every model gets valid weights.
TEST(Agreement, WithTheAuthoredWeightsOfEverySharedModel) {
  std::vector<std::string> models;
  std::error_code ec;
  for (const char* folder : {"assets", "real-world"})
    for (const auto& e : fs::recursive_directory_iterator(fs::path(SKINLAB_SHARED_DIR) / folder, ec))
      if (e.path().extension() == ".glb" || e.path().extension() == ".gltf" || e.path().extension() == ".vrm")
        models.push_back(e.path().string());
  std::sort(models.begin(), models.end());
  ASSERT_GE(models.size(), 12u);
  for (const auto& path : models) {
    test::compareWithAuthoredWeights(path);
    if (HasFatalFailure()) return;
  }
}

}  // namespace
}  // namespace skin
