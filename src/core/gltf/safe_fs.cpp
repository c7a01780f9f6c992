#include "core/gltf/safe_fs.h"

#include <filesystem>
#include <fstream>
#include <system_error>

namespace fs = std::filesystem;

namespace skin {

std::string readWholeFile(const std::string& path, std::vector<unsigned char>& out) {
  std::error_code ec;
  auto st = fs::status(path, ec);
  if (ec || !fs::exists(st)) return "cannot open '" + path + "': no such file";
  if (fs::is_directory(st)) return "'" + path + "' is a directory, not a file";
  if (!fs::is_regular_file(st)) return "'" + path + "' is not a regular file";
  uint64_t size = fs::file_size(path, ec);
  if (ec) return "cannot read the size of '" + path + "': " + ec.message();
  if (size > kMaxResourceBytes)
    return "'" + path + "' is " + std::to_string(size) + " bytes, larger than the " + std::to_string(kMaxResourceBytes) +
           "-byte limit";
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot open '" + path + "'";
  out.resize(size);
  if (size && !in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(size)))
    return "cannot read '" + path + "'";
  return {};
}

namespace {

// The path inside the folder, lexically: "a/./b.bin" is "a/b.bin"; empty when it leaves the folder.
std::string insideFolder(const ResourceRoot& root, const std::string& path) {
  std::string rel = path.rfind(root.folder + "/", 0) == 0 ? path.substr(root.folder.size() + 1) : path;
  fs::path n = fs::path(rel).lexically_normal();
  if (n.empty() || n.is_absolute() || *n.begin() == "..") return {};
  return n.generic_string();
}

const std::vector<unsigned char>* inMemory(const ResourceRoot& root, const std::string& path) {
  std::string rel = insideFolder(root, path);
  auto it = root.memory->find(rel);
  return it == root.memory->end() ? nullptr : &it->second;
}

}  // namespace

std::string readResource(const ResourceRoot& root, const std::string& path, std::vector<unsigned char>& out) {
  std::error_code ec;
  if (path.find("://") != std::string::npos)
    return "refusing '" + (path.rfind(root.folder + "/", 0) == 0 ? path.substr(root.folder.size() + 1) : path) +
           "': skinlab reads only files beside the model, not URLs";
  if (root.memory) {
    if (insideFolder(root, path).empty()) return "refusing '" + path + "': it lies outside the model's folder";
    const auto* file = inMemory(root, path);
    if (!file) return "cannot open '" + path + "': no such file";
    out = *file;
    return {};
  }
  fs::path resolved = fs::weakly_canonical(fs::path(path), ec);
  if (ec) return "cannot resolve '" + path + "': " + ec.message();
  std::string r = resolved.string();
  if (r.size() <= root.folder.size() || r.compare(0, root.folder.size(), root.folder) != 0 ||
      r[root.folder.size()] != '/')
    return "refusing '" + path + "': it lies outside the model's folder " + root.folder;
  return readWholeFile(r, out);
}

std::string statResource(const ResourceRoot& root, const std::string& relative, const std::string& shown,
                         uint64_t& size) {
  const std::string u = "'" + shown + "'";
  if (root.memory) {
    if (insideFolder(root, relative).empty()) return u + " lies outside the model's folder";
    const auto* file = inMemory(root, relative);
    if (!file) return u + ": no such file beside the model";
    size = file->size();
    return {};
  }
  std::error_code ec;
  fs::path full = fs::weakly_canonical(fs::path(root.folder) / relative, ec);
  std::string f = full.string();
  const bool inside = f == root.folder || (f.size() > root.folder.size() &&
                                           f.compare(0, root.folder.size(), root.folder) == 0 &&
                                           f[root.folder.size()] == '/');
  if (ec || !inside) return u + " lies outside the model's folder " + root.folder;
  auto st = fs::status(full, ec);
  if (ec || !fs::exists(st)) return u + ": no such file beside the model";
  if (fs::is_directory(st)) return u + " is a directory";
  if (!fs::is_regular_file(st)) return u + " is not a regular file";
  size = fs::file_size(full, ec);
  if (ec) return "cannot read the size of " + u + ": " + ec.message();
  if (size > kMaxResourceBytes) return u + " is " + std::to_string(size) + " bytes, over the limit";
  return {};
}

}  // namespace skin
