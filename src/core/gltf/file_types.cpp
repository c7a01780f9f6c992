#include "core/gltf/file_types.h"

#include <cctype>

namespace skin {

const std::vector<ModelFileType>& modelFileTypes() {
  static const std::vector<ModelFileType> table = {
      {".glb", "binary glTF", true, true},
      {".gltf", "glTF (JSON with external or embedded buffers)", false, true},
      // A VRM avatar is a GLB with the VRM extensions; a save keeps them (their JSON is untouched).
      {".vrm", "VRM avatar (binary glTF, VRM 0.x or 1.0)", true, true},
  };
  return table;
}

std::vector<std::string> modelFileExtensions() {
  std::vector<std::string> out;
  for (const auto& t : modelFileTypes()) out.emplace_back(t.extension);
  return out;
}

const ModelFileType* modelFileTypeOf(const std::string& path) {
  for (const auto& t : modelFileTypes()) {
    const std::string ext = t.extension;
    if (path.size() < ext.size()) continue;
    bool same = true;
    for (size_t i = 0; i < ext.size() && same; ++i)
      same = std::tolower(static_cast<unsigned char>(path[path.size() - ext.size() + i])) == ext[i];
    if (same) return &t;
  }
  return nullptr;
}

std::string modelFileList() {
  const auto& t = modelFileTypes();
  std::string s;
  for (size_t i = 0; i < t.size(); ++i) s += (i == 0 ? "" : i + 1 == t.size() ? " or " : ", ") + std::string(t[i].extension);
  return s;
}

}  // namespace skin
