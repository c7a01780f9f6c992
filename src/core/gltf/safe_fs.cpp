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

std::string readResource(const ResourceRoot& root, const std::string& path, std::vector<unsigned char>& out) {
  std::error_code ec;
  if (path.find("://") != std::string::npos)
    return "refusing '" + (path.rfind(root.folder + "/", 0) == 0 ? path.substr(root.folder.size() + 1) : path) +
           "': skinlab reads only files beside the model, not URLs";
  fs::path resolved = fs::weakly_canonical(fs::path(path), ec);
  if (ec) return "cannot resolve '" + path + "': " + ec.message();
  std::string r = resolved.string();
  if (r.size() <= root.folder.size() || r.compare(0, root.folder.size(), root.folder) != 0 ||
      r[root.folder.size()] != '/')
    return "refusing '" + path + "': it lies outside the model's folder " + root.folder;
  return readWholeFile(r, out);
}

}  // namespace skin
