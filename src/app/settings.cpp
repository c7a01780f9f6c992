#include "app/settings.h"

#include <algorithm>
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
  Settings s;
  std::ifstream in(path);
  if (!in) return s;
  std::stringstream ss;
  ss << in.rdbuf();
  auto doc = nlohmann::json::parse(ss.str(), nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) {
    warnings.add(path + ": not a settings file (JSON object); using defaults");
    return s;
  }
  if (auto w = doc.find("window"); w != doc.end() && w->is_object()) {
    int width = w->value("width", s.windowWidth), height = w->value("height", s.windowHeight);
    if (width >= 200 && width <= 16384 && height >= 150 && height <= 16384) {
      s.windowWidth = width;
      s.windowHeight = height;
    } else {
      warnings.add(path + ": window size " + std::to_string(width) + "x" + std::to_string(height) + " ignored");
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
