#pragma once
// Decoding one EXT_meshopt_compression bufferView with Debian's libmeshoptimizer: the
// extension's parameters and compressed bytes in, the plain bytes the bufferView stands for out.
#include <cstdint>
#include <string>
#include <vector>

namespace skin::gltf {

enum class MeshoptMode { Attributes, Triangles, Indices };
enum class MeshoptFilter { None, Octahedral, Quaternion, Exponential };

struct MeshoptView {
  uint64_t count = 0;   // elements
  uint64_t stride = 0;  // bytes per element
  MeshoptMode mode = MeshoptMode::Attributes;
  MeshoptFilter filter = MeshoptFilter::None;
};

// Parses the extension's "mode" / "filter" strings; false when unknown.
bool meshoptModeOf(const std::string& name, MeshoptMode& mode);
bool meshoptFilterOf(const std::string& name, MeshoptFilter& filter);

// Checks the parameters against the extension's rules (stride per mode and filter); empty when fine.
std::string checkMeshoptView(const MeshoptView& view);

// Decodes into `out` (resized to count x stride bytes). Message on failure, empty on success.
std::string decodeMeshopt(const MeshoptView& view, const unsigned char* bytes, size_t length,
                          std::vector<unsigned char>& out);
// The same into `out`, which holds count x stride bytes (where the decoded view belongs).
std::string decodeMeshoptInto(const MeshoptView& view, const unsigned char* bytes, size_t length, unsigned char* out);

}  // namespace skin::gltf
