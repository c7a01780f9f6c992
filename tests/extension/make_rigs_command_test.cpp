// `skinlab make-rigs --large N` in-process: writes large_rig_N.glb into the output folder, a file
// that loads without warnings with about N vertices; a bad N is a usage error that writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <sstream>

#include <unistd.h>

#include "cli/commands.h"
#include "common/cli_run.h"
#include "core/gltf/import.h"

namespace skin {
namespace {

namespace fs = std::filesystem;

struct Captured {
  int code;
  std::string out, err;
};

Captured run(std::vector<std::string> args) {
  std::stringstream out, err;
  auto* oldOut = std::cout.rdbuf(out.rdbuf());
  auto* oldErr = std::cerr.rdbuf(err.rdbuf());
  const int code = test::runCli(std::move(args), cli::runMakeRigs);
  std::cout.rdbuf(oldOut);
  std::cerr.rdbuf(oldErr);
  return {code, out.str(), err.str()};
}

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("skinlab_make_rigs_" + std::to_string(getpid()));
  ~TempDir() { fs::remove_all(path); }
};

TEST(MakeRigsCommand, LargeWritesTheFigure) {
  TempDir dir;
  auto r = run({"skinlab", "make-rigs", "--large", "5000", "--output-dir", dir.path.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const fs::path file = dir.path / "large_rig_5000.glb";
  EXPECT_NE(r.out.find(file.string()), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir.path / "candy_wrapper.glb")) << "--large writes only the large rig";
  Warnings w;
  auto m = importGltf(file.string(), w);
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_TRUE(w.empty()) << w.items[0];
  ASSERT_EQ(m->meshes.size(), 1u);
  EXPECT_NEAR(m->meshes[0].primitives[0].vertexCount() / 5000.0, 1.0, 0.05);
  EXPECT_EQ(m->skins[0].joints.size(), 50u);
}

TEST(MakeRigsCommand, BadLargeCountIsAUsageError) {
  TempDir dir;
  for (const char* n : {"abc", "-5", "10", "999999999"}) {
    auto r = run({"skinlab", "make-rigs", "--large", n, "--output-dir", dir.path.string()});
    EXPECT_EQ(r.code, 2) << n;
    EXPECT_NE(r.err.find("--large"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir.path));
}

}  // namespace
}  // namespace skin
