#pragma once
// What the File > Open browser lists: a folder's subfolders and the files with the wanted
// extensions, folders first, each group sorted by name (case-insensitive), hidden entries left
// out. Unreadable folders are an error naming the folder, never a crash.
#include <string>
#include <vector>

#include "core/util/result.h"

namespace skin::app {

struct FolderEntry {
  std::string name;
  bool isFolder = false;
  unsigned long long bytes = 0;
};

// `extensions` like {".glb", ".gltf"}, matched case-insensitively; empty lists every file.
Result<std::vector<FolderEntry>> listFolder(const std::string& folder, const std::vector<std::string>& extensions);

// The folder above `folder` (itself for the root).
std::string parentFolder(const std::string& folder);
// `name` inside `folder`.
std::string joinPath(const std::string& folder, const std::string& name);
// "1.2 MB", "834 B".
std::string formatBytes(unsigned long long bytes);

}  // namespace skin::app
