// The one translation unit that compiles tinygltf. The target defines TINYGLTF_NO_STB_IMAGE
// (and friends) for every file that includes tiny_gltf.h, so all see the same declarations.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
