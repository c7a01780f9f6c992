#include "core/gltf/validate.h"

#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <tiny_gltf.h>

#include "core/gltf/accessor_reader.h"
#include "core/gltf/validate_data.h"
#include "core/model.h"

namespace skin::gltf {
namespace {

std::string at(const char* array, size_t i) { return std::string(array) + "[" + std::to_string(i) + "]"; }

struct Checker {
  const tinygltf::Model& m;
  Warnings& warnings;
  std::string error;

  bool fail(std::string e) {
    if (error.empty()) error = std::move(e);
    return false;
  }
  void warn(std::string w) { warnings.add(std::move(w)); }

  bool index(const std::string& where, int i, size_t size, const char* what, bool optional = true) {
    if (optional && i == -1) return true;
    if (i < 0 || static_cast<size_t>(i) >= size)
      return fail(where + ": " + what + " " + std::to_string(i) + " does not exist (the file has " +
                  std::to_string(size) + " " + what + (size == 1 ? "" : "s") + ")");
    return true;
  }

  bool accessor(const std::string& where, int i) {
    if (!index(where, i, m.accessors.size(), "accessor", false)) return false;
    if (auto e = checkAccessor(m, i); !e.empty()) return fail(where + ": " + e);
    return true;
  }

  bool finite(const std::vector<double>& v) {
    for (double d : v)
      if (!std::isfinite(d)) return false;
    return true;
  }

  bool sparseIncreasing(int index) {
    std::vector<uint32_t> idx;
    const auto& s = m.accessors[index].sparse;
    const auto& bv = m.bufferViews[s.indices.bufferView];
    const unsigned char* p = m.buffers[bv.buffer].data.data() + bv.byteOffset + s.indices.byteOffset;
    const int cb = componentBytes(s.indices.componentType);
    uint32_t prev = 0;
    for (int k = 0; k < s.count; ++k) {
      uint32_t v = 0;
      std::memcpy(&v, p + uint64_t(k) * cb, cb);  // little-endian: the low bytes come first
      if (k > 0 && v <= prev) return false;
      prev = v;
    }
    return true;
  }

  // ---- buffers and views
  bool buffers() {
    for (size_t i = 0; i < m.buffers.size(); ++i) {
      // tinygltf fills data from the uri / GLB chunk and checks byteLength against it.
      if (m.buffers[i].data.empty()) return fail(at("buffers", i) + ": no data");
    }
    for (size_t i = 0; i < m.bufferViews.size(); ++i) {
      const auto& v = m.bufferViews[i];
      std::string w = at("bufferViews", i);
      if (!index(w + ".buffer", v.buffer, m.buffers.size(), "buffer", false)) return false;
      if (v.byteLength == 0) return fail(w + ": byteLength is 0");
      uint64_t cap = m.buffers[v.buffer].data.size();
      if (v.byteOffset > cap || v.byteLength > cap - v.byteOffset)
        return fail(w + ": bytes " + std::to_string(v.byteOffset) + ".." +
                    std::to_string(uint64_t(v.byteOffset) + v.byteLength) + " run past the end of buffers[" +
                    std::to_string(v.buffer) + "] (" + std::to_string(cap) + " bytes)");
      if (v.byteStride != 0 && (v.byteStride < 4 || v.byteStride > 252 || v.byteStride % 4 != 0))
        warn(w + ": byteStride " + std::to_string(v.byteStride) + " is not a multiple of 4 in [4, 252]");
    }
    for (size_t i = 0; i < m.accessors.size(); ++i) {
      if (auto e = checkAccessor(m, static_cast<int>(i)); !e.empty()) return fail(e);
      const auto& a = m.accessors[i];
      if (a.sparse.isSparse && !sparseIncreasing(static_cast<int>(i)))
        warn(at("accessors", i) + ".sparse.indices: not strictly increasing (later entries win)");
      if (a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
                           a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
        warn(at("accessors", i) + ": normalized is only allowed for 8- and 16-bit integers (ignored)");
      if (a.bufferView >= 0 && componentBytes(a.componentType) &&
          (a.byteOffset % componentBytes(a.componentType) ||
           (m.bufferViews[a.bufferView].byteOffset + a.byteOffset) % componentBytes(a.componentType)))
        warn(at("accessors", i) + ": byteOffset is not a multiple of the component size (read unaligned)");
    }
    return true;
  }

  // ---- scenes and nodes
  bool nodes() {
    const size_t n = m.nodes.size();
    std::vector<int> parent(n, -1);
    for (size_t i = 0; i < n; ++i) {
      const auto& nd = m.nodes[i];
      std::string w = at("nodes", i);
      for (size_t c = 0; c < nd.children.size(); ++c) {
        int ch = nd.children[c];
        std::string cw = w + ".children[" + std::to_string(c) + "]";
        if (!index(cw, ch, n, "node", false)) return false;
        if (static_cast<size_t>(ch) == i) return fail(cw + ": node " + std::to_string(ch) + " is its own child");
        if (parent[ch] != -1)
          return fail(cw + ": node " + std::to_string(ch) + " already has parent nodes[" + std::to_string(parent[ch]) +
                      "] (a node may have one parent only)");
        parent[ch] = static_cast<int>(i);
      }
      if (!index(w + ".mesh", nd.mesh, m.meshes.size(), "mesh")) return false;
      if (!index(w + ".skin", nd.skin, m.skins.size(), "skin")) return false;
      if (nd.skin >= 0 && nd.mesh < 0) warn(w + ": has a skin but no mesh (skin ignored)");
      auto len = [&](const std::vector<double>& v, size_t want, const char* name) {
        if (!v.empty() && v.size() != want)
          return fail(w + "." + name + ": " + std::to_string(v.size()) + " numbers, " + std::to_string(want) +
                      " expected");
        if (!finite(v)) return fail(w + "." + name + ": not a finite number");
        return true;
      };
      if (!len(nd.translation, 3, "translation") || !len(nd.rotation, 4, "rotation") || !len(nd.scale, 3, "scale") ||
          !len(nd.matrix, 16, "matrix"))
        return false;
      if (!nd.matrix.empty() && (!nd.translation.empty() || !nd.rotation.empty() || !nd.scale.empty()))
        warn(w + ": has both matrix and translation/rotation/scale (the matrix is used)");
      if (nd.rotation.size() == 4) {
        double l = std::sqrt(nd.rotation[0] * nd.rotation[0] + nd.rotation[1] * nd.rotation[1] +
                             nd.rotation[2] * nd.rotation[2] + nd.rotation[3] * nd.rotation[3]);
        if (std::abs(l - 1.0) > 1e-3) warn(w + ".rotation: not a unit quaternion (length " + std::to_string(l) + ", normalized)");
      }
      if (nd.mesh >= 0 && !nd.weights.empty()) {
        size_t targets = m.meshes[nd.mesh].primitives.empty() ? 0 : m.meshes[nd.mesh].primitives[0].targets.size();
        if (nd.weights.size() != targets)
          warn(w + ".weights: " + std::to_string(nd.weights.size()) + " weights for " + std::to_string(targets) +
               " morph targets (extra ignored, missing are 0)");
      }
    }
    // Cycles: with one parent per node, a cycle is a loop of parent links. Each node is walked
    // once (0 unseen, 1 on the current walk, 2 known to reach a root), so a deep chain stays linear.
    std::vector<char> state(n, 0);
    std::vector<int> walk;
    for (size_t i = 0; i < n; ++i) {
      walk.clear();
      int p = static_cast<int>(i);
      while (p != -1 && state[p] == 0) {
        state[p] = 1;
        walk.push_back(p);
        p = parent[p];
      }
      if (p != -1 && state[p] == 1)
        return fail(at("nodes", p) + ": the node hierarchy has a cycle through this node");
      for (int q : walk) state[q] = 2;
    }
    if (!index("scene", m.defaultScene, m.scenes.size(), "scene")) return false;
    for (size_t s = 0; s < m.scenes.size(); ++s) {
      if (m.scenes[s].nodes.empty()) warn(at("scenes", s) + ".nodes: empty (the scene shows nothing)");
      for (size_t k = 0; k < m.scenes[s].nodes.size(); ++k) {
        std::string w = at("scenes", s) + ".nodes[" + std::to_string(k) + "]";
        int nd = m.scenes[s].nodes[k];
        if (!index(w, nd, n, "node", false)) return false;
        if (parent[nd] != -1)
          warn(w + ": node " + std::to_string(nd) + " is not a root (its parent is nodes[" + std::to_string(parent[nd]) +
               "]; it is drawn through its parent)");
      }
    }
    return true;
  }

  // ---- meshes
  static bool floatOrNorm(const tinygltf::Accessor& a, bool allowByte, bool allowShort) {
    if (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) return true;
    if (!a.normalized) return false;
    if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || a.componentType == TINYGLTF_COMPONENT_TYPE_BYTE)
      return allowByte;
    if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT || a.componentType == TINYGLTF_COMPONENT_TYPE_SHORT)
      return allowShort;
    return false;
  }

  bool quantized() const {
    for (const auto& e : m.extensionsUsed)
      if (e == "KHR_mesh_quantization") return true;
    return false;
  }

  // Format rules of glTF 2.0 (and KHR_mesh_quantization where the file declares it).
  bool attributeFormat(const std::string& where, const std::string& name, int acc) {
    const auto& a = m.accessors[acc];
    auto bad = [&](const char* want) {
      return fail(where + ": accessor " + std::to_string(acc) + " is " + typeName(a.type) + " " +
                  componentTypeName(a.componentType) + (a.normalized ? " normalized" : "") + ", " + name +
                  " must be " + want);
    };
    const bool q = quantized();
    auto anyNumeric = [&] { return a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT; };
    if (name == "POSITION") {
      if (a.type != TINYGLTF_TYPE_VEC3 || !(a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT || (q && anyNumeric())))
        return bad("VEC3 FLOAT");
    } else if (name == "NORMAL") {
      if (a.type != TINYGLTF_TYPE_VEC3 || !(a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT || (q && a.normalized)))
        return bad("VEC3 FLOAT");
    } else if (name == "TANGENT") {
      if (a.type != TINYGLTF_TYPE_VEC4 || !(a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT || (q && a.normalized)))
        return bad("VEC4 FLOAT");
    } else if (name.rfind("TEXCOORD_", 0) == 0) {
      if (a.type != TINYGLTF_TYPE_VEC2 || !(floatOrNorm(a, true, true) || (q && anyNumeric())))
        return bad("VEC2 FLOAT or normalized UNSIGNED_BYTE/UNSIGNED_SHORT");
    } else if (name.rfind("COLOR_", 0) == 0) {
      if ((a.type != TINYGLTF_TYPE_VEC3 && a.type != TINYGLTF_TYPE_VEC4) || !floatOrNorm(a, true, true))
        return bad("VEC3/VEC4 FLOAT or normalized UNSIGNED_BYTE/UNSIGNED_SHORT");
    } else if (name.rfind("JOINTS_", 0) == 0) {
      if (a.type != TINYGLTF_TYPE_VEC4 || a.normalized ||
          (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
           a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT))
        return bad("VEC4 UNSIGNED_BYTE or UNSIGNED_SHORT (not normalized)");
    } else if (name.rfind("WEIGHTS_", 0) == 0) {
      if (a.type != TINYGLTF_TYPE_VEC4 ||
          !(a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
            (a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                              a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT))))
        return bad("VEC4 FLOAT or normalized UNSIGNED_BYTE/UNSIGNED_SHORT");
    } else if (name[0] == '_') {
      if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        warn(where + ": accessor " + std::to_string(acc) + " is UNSIGNED_INT, which vertex attributes cannot use (ignored)");
    } else {
      warn(where + ": unknown attribute semantic " + name + " (ignored)");
    }
    return true;
  }

  bool meshes() {
    for (size_t mi = 0; mi < m.meshes.size(); ++mi) {
      const auto& mesh = m.meshes[mi];
      std::string mw = at("meshes", mi);
      if (mesh.primitives.empty()) return fail(mw + ".primitives: empty");
      size_t targets0 = mesh.primitives[0].targets.size();
      for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
        const auto& p = mesh.primitives[pi];
        std::string pw = mw + ".primitives[" + std::to_string(pi) + "]";
        if (p.mode < 0 || p.mode > 6) return fail(pw + ".mode: " + std::to_string(p.mode) + " is not a primitive mode");
        if (!index(pw + ".material", p.material, m.materials.size(), "material")) return false;
        if (!p.attributes.count("POSITION")) {
          // Legal (an extension may supply positions); nothing skinlab can draw.
          warn(pw + ".attributes: no POSITION (primitive skipped)");
          continue;
        }
        size_t count = 0;
        for (const auto& [name, acc] : p.attributes) {
          std::string aw = pw + ".attributes." + name;
          if (!accessor(aw, acc) || !attributeFormat(aw, name, acc)) return false;
          if (m.accessors[acc].bufferView >= 0 && m.bufferViews[m.accessors[acc].bufferView].target ==
                                                       TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER)
            warn(aw + ": its bufferView is marked as an index buffer");
          if (count == 0) count = m.accessors[acc].count;
          if (m.accessors[acc].count != count)
            return fail(aw + ": accessor " + std::to_string(acc) + " has " + std::to_string(m.accessors[acc].count) +
                        " elements, other attributes of this primitive have " + std::to_string(count));
        }
        // JOINTS_n and WEIGHTS_n come in pairs, numbered from 0 without gaps.
        for (int set = 0;; ++set) {
          bool j = p.attributes.count("JOINTS_" + std::to_string(set)) > 0;
          bool w = p.attributes.count("WEIGHTS_" + std::to_string(set)) > 0;
          if (j != w)
            return fail(pw + ".attributes: JOINTS_" + std::to_string(set) + " and WEIGHTS_" + std::to_string(set) +
                        " must both be present");
          if (!j) {
            for (const auto& [name, acc] : p.attributes)
              if ((name.rfind("JOINTS_", 0) == 0 || name.rfind("WEIGHTS_", 0) == 0) &&
                  std::stoi("0" + name.substr(name.find('_') + 1)) > set)
                return fail(pw + ".attributes." + name + ": skin attribute sets must be numbered without gaps");
            break;
          }
        }
        if (p.indices >= 0) {
          std::string iw = pw + ".indices";
          if (!accessor(iw, p.indices)) return false;
          const auto& a = m.accessors[p.indices];
          if (a.type != TINYGLTF_TYPE_SCALAR || a.normalized ||
              (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
               a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
               a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
            return fail(iw + ": accessor " + std::to_string(p.indices) + " is " + typeName(a.type) + " " +
                        componentTypeName(a.componentType) +
                        ", indices must be SCALAR UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
          if (a.bufferView >= 0 && m.bufferViews[a.bufferView].byteStride != 0)
            warn(iw + ": the index bufferView has a byteStride (not allowed for indices)");
        }
        if (p.targets.size() != targets0)
          return fail(pw + ".targets: " + std::to_string(p.targets.size()) + " morph targets, primitives[0] has " +
                      std::to_string(targets0) + " (all primitives of a mesh need the same number)");
        for (size_t t = 0; t < p.targets.size(); ++t)
          for (const auto& [name, acc] : p.targets[t]) {
            std::string tw = pw + ".targets[" + std::to_string(t) + "]." + name;
            if (!accessor(tw, acc)) return false;
            const auto& a = m.accessors[acc];
            if (a.count != count)
              return fail(tw + ": accessor " + std::to_string(acc) + " has " + std::to_string(a.count) +
                          " elements, the primitive has " + std::to_string(count) + " vertices");
            if (name == "POSITION" || name == "NORMAL" || name == "TANGENT") {
              if (a.type != TINYGLTF_TYPE_VEC3 || !(a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT || quantized()))
                return fail(tw + ": accessor " + std::to_string(acc) + " must be VEC3 FLOAT");
              if (!p.attributes.count(name)) warn(tw + ": the primitive has no base " + name + " (target ignored)");
            }
          }
      }
      if (!mesh.weights.empty() && mesh.weights.size() != targets0)
        warn(mw + ".weights: " + std::to_string(mesh.weights.size()) + " weights for " + std::to_string(targets0) +
             " morph targets");
    }
    return true;
  }

  // ---- skins
  bool skins() {
    for (size_t si = 0; si < m.skins.size(); ++si) {
      const auto& s = m.skins[si];
      std::string w = at("skins", si);
      if (s.joints.empty()) return fail(w + ".joints: empty");
      if (s.joints.size() >= kFollowRoot)
        return fail(w + ".joints: " + std::to_string(s.joints.size()) + " joints, skinlab supports at most " +
                    std::to_string(kFollowRoot - 1));
      std::set<int> seen;
      for (size_t j = 0; j < s.joints.size(); ++j) {
        if (!index(w + ".joints[" + std::to_string(j) + "]", s.joints[j], m.nodes.size(), "node", false)) return false;
        if (!seen.insert(s.joints[j]).second)
          return fail(w + ".joints[" + std::to_string(j) + "]: node " + std::to_string(s.joints[j]) + " is listed twice");
      }
      if (!index(w + ".skeleton", s.skeleton, m.nodes.size(), "node")) return false;
      if (s.inverseBindMatrices >= 0) {
        std::string iw = w + ".inverseBindMatrices";
        if (!accessor(iw, s.inverseBindMatrices)) return false;
        const auto& a = m.accessors[s.inverseBindMatrices];
        if (a.type != TINYGLTF_TYPE_MAT4 || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
          return fail(iw + ": accessor " + std::to_string(s.inverseBindMatrices) + " is " + typeName(a.type) + " " +
                      componentTypeName(a.componentType) + ", inverse bind matrices must be MAT4 FLOAT");
        if (a.count < s.joints.size())
          return fail(iw + ": accessor " + std::to_string(s.inverseBindMatrices) + " has " + std::to_string(a.count) +
                      " matri" + (a.count == 1 ? "x" : "ces") + ", the skin has " + std::to_string(s.joints.size()) +
                      " joints");
        if (a.count > s.joints.size())
          warn(iw + ": accessor " + std::to_string(s.inverseBindMatrices) + " has " + std::to_string(a.count) +
               " matrices for " + std::to_string(s.joints.size()) + " joints (extra ignored)");
        if (a.bufferView >= 0 && m.bufferViews[a.bufferView].byteStride != 0 &&
            m.bufferViews[a.bufferView].byteStride != 64)
          warn(iw + ": bufferView has a byteStride (not allowed for inverse bind matrices)");
      }
    }
    return true;
  }

  // ---- animations
  bool animations() {
    for (size_t ai = 0; ai < m.animations.size(); ++ai) {
      const auto& an = m.animations[ai];
      std::string w = at("animations", ai);
      if (an.channels.empty()) warn(w + ".channels: empty (the animation does nothing)");
      for (size_t si = 0; si < an.samplers.size(); ++si) {
        const auto& s = an.samplers[si];
        std::string sw = w + ".samplers[" + std::to_string(si) + "]";
        if (!accessor(sw + ".input", s.input) || !accessor(sw + ".output", s.output)) return false;
        const auto& in = m.accessors[s.input];
        if (in.type != TINYGLTF_TYPE_SCALAR || in.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
          return fail(sw + ".input: accessor " + std::to_string(s.input) + " must be SCALAR FLOAT (key times)");
        if (s.interpolation != "LINEAR" && s.interpolation != "STEP" && s.interpolation != "CUBICSPLINE")
          return fail(sw + ".interpolation: '" + s.interpolation + "' is not LINEAR, STEP or CUBICSPLINE");
        if (s.interpolation == "CUBICSPLINE" && in.count < 2)
          warn(sw + ": CUBICSPLINE with a single key");
      }
      std::set<std::pair<int, std::string>> targets;
      for (size_t ci = 0; ci < an.channels.size(); ++ci) {
        const auto& c = an.channels[ci];
        std::string cw = w + ".channels[" + std::to_string(ci) + "]";
        if (!index(cw + ".sampler", c.sampler, an.samplers.size(), "sampler", false)) return false;
        if (c.target_node < 0) {
          warn(cw + ".target: no node (channel ignored)");
          continue;
        }
        if (!index(cw + ".target.node", c.target_node, m.nodes.size(), "node", false)) return false;
        const auto& path = c.target_path;
        if (path != "translation" && path != "rotation" && path != "scale" && path != "weights")
          return fail(cw + ".target.path: '" + path + "' is not translation, rotation, scale or weights");
        if (!targets.insert({c.target_node, path}).second)
          warn(cw + ": another channel of this animation already targets node " + std::to_string(c.target_node) + " " +
               path + " (the later one wins)");
        const auto& nd = m.nodes[c.target_node];
        if (!nd.matrix.empty() && path != "weights")
          warn(cw + ": targets nodes[" + std::to_string(c.target_node) +
               "], which uses 'matrix' (the matrix is decomposed into TRS to animate it)");
        const auto& s = an.samplers[c.sampler];
        const auto& out = m.accessors[s.output];
        const auto& in = m.accessors[s.input];
        size_t width = 1;
        std::string ow = w + ".samplers[" + std::to_string(c.sampler) + "].output";
        if (path == "translation" || path == "scale") {
          if (out.type != TINYGLTF_TYPE_VEC3 || out.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
            return fail(ow + ": accessor " + std::to_string(s.output) + " must be VEC3 FLOAT for " + path);
        } else if (path == "rotation") {
          if (out.type != TINYGLTF_TYPE_VEC4 || !floatOrNorm(out, true, true))
            return fail(ow + ": accessor " + std::to_string(s.output) +
                        " must be VEC4 FLOAT or normalized BYTE/SHORT for rotation");
        } else {
          if (nd.mesh < 0 || m.meshes[nd.mesh].primitives[0].targets.empty())
            return fail(cw + ": animates the morph weights of nodes[" + std::to_string(c.target_node) +
                        "], which has no morph targets");
          if (out.type != TINYGLTF_TYPE_SCALAR || !floatOrNorm(out, true, true))
            return fail(ow + ": accessor " + std::to_string(s.output) + " must be SCALAR FLOAT for weights");
          width = m.meshes[nd.mesh].primitives[0].targets.size();
        }
        size_t keysOut = (s.interpolation == "CUBICSPLINE" ? 3 : 1) * width * in.count;
        if (out.count != keysOut)
          return fail(ow + ": accessor " + std::to_string(s.output) + " has " + std::to_string(out.count) +
                      " elements, " + std::to_string(keysOut) + " expected for " + std::to_string(in.count) + " keys");
      }
    }
    return true;
  }

  bool materialsAndTextures() {
    for (size_t i = 0; i < m.textures.size(); ++i) {
      if (!index(at("textures", i) + ".source", m.textures[i].source, m.images.size(), "image")) return false;
      if (!index(at("textures", i) + ".sampler", m.textures[i].sampler, m.samplers.size(), "sampler")) return false;
    }
    for (size_t i = 0; i < m.images.size(); ++i)
      if (!index(at("images", i) + ".bufferView", m.images[i].bufferView, m.bufferViews.size(), "bufferView"))
        return false;
    for (size_t i = 0; i < m.materials.size(); ++i) {
      const auto& mat = m.materials[i];
      std::string w = at("materials", i);
      if (!index(w + ".pbrMetallicRoughness.baseColorTexture.index", mat.pbrMetallicRoughness.baseColorTexture.index,
                 m.textures.size(), "texture"))
        return false;
      if (mat.pbrMetallicRoughness.baseColorFactor.size() != 4)
        return fail(w + ".pbrMetallicRoughness.baseColorFactor: 4 numbers expected");
    }
    return true;
  }
};

}  // namespace

std::string validateStructure(const tinygltf::Model& m, Warnings& warnings) {
  Checker c{m, warnings, {}};
  if (c.buffers() && c.nodes() && c.meshes() && c.skins() && c.animations() && c.materialsAndTextures())
    checkData(m, warnings);
  return c.error;
}

}  // namespace skin::gltf
