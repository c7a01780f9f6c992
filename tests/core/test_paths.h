#pragma once
// Where the tests find the shared models, the corpus and the project's own rigs.
#include <string>

namespace skin::test {
inline std::string sharedDir() { return SKINLAB_SHARED_DIR; }
inline std::string assetsDir() { return sharedDir() + "/assets"; }
inline std::string corpusDir() { return sharedDir() + "/corpus"; }
inline std::string projectAssets() { return SKINLAB_ASSETS_DIR; }
}  // namespace skin::test
