#pragma once
// tinygltf's file and image callbacks for the importer: every file access confined to the
// model's folder (or served from memory, see safe_fs.h), nothing written, images kept encoded.
#include "core/gltf/safe_fs.h"

namespace tinygltf {
class TinyGLTF;
}

namespace skin::gltf {

// `root` must outlive the loader's use.
void confineLoader(tinygltf::TinyGLTF& loader, const ResourceRoot& root);

}  // namespace skin::gltf
