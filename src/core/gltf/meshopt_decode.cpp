#include "core/gltf/meshopt_decode.h"

#include <meshoptimizer.h>

namespace skin::gltf {

bool meshoptModeOf(const std::string& name, MeshoptMode& mode) {
  if (name == "ATTRIBUTES") mode = MeshoptMode::Attributes;
  else if (name == "TRIANGLES") mode = MeshoptMode::Triangles;
  else if (name == "INDICES") mode = MeshoptMode::Indices;
  else return false;
  return true;
}

bool meshoptFilterOf(const std::string& name, MeshoptFilter& filter) {
  if (name == "NONE") filter = MeshoptFilter::None;
  else if (name == "OCTAHEDRAL") filter = MeshoptFilter::Octahedral;
  else if (name == "QUATERNION") filter = MeshoptFilter::Quaternion;
  else if (name == "EXPONENTIAL") filter = MeshoptFilter::Exponential;
  else return false;
  return true;
}

std::string checkMeshoptView(const MeshoptView& v) {
  const std::string stride = "byteStride " + std::to_string(v.stride);
  // 1 GiB of decoded data per view is far beyond any real file and keeps count x stride exact.
  if (v.count > (1ull << 30) || v.count * v.stride > (1ull << 30))
    return "count " + std::to_string(v.count) + " x " + stride + " is more than 1 GiB";
  switch (v.mode) {
    case MeshoptMode::Attributes:
      if (v.stride == 0 || v.stride % 4 || v.stride > 256) return stride + " must be a multiple of 4 up to 256 for ATTRIBUTES";
      break;
    case MeshoptMode::Triangles:
      if (v.count % 3) return "count " + std::to_string(v.count) + " is not a multiple of 3 for TRIANGLES";
      [[fallthrough]];
    case MeshoptMode::Indices:
      if (v.stride != 2 && v.stride != 4) return stride + " must be 2 or 4 for index data";
      if (v.filter != MeshoptFilter::None) return "filters apply to ATTRIBUTES only";
      break;
  }
  if (v.filter == MeshoptFilter::Octahedral && v.stride != 4 && v.stride != 8)
    return stride + " must be 4 or 8 for the OCTAHEDRAL filter";
  if (v.filter == MeshoptFilter::Quaternion && v.stride != 8) return stride + " must be 8 for the QUATERNION filter";
  return {};
}

std::string decodeMeshoptInto(const MeshoptView& v, const unsigned char* bytes, size_t length, unsigned char* out) {
  if (auto e = checkMeshoptView(v); !e.empty()) return e;
  const size_t n = v.count, s = v.stride;
  int rc = 0;
  switch (v.mode) {
    case MeshoptMode::Attributes: rc = meshopt_decodeVertexBuffer(out, n, s, bytes, length); break;
    case MeshoptMode::Triangles: rc = meshopt_decodeIndexBuffer(out, n, s, bytes, length); break;
    case MeshoptMode::Indices: rc = meshopt_decodeIndexSequence(out, n, s, bytes, length); break;
  }
  if (rc != 0) return "the meshopt data cannot be decoded (malformed or truncated, code " + std::to_string(rc) + ")";
  switch (v.filter) {
    case MeshoptFilter::None: break;
    case MeshoptFilter::Octahedral: meshopt_decodeFilterOct(out, n, s); break;
    case MeshoptFilter::Quaternion: meshopt_decodeFilterQuat(out, n, s); break;
    case MeshoptFilter::Exponential: meshopt_decodeFilterExp(out, n, s); break;
  }
  return {};
}

std::string decodeMeshopt(const MeshoptView& v, const unsigned char* bytes, size_t length,
                          std::vector<unsigned char>& out) {
  if (auto e = checkMeshoptView(v); !e.empty()) return e;
  out.assign(v.count * v.stride, 0);
  return decodeMeshoptInto(v, bytes, length, out.data());
}

}  // namespace skin::gltf
