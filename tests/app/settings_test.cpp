// The viewer's settings: recent files in order, round trip, damaged files fall back to defaults.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "app/settings.h"

namespace skin {
namespace {

namespace fs = std::filesystem;

TEST(Settings, RecentFilesMoveToTheFrontAndAreCapped) {
  app::Settings s;
  for (int i = 0; i < 12; ++i) s.addRecent("m" + std::to_string(i) + ".glb");
  s.addRecent("m5.glb");
  ASSERT_EQ(s.recentFiles.size(), app::Settings::kMaxRecent);
  EXPECT_EQ(s.recentFiles[0], "m5.glb");
  EXPECT_EQ(s.recentFiles[1], "m11.glb");
  EXPECT_EQ(std::count(s.recentFiles.begin(), s.recentFiles.end(), "m5.glb"), 1);
}

TEST(Settings, RoundTripAndDamage) {
  const fs::path dir = fs::temp_directory_path() / ("skinlab-settings-" + std::to_string(::getpid()));
  const std::string path = (dir / "sub" / "settings.json").string();
  app::Settings s;
  s.windowWidth = 1600;
  s.windowHeight = 900;
  s.addRecent("/a/b.glb");
  s.leftPanelWidth = 310;
  s.rightPanelWidth = 420;
  ASSERT_TRUE(app::saveSettings(s, path).ok());
  Warnings w;
  app::Settings back = app::loadSettings(path, w);
  EXPECT_TRUE(w.empty());
  EXPECT_EQ(back.windowWidth, 1600);
  EXPECT_FLOAT_EQ(back.leftPanelWidth, 310);  // the panel layout persists too
  EXPECT_FLOAT_EQ(back.rightPanelWidth, 420);
  EXPECT_EQ(back.recentFiles, s.recentFiles);
  std::ofstream(path) << "{ not json";
  back = app::loadSettings(path, w);
  ASSERT_EQ(w.items.size(), 1u);
  EXPECT_EQ(back.windowWidth, 1280);
  w = {};
  std::ofstream(path) << R"({"panels": {"left": 5, "right": "wide"}})";
  back = app::loadSettings(path, w);
  EXPECT_EQ(w.items.size(), 2u);  // each bad width named, defaults kept
  EXPECT_FLOAT_EQ(back.leftPanelWidth, app::Settings{}.leftPanelWidth);
  w = {};
  app::loadSettings((dir / "missing.json").string(), w);
  EXPECT_TRUE(w.empty());
  fs::remove_all(dir);
}

TEST(Settings, ConfigFolderFollowsXdg) {
  ::setenv("XDG_CONFIG_HOME", "/tmp/xdg-test", 1);
  EXPECT_EQ(app::configFolder(), "/tmp/xdg-test/skinlab");
  ::unsetenv("XDG_CONFIG_HOME");
  ::setenv("HOME", "/home/someone", 1);
  EXPECT_EQ(app::configFolder(), "/home/someone/.config/skinlab");
}

}  // namespace
}  // namespace skin
