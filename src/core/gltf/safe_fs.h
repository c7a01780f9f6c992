#pragma once
// File access for the importer: everything a glTF file names must stay inside the model's
// folder, be a regular file, and be of a sane size.
#include <cstdint>
#include <string>
#include <vector>

namespace skin {

constexpr uint64_t kMaxResourceBytes = 2ull << 30;  // 2 GiB: glb chunk lengths are 32-bit

struct ResourceRoot {
  std::string folder;  // canonical absolute path of the model's folder, no trailing slash
};

// Reads a whole regular file of at most kMaxResourceBytes. Message on failure, empty on success.
std::string readWholeFile(const std::string& path, std::vector<unsigned char>& out);

// Resolves `path` (as built by the importer from the folder and a uri) and refuses anything
// that leaves `root`: '..' escapes, absolute paths elsewhere, symbolic links out.
std::string readResource(const ResourceRoot& root, const std::string& path, std::vector<unsigned char>& out);

}  // namespace skin
