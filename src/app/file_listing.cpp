#include "app/file_listing.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

namespace skin::app {
namespace fs = std::filesystem;
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

Result<std::vector<FolderEntry>> listFolder(const std::string& folder, const std::vector<std::string>& extensions) {
  std::error_code ec;
  fs::directory_iterator it(folder.empty() ? "." : folder, fs::directory_options::skip_permission_denied, ec);
  if (ec) return Error{folder + ": cannot list the folder (" + ec.message() + ")"};
  std::vector<FolderEntry> out;
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) return Error{folder + ": listing stopped (" + ec.message() + ")"};
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code e2;
    const bool isFolder = it->is_directory(e2);
    if (!isFolder) {
      if (!it->is_regular_file(e2)) continue;
      if (!extensions.empty()) {
        const std::string ext = lower(it->path().extension().string());
        if (std::find(extensions.begin(), extensions.end(), ext) == extensions.end()) continue;
      }
    }
    FolderEntry entry;
    entry.name = name;
    entry.isFolder = isFolder;
    if (!isFolder) entry.bytes = it->file_size(e2);
    out.push_back(std::move(entry));
  }
  std::sort(out.begin(), out.end(), [](const FolderEntry& a, const FolderEntry& b) {
    if (a.isFolder != b.isFolder) return a.isFolder;
    const std::string la = lower(a.name), lb = lower(b.name);
    return la != lb ? la < lb : a.name < b.name;
  });
  return out;
}

std::string parentFolder(const std::string& folder) {
  fs::path p = fs::path(folder).lexically_normal();
  if (p.has_filename() == false && p.has_parent_path()) p = p.parent_path();  // "a/b/" -> "a/b"
  if (p == p.root_path() || p.empty()) return p.empty() ? "." : p.string();
  fs::path parent = p.parent_path();
  return parent.empty() ? "." : parent.string();
}

std::string joinPath(const std::string& folder, const std::string& name) {
  std::string p = (fs::path(folder.empty() ? "." : folder) / name).lexically_normal().string();
  while (p.size() > 1 && p.back() == '/') p.pop_back();  // "a/b/.." normalises to "a/"
  return p;
}

std::string formatBytes(unsigned long long bytes) {
  char buf[32];
  if (bytes < 1024) std::snprintf(buf, sizeof buf, "%llu B", bytes);
  else if (bytes < 1024ull * 1024) std::snprintf(buf, sizeof buf, "%.1f KB", bytes / 1024.0);
  else if (bytes < 1024ull * 1024 * 1024) std::snprintf(buf, sizeof buf, "%.1f MB", bytes / (1024.0 * 1024));
  else std::snprintf(buf, sizeof buf, "%.1f GB", bytes / (1024.0 * 1024 * 1024));
  return buf;
}

}  // namespace skin::app
