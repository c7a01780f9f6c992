#include "core/gltf/validate_data.h"

#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <tiny_gltf.h>

#include "core/gltf/accessor_reader.h"
#include "core/model.h"

namespace skin::gltf {
namespace {

std::string at(const char* array, size_t i) { return std::string(array) + "[" + std::to_string(i) + "]"; }

struct DataChecker {
  const tinygltf::Model& m;
  Warnings& warnings;

  void warn(std::string w) { warnings.add(std::move(w)); }

  // ---- data: what the validator checks in the values themselves. All are warnings: the data
  // is readable, just not what the spec promises.
  void accessorData() {
    for (size_t i = 0; i < m.accessors.size(); ++i) {
      const auto& a = m.accessors[i];
      std::vector<float> v;
      if (!readFloats(m, static_cast<int>(i), v).empty()) continue;
      const size_t comps = componentsOf(a.type);
      size_t nonFinite = 0;
      std::vector<double> lo(comps, INFINITY), hi(comps, -INFINITY);
      // min/max are stated in the stored values; undo normalisation to compare.
      double scale = 1;
      if (a.normalized) {
        switch (a.componentType) {
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: scale = 255; break;
          case TINYGLTF_COMPONENT_TYPE_BYTE: scale = 127; break;
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: scale = 65535; break;
          case TINYGLTF_COMPONENT_TYPE_SHORT: scale = 32767; break;
        }
      }
      for (size_t k = 0; k < v.size(); ++k) {
        if (!std::isfinite(v[k])) {
          ++nonFinite;
          continue;
        }
        double x = std::round(v[k] * scale * 1e6) / 1e6;
        lo[k % comps] = std::min(lo[k % comps], x);
        hi[k % comps] = std::max(hi[k % comps], x);
      }
      std::string w = at("accessors", i);
      if (nonFinite) warn(w + ": " + std::to_string(nonFinite) + " values are NaN or infinite (read as 0)");
      auto bound = [&](const std::vector<double>& declared, const std::vector<double>& actual, bool isMin) {
        if (declared.empty()) return;
        const char* name = isMin ? "min" : "max";
        if (declared.size() != comps) {
          warn(w + "." + name + ": " + std::to_string(declared.size()) + " values for " + std::to_string(comps) + " components");
          return;
        }
        bool outside = false, mismatch = false;
        for (size_t c = 0; c < comps; ++c) {
          double tol = a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ? 1e-6 * std::max(1.0, std::abs(declared[c])) : 0.5;
          if (isMin ? actual[c] < declared[c] - tol : actual[c] > declared[c] + tol) outside = true;
          else if (std::abs(actual[c] - declared[c]) > tol) mismatch = true;
        }
        if (outside) warn(w + "." + name + ": the data goes beyond the declared " + name);
        else if (mismatch) warn(w + "." + name + ": the declared " + name + " is not the data's " + name);
      };
      if (nonFinite == 0 && !v.empty()) {
        bound(a.minValues, lo, true);
        bound(a.maxValues, hi, false);
      }
    }
  }

  bool hasStride(int acc) const {
    int v = m.accessors[acc].bufferView;
    return v >= 0 && m.bufferViews[v].byteStride != 0;
  }

  void meshData() {
    std::map<int, int> viewUse;  // bufferView -> 1 vertex data, 2 index data, 3 both
    for (size_t mi = 0; mi < m.meshes.size(); ++mi)
      for (size_t pi = 0; pi < m.meshes[mi].primitives.size(); ++pi) {
        const auto& p = m.meshes[mi].primitives[pi];
        std::string pw = at("meshes", mi) + ".primitives[" + std::to_string(pi) + "]";
        if (!p.attributes.count("POSITION")) continue;
        std::map<int, int> accessorsPerView;
        auto vertexAttribute = [&](const std::string& aw, int acc) {
          const auto& a = m.accessors[acc];
          if (a.bufferView < 0) return;
          const auto& bv = m.bufferViews[a.bufferView];
          viewUse[a.bufferView] |= 1;
          ++accessorsPerView[a.bufferView];
          if ((bv.byteOffset + a.byteOffset) % 4 || bv.byteStride % 4)
            warn(aw + ": accessor " + std::to_string(acc) + " is not aligned to 4 bytes");
          if (accessorsPerView[a.bufferView] == 2 && bv.byteStride == 0)
            warn(aw + ": accessor " + std::to_string(acc) + " shares bufferViews[" + std::to_string(a.bufferView) +
                 "] with another attribute, which needs a byteStride");
        };
        for (const auto& [name, acc] : p.attributes) vertexAttribute(pw + ".attributes." + name, acc);
        for (size_t t = 0; t < p.targets.size(); ++t)
          for (const auto& [name, acc] : p.targets[t]) vertexAttribute(pw + ".targets[" + std::to_string(t) + "]." + name, acc);
        auto pos = p.attributes.at("POSITION");
        if (m.accessors[pos].minValues.empty() || m.accessors[pos].maxValues.empty())
          warn(pw + ".attributes.POSITION: accessor " + std::to_string(pos) + " has no min/max (required for POSITION)");
        for (size_t t = 0; t < p.targets.size(); ++t)
          if (auto it = p.targets[t].find("POSITION"); it != p.targets[t].end() &&
                                                       (m.accessors[it->second].minValues.empty() ||
                                                        m.accessors[it->second].maxValues.empty()))
            warn(pw + ".targets[" + std::to_string(t) + "].POSITION: accessor " + std::to_string(it->second) +
                 " has no min/max (required for POSITION)");
        std::vector<float> v;
        for (const auto& [name, acc] : p.attributes) {
          std::string aw = pw + ".attributes." + name;
          if (!readFloats(m, acc, v).empty()) continue;
          const size_t comps = componentsOf(m.accessors[acc].type);
          size_t bad = 0;
          if (name.rfind("COLOR_", 0) == 0) {
            for (float x : v) bad += x < 0 || x > 1;
            if (bad) warn(aw + ": " + std::to_string(bad) + " colour values outside [0, 1]");
          } else if (name == "NORMAL" || name == "TANGENT") {
            size_t sign = 0;
            // Quantized vectors (KHR_mesh_quantization) are unit only to their step: 1/127 or 1/32767.
            const int ct = m.accessors[acc].componentType;
            const float unitTolerance = ct == TINYGLTF_COMPONENT_TYPE_BYTE    ? 0.02f
                                        : ct == TINYGLTF_COMPONENT_TYPE_SHORT ? 2e-4f
                                                                              : 5e-4f;
            for (size_t k = 0; k + 2 < v.size(); k += comps) {
              float l = std::sqrt(v[k] * v[k] + v[k + 1] * v[k + 1] + v[k + 2] * v[k + 2]);
              bad += std::abs(l - 1) > unitTolerance;
              if (comps == 4) sign += std::abs(v[k + 3]) != 1.0f;
            }
            if (bad) warn(aw + ": " + std::to_string(bad) + " vectors are not unit length (normalized)");
            if (sign) warn(aw + ": " + std::to_string(sign) + " tangents have a w that is not 1 or -1");
          }
        }
        if (p.indices >= 0) {
          const auto& a = m.accessors[p.indices];
          if (a.bufferView >= 0) viewUse[a.bufferView] |= 2;
          std::vector<uint32_t> idx;
          if (readUints(m, p.indices, idx).empty()) {
            uint32_t restart = a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 0xFFu
                               : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 0xFFFFu
                                                                                           : 0xFFFFFFFFu;
            for (size_t k = 0; k < idx.size(); ++k)
              if (idx[k] == restart) {
                warn(pw + ".indices: the primitive restart value " + std::to_string(restart) + " at index " +
                     std::to_string(k));
                break;
              }
          }
        }
        // Textures of the material read TEXCOORD sets the primitive must have.
        if (p.material >= 0) {
          const auto& mat = m.materials[p.material];
          int sets = 0;
          while (p.attributes.count("TEXCOORD_" + std::to_string(sets))) ++sets;
          auto needs = [&](int texture, int texCoord, const char* what) {
            if (texture >= 0 && texCoord >= sets)
              warn(pw + ": materials[" + std::to_string(p.material) + "]." + what + " reads TEXCOORD_" +
                   std::to_string(texCoord) + ", the primitive has " + std::to_string(sets) + " texture coordinate sets");
          };
          needs(mat.pbrMetallicRoughness.baseColorTexture.index, mat.pbrMetallicRoughness.baseColorTexture.texCoord,
                "baseColorTexture");
          needs(mat.pbrMetallicRoughness.metallicRoughnessTexture.index,
                mat.pbrMetallicRoughness.metallicRoughnessTexture.texCoord, "metallicRoughnessTexture");
          needs(mat.normalTexture.index, mat.normalTexture.texCoord, "normalTexture");
          needs(mat.occlusionTexture.index, mat.occlusionTexture.texCoord, "occlusionTexture");
          needs(mat.emissiveTexture.index, mat.emissiveTexture.texCoord, "emissiveTexture");
        }
      }
    // tinygltf marks index views itself, so a view used both ways shows only here.
    auto shared = [&](const std::string& where, int acc) {
      // Out-of-range accessors were reported above; a fuzzed file has them.
      if (acc < 0 || acc >= static_cast<int>(m.accessors.size())) return;
      const auto use = viewUse.find(m.accessors[acc].bufferView);
      if (const int v = m.accessors[acc].bufferView; use != viewUse.end() && use->second == 3)
        warn(where + ": bufferViews[" + std::to_string(v) + "] holds both vertex and index data");
    };
    for (size_t mi = 0; mi < m.meshes.size(); ++mi)
      for (size_t pi = 0; pi < m.meshes[mi].primitives.size(); ++pi) {
        const auto& p = m.meshes[mi].primitives[pi];
        std::string pw = at("meshes", mi) + ".primitives[" + std::to_string(pi) + "]";
        for (const auto& [name, acc] : p.attributes) shared(pw + ".attributes." + name, acc);
        for (size_t t = 0; t < p.targets.size(); ++t)
          for (const auto& [name, acc] : p.targets[t]) shared(pw + ".targets[" + std::to_string(t) + "]." + name, acc);
      }
  }

  void animationData() {
    for (size_t ai = 0; ai < m.animations.size(); ++ai) {
      // One line per animation, not per sampler: exporters that stride do it for every sampler.
      size_t strided = 0, firstStrided = 0;
      for (size_t si = 0; si < m.animations[ai].samplers.size(); ++si)
        if (hasStride(m.animations[ai].samplers[si].input) || hasStride(m.animations[ai].samplers[si].output))
          if (strided++ == 0) firstStrided = si;
      if (strided)
        warn(at("animations", ai) + ".samplers[" + std::to_string(firstStrided) + "]" +
             (strided > 1 ? " and " + std::to_string(strided - 1) + " more" : std::string()) +
             ": animation data must be tightly packed (its bufferView has a byteStride; read with the stride)");
      for (size_t si = 0; si < m.animations[ai].samplers.size(); ++si) {
        const auto& s = m.animations[ai].samplers[si];
        std::string sw = at("animations", ai) + ".samplers[" + std::to_string(si) + "]";
        if (m.accessors[s.input].minValues.empty() || m.accessors[s.input].maxValues.empty())
          warn(sw + ".input: accessor " + std::to_string(s.input) + " has no min/max (required for key times)");
      }
    }
  }

  // Skinned nodes whose joints the scene does not contain can only be drawn in their bind pose.
  void sceneData() {
    for (size_t sc = 0; sc < m.scenes.size(); ++sc) {
      std::set<int> reach;
      std::vector<int> stack(m.scenes[sc].nodes.begin(), m.scenes[sc].nodes.end());
      while (!stack.empty()) {
        int n = stack.back();
        stack.pop_back();
        if (!reach.insert(n).second) continue;
        for (int c : m.nodes[n].children) stack.push_back(c);
      }
      for (int n : reach) {
        const auto& node = m.nodes[n];
        if (node.skin < 0 || node.mesh < 0) continue;
        for (int j : m.skins[node.skin].joints)
          if (!reach.count(j)) {
            warn(at("nodes", n) + ": skins[" + std::to_string(node.skin) + "] has joints outside scenes[" +
                 std::to_string(sc) + "], which draws this node");
            break;
          }
      }
    }
  }

  void imageData() {
    for (size_t i = 0; i < m.images.size(); ++i) {
      const auto& im = m.images[i];
      std::string w = at("images", i);
      const unsigned char* data = im.image.data();
      size_t size = im.image.size();
      if (im.bufferView >= 0) {
        const auto& bv = m.bufferViews[im.bufferView];
        if (bv.byteStride) warn(w + ": its bufferView has a byteStride (not allowed for images)");
        data = m.buffers[bv.buffer].data.data() + bv.byteOffset;
        size = bv.byteLength;
      }
      if (!size) continue;
      static const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
      const bool isPng = size >= 8 && std::memcmp(data, png, 8) == 0;
      const bool isJpeg = size >= 3 && data[0] == 0xFF && data[1] == 0xD8 && data[2] == 0xFF;
      if (!isPng && !isJpeg) warn(w + ": the data is neither PNG nor JPEG");
      else if (isPng && (size < 8 + 25 + 12 || std::memcmp(data + size - 8, "IEND", 4) != 0))
        warn(w + ": the PNG data ends before its IEND chunk");
      else if (isJpeg && !(data[size - 2] == 0xFF && data[size - 1] == 0xD9))
        warn(w + ": the JPEG data ends before its end marker");
    }
  }

};

}  // namespace

void checkData(const tinygltf::Model& m, Warnings& warnings) {
  DataChecker c{m, warnings};
  c.accessorData();
  c.meshData();
  c.animationData();
  c.sceneData();
  c.imageData();
}

}  // namespace skin::gltf
