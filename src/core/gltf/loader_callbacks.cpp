#include "core/gltf/loader_callbacks.h"

#include <tiny_gltf.h>

namespace skin::gltf {
namespace {

bool fsExists(const std::string& path, void* user) {
  const auto* root = static_cast<const ResourceRoot*>(user);
  // Only paths tinygltf built from our (absolute) base folder; its "." fallback would look in the
  // current directory, which is outside the model's folder. readResource checks the real target.
  return path.rfind(root->folder + "/", 0) == 0;
}
std::string fsExpand(const std::string& path, void*) { return path; }  // no ~ or $VAR expansion
bool fsRead(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  std::string e = readResource(*static_cast<const ResourceRoot*>(user), path, *out);
  if (!e.empty()) {
    if (err) *err += e;
    return false;
  }
  return true;
}
bool fsWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "the importer never writes files";
  return false;
}
// Keep images encoded. Images in a bufferView are copied after validation (tinygltf hands this
// callback an unchecked range for them).
bool keepEncodedImage(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
  if (image->bufferView < 0 && bytes && size > 0) image->image.assign(bytes, bytes + size);
  image->as_is = true;
  return true;
}

}  // namespace

void confineLoader(tinygltf::TinyGLTF& loader, const ResourceRoot& root) {
  loader.SetFsCallbacks(tinygltf::FsCallbacks{fsExists, fsExpand, fsRead, fsWrite, const_cast<ResourceRoot*>(&root)});
  loader.SetImageLoader(keepEncodedImage, nullptr);
}

}  // namespace skin::gltf
