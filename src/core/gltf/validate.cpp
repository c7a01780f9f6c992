#include "core/gltf/validate.h"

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
      if (int v = m.accessors[acc].bufferView; v >= 0 && viewUse[v] == 3)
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
  if (c.buffers() && c.nodes() && c.meshes() && c.skins() && c.animations() && c.materialsAndTextures()) {
    c.accessorData();
    c.meshData();
    c.animationData();
    c.sceneData();
    c.imageData();
  }
  return c.error;
}

}  // namespace skin::gltf
