// The file browser's listing: folders first, sorted, filtered by extension, hidden entries out,
// and an unreadable folder is an error naming it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "app/file_listing.h"

namespace skin {
namespace {

namespace fs = std::filesystem;

TEST(FileListing, FoldersFirstThenMatchingFiles) {
  const fs::path dir = fs::temp_directory_path() / ("skinlab-list-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "b_folder");
  fs::create_directories(dir / "A_folder");
  fs::create_directories(dir / ".hidden");
  for (const char* f : {"zeta.glb", "Alpha.GLTF", "notes.txt", ".secret.glb", "mid.gltf"}) std::ofstream(dir / f) << "x";
  auto listed = app::listFolder(dir.string(), {".glb", ".gltf"});
  ASSERT_TRUE(listed) << listed.error().message;
  std::vector<std::string> names;
  for (const auto& e : *listed) names.push_back(e.name + (e.isFolder ? "/" : ""));
  EXPECT_EQ(names, (std::vector<std::string>{"A_folder/", "b_folder/", "Alpha.GLTF", "mid.gltf", "zeta.glb"}));
  EXPECT_EQ(listed->back().bytes, 1u);
  auto all = app::listFolder(dir.string(), {});
  ASSERT_TRUE(all);
  EXPECT_EQ(all->size(), 6u);  // notes.txt too, hidden ones still out
  fs::remove_all(dir);
}

TEST(FileListing, MissingFolderIsAnErrorNamingIt) {
  auto listed = app::listFolder("/no/such/folder/here", {".glb"});
  ASSERT_FALSE(listed);
  EXPECT_NE(listed.error().message.find("/no/such/folder/here"), std::string::npos);
}

TEST(FileListing, Paths) {
  EXPECT_EQ(app::parentFolder("/a/b/c"), "/a/b");
  EXPECT_EQ(app::parentFolder("/a/b/"), "/a");
  EXPECT_EQ(app::parentFolder("/"), "/");
  EXPECT_EQ(app::parentFolder("models"), ".");
  EXPECT_EQ(app::joinPath("/a/b", "c.glb"), "/a/b/c.glb");
  EXPECT_EQ(app::joinPath("/a/b", ".."), "/a");
  EXPECT_EQ(app::formatBytes(834), "834 B");
  EXPECT_EQ(app::formatBytes(1536), "1.5 KB");
  EXPECT_EQ(app::formatBytes(5 * 1024 * 1024), "5.0 MB");
}

}  // namespace
}  // namespace skin
