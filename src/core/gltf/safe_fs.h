#pragma once
// File access for the importer: everything a glTF file names must stay inside the model's
// folder, be a regular file, and be of a sane size.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace skin {

constexpr uint64_t kMaxResourceBytes = 2ull << 30;  // 2 GiB: glb chunk lengths are 32-bit

// Files served from memory instead of the disk (the fuzzers, tests): keys are paths relative to
// the model's folder ("0.bin", "textures/skin.png").
using MemoryFiles = std::map<std::string, std::vector<unsigned char>>;

struct ResourceRoot {
  std::string folder;                  // canonical absolute path of the model's folder, no trailing slash
  const MemoryFiles* memory = nullptr;  // when set, every file comes from here and the disk is never read
};

// Reads a whole regular file of at most kMaxResourceBytes. Message on failure, empty on success.
std::string readWholeFile(const std::string& path, std::vector<unsigned char>& out);

// Resolves `path` (as built by the importer from the folder and a uri) and refuses anything
// that leaves `root`: '..' escapes, absolute paths elsewhere, symbolic links out.
std::string readResource(const ResourceRoot& root, const std::string& path, std::vector<unsigned char>& out);

// What readResource would find for `relative` (already percent-decoded): a problem that names the
// file as `shown` ("'x%20y.bin': no such file beside the model"), or empty with its size in `size`.
std::string statResource(const ResourceRoot& root, const std::string& relative, const std::string& shown,
                         uint64_t& size);

}  // namespace skin
