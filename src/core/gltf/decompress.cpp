#include "core/gltf/decompress.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <tiny_gltf.h>

#include "core/gltf/accessor_reader.h"
#include "core/gltf/draco_decode.h"
#include "core/gltf/meshopt_decode.h"

namespace skin::gltf {
namespace {

constexpr const char* kMeshopt = "EXT_meshopt_compression";
constexpr const char* kDraco = "KHR_draco_mesh_compression";

// A non-negative integer property of an extension object, or `fallback` when it is absent.
bool count(const tinygltf::Value& o, const char* key, uint64_t& out, bool required, uint64_t fallback = 0) {
  if (!o.Has(key)) {
    out = fallback;
    return !required;
  }
  const auto& v = o.Get(key);
  if (!v.IsNumber()) return false;
  const double d = v.GetNumberAsDouble();
  if (!(d >= 0) || d > 9e15 || d != static_cast<double>(static_cast<uint64_t>(d))) return false;
  out = static_cast<uint64_t>(d);
  return true;
}

std::string meshopt(tinygltf::Model& m, bool& any) {
  for (size_t i = 0; i < m.bufferViews.size(); ++i) {
    auto& bv = m.bufferViews[i];
    auto it = bv.extensions.find(kMeshopt);
    if (it == bv.extensions.end()) continue;
    const std::string w = "bufferViews[" + std::to_string(i) + "].extensions." + kMeshopt;
    const tinygltf::Value& e = it->second;
    if (!e.IsObject()) return w + ": not an object";
    uint64_t buffer, offset, length;
    MeshoptView view;
    if (!count(e, "buffer", buffer, true)) return w + ".buffer: required, a buffer index";
    if (!count(e, "byteOffset", offset, false)) return w + ".byteOffset: not a non-negative integer";
    if (!count(e, "byteLength", length, true)) return w + ".byteLength: required, a byte count";
    if (!count(e, "byteStride", view.stride, true)) return w + ".byteStride: required, a byte count";
    if (!count(e, "count", view.count, true)) return w + ".count: required, an element count";
    const std::string mode = e.Has("mode") && e.Get("mode").IsString() ? e.Get("mode").Get<std::string>() : "";
    if (!meshoptModeOf(mode, view.mode))
      return w + ".mode: '" + mode + "', expected ATTRIBUTES, TRIANGLES or INDICES";
    const std::string filter =
        e.Has("filter") ? (e.Get("filter").IsString() ? e.Get("filter").Get<std::string>() : "?") : "NONE";
    if (!meshoptFilterOf(filter, view.filter))
      return w + ".filter: '" + filter + "', expected NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL";
    if (auto p = checkMeshoptView(view); !p.empty()) return w + ": " + p;
    if (buffer >= m.buffers.size())
      return w + ".buffer: buffer " + std::to_string(buffer) + " does not exist (the file has " +
             std::to_string(m.buffers.size()) + ")";
    const auto& src = m.buffers[buffer].data;
    if (offset > src.size() || length > src.size() - offset)
      return w + ": bytes " + std::to_string(offset) + ".." + std::to_string(offset + length) +
             " run past the end of buffers[" + std::to_string(buffer) + "] (" + std::to_string(src.size()) + " bytes)";
    // The decoded bytes land where the bufferView itself points (its buffer is the fallback).
    if (bv.buffer < 0 || static_cast<size_t>(bv.buffer) >= m.buffers.size())
      return "bufferViews[" + std::to_string(i) + "].buffer: buffer " + std::to_string(bv.buffer) + " does not exist";
    auto& dst = m.buffers[bv.buffer].data;
    const uint64_t bytes = view.count * view.stride;
    if (bytes > bv.byteLength)
      return w + ": count " + std::to_string(view.count) + " x byteStride " + std::to_string(view.stride) + " = " +
             std::to_string(bytes) + " bytes, more than the bufferView's byteLength " + std::to_string(bv.byteLength);
    if (bv.byteOffset > dst.size() || bv.byteLength > dst.size() - bv.byteOffset)
      return "bufferViews[" + std::to_string(i) + "]: bytes " + std::to_string(bv.byteOffset) + ".." +
             std::to_string(uint64_t(bv.byteOffset) + bv.byteLength) + " run past the end of buffers[" +
             std::to_string(bv.buffer) + "] (" + std::to_string(dst.size()) + " bytes)";
    // Straight into place: a decoded copy beside the buffer would double the memory.
    if (auto p = decodeMeshoptInto(view, src.data() + offset, length, dst.data() + bv.byteOffset); !p.empty())
      return w + ": " + p;
    bv.extensions.erase(it);
    any = true;
  }
  return {};
}

// Appends `bytes` as a new buffer with one bufferView over it; returns the view's index.
int appendView(tinygltf::Model& m, std::vector<unsigned char> bytes, bool indices) {
  tinygltf::Buffer b;
  b.data = std::move(bytes);
  tinygltf::BufferView v;
  v.buffer = static_cast<int>(m.buffers.size());
  v.byteOffset = 0;
  v.byteLength = b.data.size();
  v.target = indices ? TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER : TINYGLTF_TARGET_ARRAY_BUFFER;
  m.buffers.push_back(std::move(b));
  m.bufferViews.push_back(v);
  return static_cast<int>(m.bufferViews.size() - 1);
}

std::string draco(tinygltf::Model& m, const std::vector<DeferredIndices>& deferred, Warnings& warnings, bool& any) {
  for (const auto& d : deferred)
    if (d.mesh < m.meshes.size() && d.primitive < m.meshes[d.mesh].primitives.size())
      m.meshes[d.mesh].primitives[d.primitive].indices = d.accessor;
  // Primitives may share compressed data and accessors: each accessor is filled once.
  std::vector<char> filled(m.accessors.size(), 0);
  size_t recounted = 0;  // accessors whose count Draco corrects: one warning for the file
  std::string firstRecount;
  for (size_t mi = 0; mi < m.meshes.size(); ++mi)
    for (size_t pi = 0; pi < m.meshes[mi].primitives.size(); ++pi) {
      auto& p = m.meshes[mi].primitives[pi];
      auto it = p.extensions.find(kDraco);
      if (it == p.extensions.end()) continue;
      const std::string pw = "meshes[" + std::to_string(mi) + "].primitives[" + std::to_string(pi) + "]";
      const std::string w = pw + ".extensions." + kDraco;
      const tinygltf::Value& e = it->second;
      uint64_t view;
      if (!e.IsObject() || !count(e, "bufferView", view, true)) return w + ".bufferView: required, a bufferView index";
      if (!e.Has("attributes") || !e.Get("attributes").IsObject()) return w + ".attributes: required, an object";
      if (view >= m.bufferViews.size())
        return w + ".bufferView: bufferView " + std::to_string(view) + " does not exist (the file has " +
               std::to_string(m.bufferViews.size()) + ")";
      const auto& bv = m.bufferViews[view];
      if (bv.buffer < 0 || static_cast<size_t>(bv.buffer) >= m.buffers.size() ||
          bv.byteOffset > m.buffers[bv.buffer].data.size() ||
          bv.byteLength > m.buffers[bv.buffer].data.size() - bv.byteOffset)
        return w + ".bufferView: bufferViews[" + std::to_string(view) + "] lies outside its buffer";
      if (p.mode != -1 && p.mode != TINYGLTF_MODE_TRIANGLES && p.mode != TINYGLTF_MODE_TRIANGLE_STRIP)
        return w + ": mode " + std::to_string(p.mode) + "; Draco compresses triangles only";

      const tinygltf::Value& map = e.Get("attributes");
      std::vector<DracoAttributeRequest> requests;
      std::vector<int> accessors;
      for (const auto& name : map.Keys()) {
        auto a = p.attributes.find(name);
        if (a == p.attributes.end())
          return w + ".attributes." + name + ": the primitive has no attribute " + name;
        if (a->second < 0 || static_cast<size_t>(a->second) >= m.accessors.size())
          return pw + ".attributes." + name + ": accessor " + std::to_string(a->second) + " does not exist";
        const auto& acc = m.accessors[a->second];
        uint64_t id;
        if (!count(map, name.c_str(), id, true)) return w + ".attributes." + name + ": not a Draco attribute id";
        requests.push_back({name, static_cast<int64_t>(id), acc.componentType, componentsOf(acc.type)});
        accessors.push_back(a->second);
      }
      if (p.indices >= static_cast<int>(m.accessors.size()))
        return pw + ".indices: accessor " + std::to_string(p.indices) + " does not exist";
      const unsigned char* bytes = m.buffers[bv.buffer].data.data() + bv.byteOffset;
      auto decoded = decodeDraco(bytes, bv.byteLength, requests);
      if (!decoded) return w + ": " + decoded.error().message;

      for (size_t r = 0; r < requests.size(); ++r) {
        const int ai = accessors[r];
        if (filled[ai]) continue;
        auto& acc = m.accessors[ai];
        if (acc.count != decoded->points && recounted++ == 0)
          firstRecount = pw + ": the accessors say " + std::to_string(acc.count) + " vertices, the Draco data has " +
                         std::to_string(decoded->points);
        acc.count = decoded->points;
        // The file's min/max are the data's before quantization; the decoded data's own are
        // what the rest of the importer checks against.
        if (acc.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT && !acc.minValues.empty() && !acc.maxValues.empty()) {
          const size_t comps = static_cast<size_t>(requests[r].components);
          std::vector<double> lo(comps, 1e300), hi(comps, -1e300);
          const float* f = reinterpret_cast<const float*>(decoded->data[r].data());
          for (size_t k = 0; k < size_t(decoded->points) * comps; ++k) {
            lo[k % comps] = std::min(lo[k % comps], double(f[k]));
            hi[k % comps] = std::max(hi[k % comps], double(f[k]));
          }
          if (decoded->points) acc.minValues = lo, acc.maxValues = hi;
        } else {
          acc.minValues.clear();  // optional for integer attributes
          acc.maxValues.clear();
        }
        acc.bufferView = appendView(m, std::move(decoded->data[r]), false);
        acc.byteOffset = 0;
        acc.sparse = {};
        filled[ai] = 1;
      }
      if (p.indices >= 0 && !filled[p.indices]) {
        auto& acc = m.accessors[p.indices];
        const int size = componentBytes(acc.componentType);
        if (acc.type != TINYGLTF_TYPE_SCALAR || (size != 1 && size != 2 && size != 4) ||
            acc.componentType == TINYGLTF_COMPONENT_TYPE_BYTE || acc.componentType == TINYGLTF_COMPONENT_TYPE_SHORT)
          return pw + ".indices: accessor " + std::to_string(p.indices) + " is not unsigned scalar index data";
        const uint64_t most = size == 4 ? 0xFFFFFFFFull : (1ull << (8 * size)) - 1;
        if (decoded->points > most + 1)
          return pw + ".indices: " + std::to_string(decoded->points) + " Draco vertices do not fit the accessor's " +
                 std::to_string(8 * size) + "-bit indices";
        std::vector<unsigned char> out(decoded->indices.size() * size);
        for (size_t k = 0; k < decoded->indices.size(); ++k) {
          const uint32_t v = decoded->indices[k];
          std::memcpy(out.data() + k * size, &v, size);  // little-endian: the low bytes
        }
        acc.count = decoded->indices.size();
        acc.minValues.clear();  // the file's are the indices before Draco reordered them
        acc.maxValues.clear();
        acc.bufferView = appendView(m, std::move(out), true);
        acc.byteOffset = 0;
        acc.sparse = {};
        filled[p.indices] = 1;
      } else if (p.indices < 0) {
        // glTF requires indices for Draco; without them the decoded triangle list would be lost.
        return pw + ": a Draco primitive needs an indices accessor";
      }
      p.mode = TINYGLTF_MODE_TRIANGLES;  // Draco decodes a triangle list
      p.extensions.erase(it);
      any = true;
    }
  if (recounted)
    warnings.add(firstRecount + (recounted > 1 ? " (and " + std::to_string(recounted - 1) + " more accessors)" : "") +
                 "; the Draco counts are used, as three.js does");
  return {};
}

}  // namespace

std::string decompress(tinygltf::Model& m, const ParseFixups& fixups, Warnings& warnings,
                       std::vector<std::string>& decoded) {
  for (const auto& p : fixups.placeholders)
    if (p.buffer < m.buffers.size()) {
      m.buffers[p.buffer].data.assign(p.byteLength, 0);
      m.buffers[p.buffer].uri.clear();
    }
  bool meshoptAny = false, dracoAny = false;
  if (auto e = meshopt(m, meshoptAny); !e.empty()) return e;
  if (auto e = draco(m, fixups.dracoIndices, warnings, dracoAny); !e.empty()) return e;
  if (meshoptAny) decoded.push_back(kMeshopt);
  if (dracoAny) decoded.push_back(kDraco);
  return {};
}

}  // namespace skin::gltf
