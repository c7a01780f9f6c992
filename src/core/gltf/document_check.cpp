#include "core/gltf/document_check.h"

#include "core/gltf/glb_container.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

namespace skin::gltf {
namespace {

using json = nlohmann::json;
constexpr uint64_t kMaxPlaceholderBytes = 16u << 20;
// Decoded meshopt data, all fallback buffers together: a million-vertex character needs about
// 100 MB; the cap keeps a few hostile bytes from asking for gigabytes of zeros.
constexpr uint64_t kMaxFallbackBytes = 512u << 20;
const char* typeWord(const json& v) {
  switch (v.type()) {
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::null: return "null";
    default: return "a number";
  }
}

enum class Want { Integer, Number, String, Array, Object, Boolean };

struct Checker {
  json& doc;
  const ResourceRoot& root;
  Warnings& w;
  ParseFixups& fixups;
  bool changed = false;
  uint64_t placeholderBytes = 0, fallbackBytes = 0;  // buffers of zeros asked for so far
  std::string error;

  bool fail(std::string e) {
    if (error.empty()) error = std::move(e);
    return false;
  }

  // WebP images are glTF only through EXT_texture_webp.
  bool webpDeclared() const {
    auto used = doc.find("extensionsUsed");
    if (used == doc.end() || !used->is_array()) return false;
    for (const auto& e : *used)
      if (e.is_string() && e.get<std::string>() == "EXT_texture_webp") return true;
    return false;
  }

  bool is(json& v, Want want, const std::string& where) {
    bool ok = false;
    switch (want) {
      case Want::Integer:
        if (v.is_number_float()) {
          double d = v.get<double>();
          // 1.0 is an integer in JSON's eyes but not in tinygltf's: write it back as 1.
          if (std::isfinite(d) && d == std::floor(d) && std::abs(d) < 9e15) {
            v = static_cast<int64_t>(d);
            changed = true;
          }
        }
        ok = v.is_number_integer();
        break;
      case Want::Number: ok = v.is_number(); break;
      case Want::String: ok = v.is_string(); break;
      case Want::Array: ok = v.is_array(); break;
      case Want::Object: ok = v.is_object(); break;
      case Want::Boolean: ok = v.is_boolean(); break;
    }
    if (!ok) {
      static const char* names[] = {"an integer", "a number", "a string", "an array", "an object", "a boolean"};
      return fail(where + ": must be " + names[static_cast<int>(want)] + ", not " + typeWord(v));
    }
    return true;
  }

  // Required or optional property `key` of `obj` with the given type.
  bool prop(json& obj, const char* key, Want want, const std::string& where, bool required) {
    auto it = obj.find(key);
    if (it == obj.end()) return required ? fail(where + "." + key + ": required property is missing") : true;
    return is(*it, want, where + "." + key);
  }

  // A top-level or nested array of objects: each element checked by `each`.
  template <class Each>
  bool objects(json& parent, const char* key, const std::string& where, bool required, Each&& each) {
    auto it = parent.find(key);
    std::string w2 = where.empty() ? key : where + "." + key;
    if (it == parent.end()) return required ? fail(w2 + ": required property is missing") : true;
    if (!is(*it, Want::Array, w2)) return false;
    if (it->empty()) w.add(w2 + ": empty array (should be left out)");
    for (size_t i = 0; i < it->size(); ++i) {
      std::string ew = w2 + "[" + std::to_string(i) + "]";
      if (!is((*it)[i], Want::Object, ew)) return false;
      if (!each((*it)[i], ew, i)) return false;
    }
    return true;
  }

  bool intArray(json& obj, const char* key, const std::string& where, bool required) {
    auto it = obj.find(key);
    if (it == obj.end()) return required ? fail(where + "." + key + ": required property is missing") : true;
    if (!is(*it, Want::Array, where + "." + key)) return false;
    if (it->empty()) w.add(where + "." + key + ": empty array (should be left out)");
    for (size_t i = 0; i < it->size(); ++i)
      if (!is((*it)[i], Want::Integer, where + "." + key + "[" + std::to_string(i) + "]")) return false;
    return true;
  }

  size_t count(const char* key) {
    auto it = doc.find(key);
    return it != doc.end() && it->is_array() ? it->size() : 0;
  }

  bool ref(json& obj, const char* key, const char* collection, const std::string& where) {
    auto it = obj.find(key);
    if (it == obj.end() || !it->is_number_integer()) return true;
    int64_t i = it->get<int64_t>();
    size_t n = count(collection);
    if (i < 0 || static_cast<uint64_t>(i) >= n)
      return fail(where + "." + key + ": " + collection + "[" + std::to_string(i) + "] does not exist (the file has " +
                  std::to_string(n) + ")");
    return true;
  }

  // ---- data URIs and file references
  bool uri(json& obj, const std::string& where, bool isBuffer) {
    auto it = obj.find("uri");
    if (it == obj.end()) return true;
    if (!is(*it, Want::String, where + ".uri")) return false;
    const std::string u = it->get<std::string>();
    auto problem = [&](const std::string& p) {
      // A missing buffer makes the model unreadable; a missing texture only makes it grey.
      if (isBuffer) return fail(where + ".uri: " + p);
      w.add(where + ".uri: " + p + " (image left out)");
      obj.erase("uri");
      obj["bufferView"] = -1;  // tinygltf needs one of the two; -1 marks "no data"
      changed = true;
      return true;
    };
    if (u.rfind("data:", 0) == 0) {
      auto comma = u.find(',');
      if (comma == std::string::npos) return problem("malformed data URI (no ',')");
      std::string head = u.substr(5, comma - 5);
      auto semi = head.find(';');
      std::string mime = head.substr(0, semi);
      std::string params = semi == std::string::npos ? "" : head.substr(semi);
      if (params != ";base64") return problem("data URI '" + u.substr(0, std::min<size_t>(comma + 1, 60)) +
                                              "': only ';base64' data URIs are supported");
      if (isBuffer && mime != "application/octet-stream" && mime != "application/gltf-buffer")
        return problem("data URI of type '" + mime + "'; buffers use application/octet-stream");
      if (!isBuffer && mime != "image/png" && mime != "image/jpeg" && !(mime == "image/webp" && webpDeclared()))
        return problem("data URI of type '" + mime + "'; images must be image/png or image/jpeg" +
                       (mime == "image/webp" ? " (or image/webp with EXT_texture_webp in extensionsUsed)" : ""));
      for (size_t i = comma + 1; i < u.size(); ++i) {
        char c = u[i];
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '/' || c == '='))
          return problem("data URI holds a character that is not base64 at offset " + std::to_string(i));
      }
      if (isBuffer) {
        uint64_t decoded = (u.size() - comma - 1) / 4 * 3;
        if (u.size() > comma + 1 && u.back() == '=') --decoded;
        if (u.size() > comma + 2 && u[u.size() - 2] == '=') --decoded;
        auto len = obj.find("byteLength");
        if (len != obj.end() && len->is_number_integer() && len->get<int64_t>() >= 0 &&
            static_cast<uint64_t>(len->get<int64_t>()) != decoded)
          return problem("the data URI holds " + std::to_string(decoded) + " bytes, byteLength says " +
                         std::to_string(len->get<int64_t>()));
      }
      return true;
    }
    auto colon = u.find(':');
    auto slash = u.find('/');
    if (colon != std::string::npos && (slash == std::string::npos || colon < slash) && colon > 1)
      return problem("'" + u + "' is not a relative file path (skinlab reads only files in the model's folder)");
    if (u.empty()) return problem("empty");
    if (u[0] == '/') return problem("'" + u + "' is an absolute path; uris must be relative to the model's folder");
    // Percent-decoding as tinygltf does, then the folder rule.
    std::string path;
    for (size_t i = 0; i < u.size(); ++i) {
      if (u[i] == '%' && i + 2 < u.size() && std::isxdigit(static_cast<unsigned char>(u[i + 1])) &&
          std::isxdigit(static_cast<unsigned char>(u[i + 2]))) {
        path += static_cast<char>(std::stoi(u.substr(i + 1, 2), nullptr, 16));
        i += 2;
      } else {
        path += u[i];
      }
    }
    uint64_t size = 0;
    if (auto e = statResource(root, path, u, size); !e.empty()) return problem(e);
    if (isBuffer) {
      auto len = obj.find("byteLength");
      if (len != obj.end() && len->is_number_integer() && static_cast<uint64_t>(len->get<int64_t>()) > size)
        return problem("'" + u + "' has " + std::to_string(size) + " bytes, byteLength says " +
                       std::to_string(len->get<int64_t>()));
    }
    return true;
  }

  // ---- the document's shape
  bool run(const Glb* glb) {
    if (!doc.is_object()) return fail("the document is " + std::string(typeWord(doc)) + ", not a JSON object");
    auto asset = doc.find("asset");
    if (asset == doc.end()) return fail("asset: required property is missing");
    if (!is(*asset, Want::Object, "asset") || !prop(*asset, "version", Want::String, "asset", true)) return false;
    if ((*asset)["version"].get<std::string>().rfind("2.", 0) != 0)
      return fail("asset.version: '" + (*asset)["version"].get<std::string>() + "', only glTF 2.x is supported");

    for (const char* key : {"extensionsUsed", "extensionsRequired"}) {
      auto it = doc.find(key);
      if (it == doc.end()) continue;
      if (!is(*it, Want::Array, key)) return false;
      std::set<std::string> seen;
      for (size_t i = 0; i < it->size(); ++i) {
        std::string ew = std::string(key) + "[" + std::to_string(i) + "]";
        if (!is((*it)[i], Want::String, ew)) return false;
        if (!seen.insert((*it)[i].get<std::string>()).second) w.add(ew + ": listed twice");
      }
    }
    std::set<std::string> used;
    if (doc.contains("extensionsUsed"))
      for (auto& e : doc["extensionsUsed"]) used.insert(e.get<std::string>());
    if (doc.contains("extensionsRequired"))
      for (size_t i = 0; i < doc["extensionsRequired"].size(); ++i)
        if (!used.count(doc["extensionsRequired"][i].get<std::string>()))
          w.add("extensionsRequired[" + std::to_string(i) + "]: not listed in extensionsUsed");
    if (used.count("KHR_mesh_quantization") &&
        (!doc.contains("extensionsRequired") ||
         std::find(doc["extensionsRequired"].begin(), doc["extensionsRequired"].end(), "KHR_mesh_quantization") ==
             doc["extensionsRequired"].end()))
      for (size_t i = 0; i < doc["extensionsUsed"].size(); ++i)
        if (doc["extensionsUsed"][i] == "KHR_mesh_quantization")
          w.add("extensionsUsed[" + std::to_string(i) + "]: KHR_mesh_quantization must also be in extensionsRequired");

    bool ok =
        objects(doc, "buffers", "", false,
                [&](json& b, const std::string& bw, size_t i) {
                  if (!prop(b, "byteLength", Want::Integer, bw, true)) return false;
                  if (b["byteLength"].get<int64_t>() < 1) return fail(bw + ".byteLength: must be at least 1");
                  if (!uri(b, bw, true)) return false;
                  if (!b.contains("uri")) {
                    if (glb && i == 0) {
                      if (!glb->hasBin) return fail(bw + ": no uri, and the GLB has no BIN chunk");
                      uint64_t len = static_cast<uint64_t>(b["byteLength"].get<int64_t>());
                      if (len > glb->binLength)
                        return fail(bw + ".byteLength: " + std::to_string(len) + " is more than the GLB's BIN chunk (" +
                                    std::to_string(glb->binLength) + " bytes)");
                      if (glb->binLength > len + 3) {
                        // Some exporters (a widely used VRM one) declare less than they write and
                        // point bufferViews into the rest; three.js and Godot read the whole chunk,
                        // and so does skinlab. Views past the chunk are still refused.
                        w.add(bw + ".byteLength: " + std::to_string(len) + ", but the BIN chunk has " +
                              std::to_string(glb->binLength) + " bytes; all " + std::to_string(glb->binLength) +
                              " are read, as three.js and Godot do");
                        b["byteLength"] = glb->binLength;
                        changed = true;
                      }
                    } else {
                      // A placeholder (glTF allows it; tinygltf does not): zeros stand in for its
                      // data. An EXT_meshopt_compression fallback is one by design: the decoder
                      // fills it. tinygltf gets one byte, the importer makes it the real length.
                      const uint64_t n = static_cast<uint64_t>(b["byteLength"].get<int64_t>());
                      auto ext = b.find("extensions");
                      bool fallback = false;
                      if (ext != b.end() && ext->is_object()) {
                        auto mo = ext->find("EXT_meshopt_compression");
                        if (mo != ext->end() && mo->is_object()) {
                          auto f = mo->find("fallback");
                          fallback = f != mo->end() && f->is_boolean() && f->get<bool>();
                        }
                      }
                      uint64_t& total = fallback ? fallbackBytes : placeholderBytes;
                      if (n > (fallback ? kMaxFallbackBytes : kMaxPlaceholderBytes) - total)
                        return fail(bw + ": no uri, and " + std::to_string(n) + " bytes (with the file's other " +
                                    std::string(fallback ? "meshopt fallback" : "placeholder") +
                                    " buffers) is too large for a buffer of zeros");
                      total += n;
                      fixups.placeholders.push_back({i, n});
                      b["uri"] = "data:application/octet-stream;base64,AA==";
                      b["byteLength"] = 1;
                      changed = true;
                      if (!fallback) w.add(bw + ": no uri (a placeholder buffer; it reads as zeros)");
                    }
                  }
                  return true;
                }) &&
        objects(doc, "bufferViews", "", false,
                [&](json& v, const std::string& vw, size_t) {
                  if (!prop(v, "buffer", Want::Integer, vw, true) || !prop(v, "byteLength", Want::Integer, vw, true) ||
                      !prop(v, "byteOffset", Want::Integer, vw, false) ||
                      !prop(v, "byteStride", Want::Integer, vw, false) || !prop(v, "target", Want::Integer, vw, false) ||
                      !ref(v, "buffer", "buffers", vw))
                    return false;
                  if (v.contains("byteStride")) {
                    int64_t s = v["byteStride"].get<int64_t>();
                    if (s < 4 || s > 252 || s % 4)
                      return fail(vw + ".byteStride: " + std::to_string(s) + " is not a multiple of 4 in [4, 252]");
                    if (s > v["byteLength"].get<int64_t>())
                      w.add(vw + ".byteStride: " + std::to_string(s) + " is larger than byteLength");
                    if (v.value("target", 0) == 34963) w.add(vw + ".byteStride: an index buffer view cannot have a stride");
                  }
                  return true;
                }) &&
        objects(doc, "accessors", "", false,
                [&](json& a, const std::string& aw, size_t) {
                  if (!prop(a, "componentType", Want::Integer, aw, true) || !prop(a, "count", Want::Integer, aw, true) ||
                      !prop(a, "type", Want::String, aw, true) || !prop(a, "bufferView", Want::Integer, aw, false) ||
                      !prop(a, "byteOffset", Want::Integer, aw, false) || !prop(a, "min", Want::Array, aw, false) ||
                      !prop(a, "max", Want::Array, aw, false) || !ref(a, "bufferView", "bufferViews", aw))
                    return false;
                  static const std::set<std::string> types = {"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4"};
                  if (!types.count(a["type"].get<std::string>()))
                    return fail(aw + ".type: '" + a["type"].get<std::string>() + "' is not an accessor type");
                  if (a.contains("byteOffset") && !a.contains("bufferView"))
                    w.add(aw + ".byteOffset: given without a bufferView (ignored)");
                  if (a.contains("sparse")) {
                    json& s = a["sparse"];
                    std::string sw = aw + ".sparse";
                    if (!is(s, Want::Object, sw) || !prop(s, "count", Want::Integer, sw, true) ||
                        !prop(s, "indices", Want::Object, sw, true) || !prop(s, "values", Want::Object, sw, true) ||
                        !prop(s["indices"], "bufferView", Want::Integer, sw + ".indices", true) ||
                        !prop(s["indices"], "componentType", Want::Integer, sw + ".indices", true) ||
                        !prop(s["values"], "bufferView", Want::Integer, sw + ".values", true) ||
                        !ref(s["indices"], "bufferView", "bufferViews", sw + ".indices") ||
                        !ref(s["values"], "bufferView", "bufferViews", sw + ".values"))
                      return false;
                  }
                  return true;
                }) &&
        objects(doc, "images", "", false,
                [&](json& im, const std::string& iw, size_t) {
                  if (!prop(im, "bufferView", Want::Integer, iw, false) || !prop(im, "mimeType", Want::String, iw, false))
                    return false;
                  if (im.contains("uri") == im.contains("bufferView"))
                    return fail(iw + ": needs exactly one of uri and bufferView");
                  if (im.contains("bufferView") && !im.contains("mimeType"))
                    w.add(iw + ": mimeType is required with bufferView");
                  if (im.contains("mimeType") && im["mimeType"] != "image/png" && im["mimeType"] != "image/jpeg" &&
                      !(im["mimeType"] == "image/webp" && webpDeclared()))
                    w.add(iw + ".mimeType: '" + im["mimeType"].get<std::string>() + "' is not image/png or image/jpeg" +
                          (im["mimeType"] == "image/webp" ? " (image/webp needs EXT_texture_webp in extensionsUsed)" : ""));
                  return ref(im, "bufferView", "bufferViews", iw) && uri(im, iw, false);
                }) &&
        objects(doc, "textures", "", false,
                [&](json& t, const std::string& tw, size_t) {
                  return prop(t, "source", Want::Integer, tw, false) && prop(t, "sampler", Want::Integer, tw, false);
                }) &&
        objects(doc, "samplers", "", false, [&](json&, const std::string&, size_t) { return true; }) &&
        objects(doc, "materials", "", false, [&](json&, const std::string&, size_t) { return true; }) &&
        objects(doc, "cameras", "", false, [&](json&, const std::string&, size_t) { return true; }) &&
        objects(doc, "meshes", "", false,
                [&](json& m, const std::string& mw, size_t meshIndex) {
                  return objects(m, "primitives", mw, true, [&](json& p, const std::string& pw, size_t primitiveIndex) {
                    if (!prop(p, "attributes", Want::Object, pw, true) || !prop(p, "indices", Want::Integer, pw, false) ||
                        !prop(p, "material", Want::Integer, pw, false) || !prop(p, "mode", Want::Integer, pw, false) ||
                        !ref(p, "indices", "accessors", pw))
                      return false;
                    for (auto& [name, acc] : p["attributes"].items())
                      if (!is(acc, Want::Integer, pw + ".attributes." + name) ||
                          !ref(p["attributes"], name.c_str(), "accessors", pw + ".attributes"))
                        return false;
                    if (p.contains("indices")) {
                      // tinygltf requires index data in a bufferView (glTF allows zeros + sparse).
                      const int64_t ia = p["indices"].get<int64_t>();
                      json& a = doc["accessors"][ia];
                      auto ext = p.find("extensions");
                      if (!a.contains("bufferView") && ext != p.end() && ext->is_object() &&
                          ext->contains("KHR_draco_mesh_compression")) {
                        // Draco fills it: out of tinygltf's sight until the decoder puts it back.
                        fixups.dracoIndices.push_back({meshIndex, primitiveIndex, static_cast<int>(ia)});
                        p.erase("indices");
                        changed = true;
                        return true;
                      }
                      if (!a.contains("bufferView"))
                        return fail(pw + ".indices: accessor " + std::to_string(p["indices"].get<int64_t>()) +
                                    " has no bufferView (index data without a bufferView is not supported)");
                    }
                    return true;
                  });
                }) &&
        objects(doc, "skins", "", false,
                [&](json& s, const std::string& sw, size_t) {
                  return intArray(s, "joints", sw, true) && prop(s, "skeleton", Want::Integer, sw, false) &&
                         prop(s, "inverseBindMatrices", Want::Integer, sw, false);
                }) &&
        objects(doc, "nodes", "", false,
                [&](json& n, const std::string& nw, size_t) {
                  if (!intArray(n, "children", nw, false) || !prop(n, "mesh", Want::Integer, nw, false) ||
                      !prop(n, "skin", Want::Integer, nw, false) || !prop(n, "camera", Want::Integer, nw, false) ||
                      !ref(n, "camera", "cameras", nw))
                    return false;
                  for (const char* k : {"translation", "rotation", "scale", "matrix", "weights"}) {
                    if (!n.contains(k)) continue;
                    if (!is(n[k], Want::Array, nw + "." + k)) return false;
                    for (auto& x : n[k])
                      if (!is(x, Want::Number, nw + "." + k)) return false;
                  }
                  if (n.contains("matrix") && (n.contains("translation") || n.contains("rotation") || n.contains("scale")))
                    w.add(nw + ": has both matrix and translation/rotation/scale (the matrix is used)");
                  if (n.contains("weights") && !n.contains("mesh")) w.add(nw + ".weights: the node has no mesh");
                  return true;
                }) &&
        objects(doc, "scenes", "", false,
                [&](json& s, const std::string& sw, size_t) { return intArray(s, "nodes", sw, false); }) &&
        objects(doc, "animations", "", false, [&](json& a, const std::string& aw, size_t) {
          return objects(a, "channels", aw, true,
                         [&](json& c, const std::string& cw, size_t) {
                           return prop(c, "sampler", Want::Integer, cw, true) &&
                                  prop(c, "target", Want::Object, cw, true) &&
                                  prop(c["target"], "path", Want::String, cw + ".target", true) &&
                                  prop(c["target"], "node", Want::Integer, cw + ".target", false);
                         }) &&
                 objects(a, "samplers", aw, true, [&](json& s, const std::string& sw, size_t) {
                   return prop(s, "input", Want::Integer, sw, true) && prop(s, "output", Want::Integer, sw, true) &&
                          prop(s, "interpolation", Want::String, sw, false);
                 });
        });
    if (!ok) return false;
    if (doc.contains("scene") && (!is(doc["scene"], Want::Integer, "scene") || !ref(doc, "scene", "scenes", "")))
      return false;
    checkExtensionDeclarations(doc, "", used);
    return true;
  }

  // Every `extensions` object names only extensions the file declares in extensionsUsed.
  void checkExtensionDeclarations(const json& v, const std::string& where, const std::set<std::string>& used) {
    if (v.is_object()) {
      for (auto& [key, value] : v.items()) {
        std::string kw = where.empty() ? key : where + "." + key;
        if (key == "extensions" && value.is_object()) {
          for (auto& [name, ext] : value.items())
            if (!used.count(name)) w.add(kw + "." + name + ": not declared in extensionsUsed");
        } else if (key != "extras") {
          checkExtensionDeclarations(value, kw, used);
        }
      }
    } else if (v.is_array()) {
      for (size_t i = 0; i < v.size(); ++i)
        checkExtensionDeclarations(v[i], where + "[" + std::to_string(i) + "]", used);
    }
  }
};

}  // namespace

std::string checkDocument(std::vector<unsigned char>& bytes, bool binary, const ResourceRoot& root,
                          Warnings& warnings, ParseFixups& fixups) {
  Glb glb;
  if (binary)
    if (auto e = parseGlb(bytes, glb, warnings); !e.empty()) return e;
  const unsigned char* text = binary ? bytes.data() + glb.jsonOffset : bytes.data();
  const size_t length = binary ? glb.jsonLength : bytes.size();
  // nlohmann and tinygltf both recurse over nesting (tinygltf copies `extras` recursively), so
  // a file of a million '[' would overflow the stack: bound the depth before parsing.
  if (size_t depth = nestingDepth(text, length); depth > kMaxNesting)
    return "invalid JSON: nested " + std::to_string(depth) + " levels deep (at most " + std::to_string(kMaxNesting) +
           " allowed)";
  json doc;
  try {
    doc = json::parse(text, text + length);
  } catch (const json::exception& e) {
    // nlohmann's message carries the byte position ("at line 3, column 7").
    std::string what = e.what();
    auto p = what.find("] ");
    return "invalid JSON: " + (p == std::string::npos ? what : what.substr(p + 2));
  }
  Checker c{doc, root, warnings, fixups};
  if (!c.run(binary ? &glb : nullptr)) return c.error;
  if (!c.changed) return {};
  std::string out = doc.dump();
  if (!binary) {
    bytes.assign(out.begin(), out.end());
    return {};
  }
  while (out.size() % 4) out += ' ';
  std::vector<unsigned char> g(bytes.begin(), bytes.begin() + 12);
  put32(g, static_cast<uint32_t>(out.size()));
  put32(g, kChunkJson);
  g.insert(g.end(), out.begin(), out.end());
  g.insert(g.end(), bytes.begin() + glb.jsonOffset + glb.jsonLength, bytes.end());  // BIN and later chunks as they were
  uint32_t total = static_cast<uint32_t>(g.size());
  std::memcpy(&g[8], &total, 4);
  bytes.swap(g);
  return {};
}

}  // namespace skin::gltf
