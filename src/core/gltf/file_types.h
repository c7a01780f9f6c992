#pragma once
// The model files skinlab opens, one entry per file name extension: the file browser's filter,
// the command line's messages and the output checks of `weights`/`autoweights` all read this
// table, so a new kind of file (.vrm) is one line here. The importer itself looks at the bytes
// (GLB magic or JSON), never at the name.
#include <string>
#include <vector>

namespace skin {

struct ModelFileType {
  const char* extension;    // lower case, with the dot: ".glb"
  const char* description;  // for help texts
  bool binary;              // a GLB container
  bool writable;            // skinlab can save a model under this name (save_edited.h)
};

const std::vector<ModelFileType>& modelFileTypes();
// The extensions in the table's order: {".glb", ".gltf", ".vrm"}.
std::vector<std::string> modelFileExtensions();
// The entry whose extension ends `path` (any case), or nullptr.
const ModelFileType* modelFileTypeOf(const std::string& path);
// ".glb, .gltf or .vrm": for messages and help texts.
std::string modelFileList();

}  // namespace skin
