#include "app/settings.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/mesh/obj_writer.h"

namespace skin::app {

void Settings::addRecent(const std::string& path) {
  recentFiles.erase(std::remove(recentFiles.begin(), recentFiles.end(), path), recentFiles.end());
  recentFiles.insert(recentFiles.begin(), path);
  if (recentFiles.size() > kMaxRecent) recentFiles.resize(kMaxRecent);
}

std::string configFolder() {
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x) return std::string(x) + "/skinlab";
  if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.config/skinlab";
  return ".skinlab";
}

Status saveSettings(const Settings& s, const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  nlohmann::ordered_json doc = {{"window", {{"width", s.windowWidth}, {"height", s.windowHeight}}},
                                {"panels", {{"left", s.leftPanelWidth}, {"right", s.rightPanelWidth}}},
                                {"recentFiles", s.recentFiles}};
  return writeFileAtomic(path, doc.dump(2) + "\n");
}

Settings loadSettings(const std::string& path, Warnings& warnings) {
  std::ifstream in(path);
  if (!in) return Settings{};
  std::stringstream ss;
  ss << in.rdbuf();
  return settingsFromJson(ss.str(), path, warnings);
}

Settings settingsFromJson(const std::string& text, const std::string& path, Warnings& warnings) {
  Settings s;
  auto doc = nlohmann::json::parse(text, nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) {
    warnings.add(path + ": not a settings file (JSON object); using defaults");
    return s;
  }
  if (auto w = doc.find("window"); w != doc.end() && w->is_object()) {
    // Read as numbers and range-checked before the int conversion: json::value() throws on a
    // string and get<int>() of 1e30 is undefined (both crashed fuzz/pose_settings_fuzzer.cpp).
    auto number = [&](const char* key, double fallback) {
      auto it = w->find(key);
      if (it == w->end()) return fallback;
      return it->is_number() ? it->get<double>() : std::nan("");
    };
    double width = number("width", s.windowWidth), height = number("height", s.windowHeight);
    if (width >= 200 && width <= 16384 && height >= 150 && height <= 16384) {
      s.windowWidth = static_cast<int>(width);
      s.windowHeight = static_cast<int>(height);
    } else {
      auto shown = [&](const char* key) {
        auto it = w->find(key);
        return it == w->end() ? std::string("(default)") : it->is_number() ? it->dump() : std::string("(not a number)");
      };
      warnings.add(path + ": window size " + shown("width") + "x" + shown("height") +
                   " ignored (200x150 to 16384x16384 pixels)");
    }
  }
  if (auto p = doc.find("panels"); p != doc.end() && p->is_object()) {
    auto width = [&](const char* key, float& out) {
      auto it = p->find(key);
      if (it == p->end()) return;
      if (it->is_number() && it->get<double>() >= 100 && it->get<double>() <= 2000) out = it->get<float>();
      else warnings.add(path + ": panels." + key + " ignored (a width of 100 to 2000 pixels)");
    };
    width("left", s.leftPanelWidth);
    width("right", s.rightPanelWidth);
  }
  if (auto r = doc.find("recentFiles"); r != doc.end() && r->is_array())
    for (const auto& f : *r)
      if (f.is_string() && s.recentFiles.size() < Settings::kMaxRecent) s.recentFiles.push_back(f.get<std::string>());
  return s;
}

}  // namespace skin::app
