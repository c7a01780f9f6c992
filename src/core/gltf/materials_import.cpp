#include "core/gltf/materials_import.h"

#include <algorithm>
#include <cmath>
#include <tiny_gltf.h>

namespace skin::gltf {
namespace {

// A number of an extension object, or `fallback` when absent or not a finite number.
double number(const tinygltf::Value& o, const char* key, double fallback) {
  if (!o.IsObject() || !o.Has(key) || !o.Get(key).IsNumber()) return fallback;
  const double d = o.Get(key).GetNumberAsDouble();
  return std::isfinite(d) ? d : fallback;
}
glm::vec2 pair(const tinygltf::Value& o, const char* key, glm::vec2 fallback) {
  if (!o.IsObject() || !o.Has(key)) return fallback;
  const auto& a = o.Get(key);
  if (!a.IsArray() || a.ArrayLen() != 2 || !a.Get(0).IsNumber() || !a.Get(1).IsNumber()) return fallback;
  glm::vec2 v(a.Get(0).GetNumberAsDouble(), a.Get(1).GetNumberAsDouble());
  return std::isfinite(v.x) && std::isfinite(v.y) ? v : fallback;
}

// KHR_texture_transform: translation x rotation x scale, as the extension's GLSL writes it.
glm::mat3 uvTransform(const tinygltf::Value& t, int& texCoord) {
  const glm::vec2 offset = pair(t, "offset", glm::vec2(0.0f)), scale = pair(t, "scale", glm::vec2(1.0f));
  const float r = static_cast<float>(number(t, "rotation", 0.0));
  const double tc = number(t, "texCoord", -1.0);
  if (tc >= 0 && tc < 8 && tc == std::floor(tc)) texCoord = static_cast<int>(tc);
  glm::mat3 T(1.0f), R(1.0f), S(1.0f);
  T[2] = glm::vec3(offset, 1.0f);
  R[0] = glm::vec3(std::cos(r), std::sin(r), 0.0f);
  R[1] = glm::vec3(-std::sin(r), std::cos(r), 0.0f);
  S[0][0] = scale.x;
  S[1][1] = scale.y;
  return T * R * S;
}

}  // namespace

void readMaterials(const tinygltf::Model& g, Model& out, const std::function<void(const std::string&)>& warn) {
  for (const auto& gm : g.materials) {
    Material m;
    m.name = gm.name;
    const auto& f = gm.pbrMetallicRoughness.baseColorFactor;
    m.baseColorFactor = glm::vec4(f[0], f[1], f[2], f[3]);
    const auto& base = gm.pbrMetallicRoughness.baseColorTexture;
    m.baseColorTexture = base.index;
    m.baseColorTexCoord = base.texCoord;
    if (auto t = base.extensions.find("KHR_texture_transform"); t != base.extensions.end())
      m.baseColorUv = uvTransform(t->second, m.baseColorTexCoord);
    if (gm.emissiveFactor.size() == 3) {
      m.emissive = glm::vec3(gm.emissiveFactor[0], gm.emissiveFactor[1], gm.emissiveFactor[2]);
      if (auto e = gm.extensions.find("KHR_materials_emissive_strength"); e != gm.extensions.end())
        m.emissive *= static_cast<float>(std::max(0.0, number(e->second, "emissiveStrength", 1.0)));
      if (!(glm::all(glm::greaterThanEqual(m.emissive, glm::vec3(0.0f))))) m.emissive = glm::vec3(0.0f);
    }
    m.unlit = gm.extensions.count("KHR_materials_unlit") > 0;
    m.doubleSided = gm.doubleSided;
    m.alphaCutoff = static_cast<float>(gm.alphaCutoff);
    m.alphaMode = gm.alphaMode == "MASK" ? 1 : gm.alphaMode == "BLEND" ? 2 : 0;
    out.materials.push_back(m);
  }
  // EXT_texture_webp names a WebP image the renderer decodes with libwebp; it wins over the
  // fallback PNG/JPEG `source` when both are there, as the extension intends.
  for (size_t i = 0; i < g.textures.size(); ++i) {
    const auto& t = g.textures[i];
    int source = t.source;
    if (auto e = t.extensions.find("EXT_texture_webp"); e != t.extensions.end()) {
      const double s = number(e->second, "source", -1.0);
      if (s >= 0 && s < static_cast<double>(g.images.size()) && s == std::floor(s))
        source = static_cast<int>(s);
      else
        warn("textures[" + std::to_string(i) + "]" + ".extensions.EXT_texture_webp.source: not an image of the file (the fallback is used)");
    }
    out.textures.push_back(Texture{source});
  }
  for (size_t i = 0; i < g.images.size(); ++i) {
    const auto& gi = g.images[i];
    Image im;
    im.name = gi.name;
    im.mimeType = gi.mimeType;
    if (gi.bufferView >= 0) {
      const auto& bv = g.bufferViews[gi.bufferView];
      const auto& data = g.buffers[bv.buffer].data;
      im.encoded.assign(data.begin() + bv.byteOffset, data.begin() + bv.byteOffset + bv.byteLength);
    } else {
      im.encoded = gi.image;
    }
    out.images.push_back(std::move(im));
  }
}


}  // namespace skin::gltf
