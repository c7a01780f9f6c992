#include "core/gltf/import.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <set>
#include <tiny_gltf.h>

#include "core/gltf/accessor_reader.h"
#include "core/gltf/animation_import.h"
#include "core/gltf/decompress.h"
#include "core/gltf/loader_callbacks.h"
#include "core/gltf/materials_import.h"
#include "core/gltf/document_check.h"
#include "core/gltf/safe_fs.h"
#include "core/gltf/validate.h"
#include "core/gltf/vrm.h"
#include "core/rig/pose.h"
#include "core/util/text.h"

namespace skin {
namespace {

namespace fs = std::filesystem;
using gltf::readFloats;
using gltf::readUints;

constexpr uint16_t kUnweighted = kFollowRoot;

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

void splitLines(const std::string& text, const std::string& prefix, Warnings& out) {
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    if (!line.empty()) out.add(prefix + line);
    start = end + 1;
  }
}

template <class T>
std::string where(const char* a, T i) {
  return std::string(a) + "[" + std::to_string(i) + "]";
}

struct Converter {
  const tinygltf::Model& g;
  const std::string file;  // prefix for messages
  Warnings& warnings;
  Model out;
  std::string error;

  void warn(const std::string& w) { warnings.add(file + ": " + w); }
  bool fail(const std::string& e) {
    if (error.empty()) error = file + ": " + e;
    return false;
  }

  // Reads floats; non-finite values (warned about by validation) become 0 so that nothing
  // downstream sees them.
  bool floats(const std::string& w, int acc, std::vector<float>& v) {
    if (auto e = readFloats(g, acc, v); !e.empty()) return fail(w + ": " + e);
    for (float& x : v)
      if (!std::isfinite(x)) x = 0.0f;
    return true;
  }

  bool uints(const std::string& w, int acc, std::vector<uint32_t>& v) {
    if (auto e = readUints(g, acc, v); !e.empty()) return fail(w + ": " + e);
    return true;
  }

  // ---- nodes
  bool nodes() {
    out.nodes.resize(g.nodes.size());
    for (size_t i = 0; i < g.nodes.size(); ++i) {
      const auto& s = g.nodes[i];
      Node& n = out.nodes[i];
      n.name = s.name;
      n.children = s.children;
      n.mesh = s.mesh;
      n.skin = s.mesh >= 0 ? s.skin : -1;
      for (int c : s.children) out.nodes[c].parent = static_cast<int>(i);
      if (s.matrix.size() == 16) {
        glm::mat4 m;
        for (int k = 0; k < 16; ++k) m[k / 4][k % 4] = static_cast<float>(s.matrix[k]);
        n.hadMatrix = true;
        n.restMatrix = m;
        n.rest = decompose(m);
        glm::mat4 back = toMatrix(n.rest);
        float err = 0, mag = 0;
        for (int c = 0; c < 4; ++c) {
          err = std::max(err, glm::length(back[c] - m[c]));
          mag = std::max(mag, glm::length(m[c]));
        }
        if (m[0][3] != 0 || m[1][3] != 0 || m[2][3] != 0 || m[3][3] != 1)
          warn(where("nodes", i) + ".matrix: not an affine transform (the last row is ignored)");
        else if (err > 1e-4f * std::max(1.0f, mag))
          warn(where("nodes", i) + ".matrix: has shear, which TRS cannot hold (posing this node drops the shear)");
      } else {
        if (s.translation.size() == 3)
          n.rest.translation = glm::vec3(s.translation[0], s.translation[1], s.translation[2]);
        if (s.rotation.size() == 4)
          n.rest.rotation = safeNormalize(glm::quat(static_cast<float>(s.rotation[3]), static_cast<float>(s.rotation[0]),
                                                    static_cast<float>(s.rotation[1]), static_cast<float>(s.rotation[2])));
        if (s.scale.size() == 3) n.rest.scale = glm::vec3(s.scale[0], s.scale[1], s.scale[2]);
        n.restMatrix = toMatrix(n.rest);
      }
    }
    // Parents before children: walk every root (nodes without parent) depth first.
    std::vector<int> stack;
    for (size_t i = g.nodes.size(); i-- > 0;)
      if (out.nodes[i].parent < 0) stack.push_back(static_cast<int>(i));
    while (!stack.empty()) {
      int n = stack.back();
      stack.pop_back();
      out.nodeOrder.push_back(n);
      const auto& ch = out.nodes[n].children;
      for (auto it = ch.rbegin(); it != ch.rend(); ++it) stack.push_back(*it);
    }
    return true;
  }

  // ---- meshes
  bool primitive(const std::string& pw, const tinygltf::Primitive& p, Primitive& q) {
    q.mode = static_cast<PrimitiveMode>(p.mode < 0 ? 4 : p.mode);
    q.material = p.material;
    if (!p.attributes.count("POSITION")) return true;  // warned by validation; stays empty
    std::vector<float> v;
    auto vec3s = [&](const char* name, std::vector<glm::vec3>& dst) {
      auto it = p.attributes.find(name);
      if (it == p.attributes.end()) return true;
      if (!floats(pw + ".attributes." + name, it->second, v)) return false;
      dst.resize(v.size() / 3);
      std::memcpy(dst.data(), v.data(), dst.size() * sizeof(glm::vec3));
      return true;
    };
    if (!vec3s("POSITION", q.positions) || !vec3s("NORMAL", q.normals)) return false;
    const size_t n = q.positions.size();
    for (auto& nrm : q.normals) {
      float l = glm::length(nrm);
      nrm = l > 1e-20f ? nrm / l : glm::vec3(0, 0, 1);
    }
    if (auto it = p.attributes.find("TANGENT"); it != p.attributes.end()) {
      if (!floats(pw + ".attributes.TANGENT", it->second, v)) return false;
      q.tangents.resize(n);
      std::memcpy(q.tangents.data(), v.data(), n * sizeof(glm::vec4));
    }
    if (auto it = p.attributes.find("TEXCOORD_0"); it != p.attributes.end()) {
      if (!floats(pw + ".attributes.TEXCOORD_0", it->second, v)) return false;
      q.texcoords.resize(n);
      std::memcpy(q.texcoords.data(), v.data(), n * sizeof(glm::vec2));
    }
    if (p.indices >= 0) {
      std::vector<uint32_t> idx;
      if (!uints(pw + ".indices", p.indices, idx)) return false;
      for (size_t i = 0; i < idx.size(); ++i)
        if (idx[i] >= n)
          return fail(pw + ".indices: index " + std::to_string(i) + " is " + std::to_string(idx[i]) +
                      ", the primitive has " + std::to_string(n) + " vertices");
      q.indices = std::move(idx);
    }
    // Skin attributes: every JOINTS_n/WEIGHTS_n set, 4 slots each.
    int sets = 0;
    while (p.attributes.count("JOINTS_" + std::to_string(sets))) ++sets;
    q.influences = 4 * sets;
    if (sets) {
      q.joints.assign(n * q.influences, 0);
      q.weights.assign(n * q.influences, 0.0f);
      std::vector<uint32_t> j;
      for (int s = 0; s < sets; ++s) {
        std::string js = "JOINTS_" + std::to_string(s), ws = "WEIGHTS_" + std::to_string(s);
        if (!uints(pw + ".attributes." + js, p.attributes.at(js), j) ||
            !floats(pw + ".attributes." + ws, p.attributes.at(ws), v))
          return false;
        for (size_t i = 0; i < n; ++i)
          for (int k = 0; k < 4; ++k) {
            // 0xFFFF is kFollowRoot inside skinlab; no skin can have that many joints anyway.
            if (j[i * 4 + k] >= kFollowRoot && v[i * 4 + k] != 0.0f)
              return fail(pw + ".attributes." + js + ": vertex " + std::to_string(i) + " uses joint " +
                          std::to_string(j[i * 4 + k]) + ", more than any skin has");
            q.joints[i * q.influences + s * 4 + k] = static_cast<uint16_t>(std::min<uint32_t>(j[i * 4 + k], 0xFFFEu));
            q.weights[i * q.influences + s * 4 + k] = v[i * 4 + k];
          }
      }
      normalizeWeights(pw, q);
    }
    for (size_t t = 0; t < p.targets.size(); ++t) {
      MorphTarget mt;
      for (const char* name : {"POSITION", "NORMAL", "TANGENT"}) {
        auto it = p.targets[t].find(name);
        if (it == p.targets[t].end() || !p.attributes.count(name)) continue;
        if (!floats(pw + ".targets[" + std::to_string(t) + "]." + name, it->second, v)) return false;
        std::vector<glm::vec3>& dst = name[0] == 'P' ? mt.positions : name[0] == 'N' ? mt.normals : mt.tangents;
        dst.resize(n);
        std::memcpy(dst.data(), v.data(), n * sizeof(glm::vec3));
      }
      q.targets.push_back(std::move(mt));
    }
    return true;
  }

  // Negative or non-finite weights become 0; rows are renormalised to sum 1; an all-zero row is
  // marked to follow the skeleton root (resolved per skin when the mesh is skinned).
  void normalizeWeights(const std::string& pw, Primitive& q) {
    const int k = q.influences;
    size_t negative = 0, renormalized = 0, zero = 0;
    float worst = 1.0f;
    for (size_t i = 0; i < q.vertexCount(); ++i) {
      float* w = &q.weights[i * k];
      double sum = 0;
      for (int s = 0; s < k; ++s) {
        if (!(w[s] >= 0.0f)) {
          if (w[s] < 0.0f) ++negative;
          w[s] = 0.0f;
        }
        sum += w[s];
      }
      if (sum <= 1e-12) {
        ++zero;
        for (int s = 0; s < k; ++s) w[s] = 0.0f;
        w[0] = 1.0f;
        q.joints[i * k] = kUnweighted;
        continue;
      }
      // glTF allows a tolerance of about 2e-7 per weight; flag only sums clearly off.
      if (std::abs(sum - 1.0) > 2e-3) {
        ++renormalized;
        if (std::abs(sum - 1.0) > std::abs(worst - 1.0)) worst = static_cast<float>(sum);
      }
      // Rows already at 1 within float rounding stay as written, so that weights saved by
      // skinlab (or any tool) load back bit for bit.
      if (std::abs(sum - 1.0) > 1e-6)
        for (int s = 0; s < k; ++s) w[s] = static_cast<float>(w[s] / sum);
    }
    if (negative) warn(pw + ": " + std::to_string(negative) + " negative weights set to 0");
    if (renormalized)
      warn(pw + ": weights of " + std::to_string(renormalized) + " vertices do not sum to 1 (up to " +
           formatG9(worst) + "); renormalized");
    if (zero) warn(pw + ": " + std::to_string(zero) + " vertices have all weights 0; they follow the skeleton root");
  }

  bool meshes() {
    out.meshes.resize(g.meshes.size());
    for (size_t mi = 0; mi < g.meshes.size(); ++mi) {
      const auto& gm = g.meshes[mi];
      Mesh& m = out.meshes[mi];
      m.name = gm.name;
      for (double w : gm.weights) m.defaultWeights.push_back(static_cast<float>(w));
      m.primitives.resize(gm.primitives.size());
      for (size_t pi = 0; pi < gm.primitives.size(); ++pi)
        if (!primitive(where("meshes", mi) + ".primitives[" + std::to_string(pi) + "]", gm.primitives[pi],
                       m.primitives[pi]))
          return false;
      size_t targets = m.primitives.empty() ? 0 : m.primitives[0].targets.size();
      m.defaultWeights.resize(targets, 0.0f);
    }
    for (size_t i = 0; i < g.nodes.size(); ++i) {
      Node& n = out.nodes[i];
      if (n.mesh < 0) continue;
      const Mesh& m = out.meshes[n.mesh];
      n.morphWeights = m.defaultWeights;
      // node.weights replaces the mesh's defaults as a whole; entries it lacks are 0 (warned).
      if (!g.nodes[i].weights.empty())
        for (size_t k = 0; k < n.morphWeights.size(); ++k)
          n.morphWeights[k] = k < g.nodes[i].weights.size() ? static_cast<float>(g.nodes[i].weights[k]) : 0.0f;
    }
    return true;
  }

  // Depth-first entry/exit numbers over the forest: ancestry in O(1), however deep the file.
  std::vector<int> enter, leave;
  void numberNodes() {
    enter.assign(out.nodes.size(), 0);
    leave.assign(out.nodes.size(), 0);
    int clock = 0;
    std::vector<std::pair<int, bool>> stack;
    for (size_t i = out.nodes.size(); i-- > 0;)
      if (out.nodes[i].parent < 0) stack.push_back({static_cast<int>(i), false});
    while (!stack.empty()) {
      auto [n, done] = stack.back();
      stack.pop_back();
      if (done) {
        leave[n] = clock++;
        continue;
      }
      enter[n] = clock++;
      stack.push_back({n, true});
      for (int c : out.nodes[n].children) stack.push_back({c, false});
    }
  }
  bool isAncestorOrSelf(int a, int n) const { return enter[a] <= enter[n] && leave[n] <= leave[a]; }

  // ---- skins
  bool skins() {
    numberNodes();
    out.skins.resize(g.skins.size());
    for (size_t si = 0; si < g.skins.size(); ++si) {
      const auto& gs = g.skins[si];
      Skin& s = out.skins[si];
      std::string w = where("skins", si);
      s.name = gs.name;
      s.joints = gs.joints;
      s.skeleton = gs.skeleton;
      s.inverseBind.assign(s.joints.size(), glm::mat4(1.0f));
      if (gs.inverseBindMatrices >= 0) {
        std::vector<float> v;
        if (!floats(w + ".inverseBindMatrices", gs.inverseBindMatrices, v)) return false;
        size_t bad = 0;
        for (size_t j = 0; j < s.joints.size(); ++j) {
          std::memcpy(&s.inverseBind[j][0][0], &v[j * 16], 64);
          const glm::mat4& m = s.inverseBind[j];
          if (m[0][3] != 0 || m[1][3] != 0 || m[2][3] != 0 || std::abs(m[3][3] - 1) > 1e-6f) ++bad;
        }
        if (bad)
          warn(w + ".inverseBindMatrices: " + std::to_string(bad) +
               " matrices are not affine (last row not 0 0 0 1); used as they are");
      }
      std::vector<int> roots;
      s.root = findRootJoint(out, s, &roots);
      if (roots.size() > 1)
        warn(w + ": joints have " + std::to_string(roots.size()) + " separate roots (no common root joint)");
      if (s.skeleton >= 0 && !isAncestorOrSelf(s.skeleton, s.joints[s.root]))
        warn(w + ".skeleton: node " + std::to_string(s.skeleton) + " is not an ancestor of the root joint");
    }
    // JOINTS values must address the skin of every node that draws the mesh.
    for (size_t i = 0; i < out.nodes.size(); ++i) {
      const Node& n = out.nodes[i];
      if (n.mesh < 0) continue;
      const Mesh& mesh = out.meshes[n.mesh];
      for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
        const Primitive& p = mesh.primitives[pi];
        std::string pw = where("meshes", n.mesh) + ".primitives[" + std::to_string(pi) + "]";
        if (n.skin < 0) {
          if (p.influences && g.nodes[i].skin < 0)
            warn(where("nodes", i) + ": mesh " + std::to_string(n.mesh) + " has JOINTS/WEIGHTS but the node has no skin (drawn unskinned)");
          continue;
        }
        if (!p.influences) {
          warn(where("nodes", i) + ": has skin " + std::to_string(n.skin) + " but " + pw +
               " has no JOINTS_0/WEIGHTS_0 (drawn rigidly with the node)");
          continue;
        }
        const size_t count = out.skins[n.skin].joints.size();
        for (size_t v = 0; v < p.vertexCount(); ++v)
          for (int k = 0; k < p.influences; ++k) {
            uint16_t j = p.joints[v * p.influences + k];
            if (j == kUnweighted || j < count) continue;
            if (p.weights[v * p.influences + k] != 0.0f)
              return fail(pw + ".attributes.JOINTS_" + std::to_string(k / 4) + ": vertex " + std::to_string(v) +
                          " uses joint " + std::to_string(j) + ", but skins[" + std::to_string(n.skin) +
                          "] (used by nodes[" + std::to_string(i) + "]) has " + std::to_string(count) + " joints");
          }
      }
    }
    // Zero-weight joint slots may name any joint; make them name joint 0 so kernels need no check.
    for (auto& mesh : out.meshes)
      for (auto& p : mesh.primitives)
        for (size_t i = 0; i < p.joints.size(); ++i)
          if (p.weights[i] == 0.0f) p.joints[i] = 0;
    return true;
  }

  void scenes() {
    for (const auto& s : g.scenes) out.scenes.push_back(Scene{s.name, s.nodes});
    out.defaultScene = g.defaultScene >= 0 ? g.defaultScene : (g.scenes.empty() ? -1 : 0);
    if (out.scenes.empty()) warn("the file has no scene; nothing to draw");
    out.extensionsUsed = g.extensionsUsed;
  }

  bool run() {
    // Every extension skinlab reads, one entry each (README: "What skinlab does with a glTF file").
    static const std::set<std::string> supported = [] {
      std::set<std::string> s = {"KHR_mesh_quantization",      "KHR_materials_emissive_strength",
                                 "KHR_texture_transform",      "KHR_materials_unlit",
                                 "KHR_draco_mesh_compression", "EXT_meshopt_compression",
                                 "EXT_texture_webp"};
      for (const auto& e : gltf::vrmExtensions()) s.insert(e);
      return s;
    }();
    for (size_t i = 0; i < g.extensionsRequired.size(); ++i)
      if (!supported.count(g.extensionsRequired[i]))
        return fail("extensionsRequired[" + std::to_string(i) + "]: " + g.extensionsRequired[i] +
                    " is not supported by skinlab");
    for (size_t i = 0; i < g.extensionsUsed.size(); ++i)
      if (!supported.count(g.extensionsUsed[i]))
        warn("extensionsUsed[" + std::to_string(i) + "]: " + g.extensionsUsed[i] + " is not supported (ignored)");
    if (!nodes() || !meshes() || !skins()) return false;
    if (auto e = gltf::readAnimations(g, out, [&](const std::string& w) { warn(w); }); !e.empty()) return fail(e);
    gltf::readMaterials(g, out, [&](const std::string& w) { warn(w); });
    scenes();
    gltf::readVrm(g, file, out, warnings);  // VRM avatars: humanoid bones, meta; never fails
    return true;
  }
};

}  // namespace

namespace {

Result<Model> importBytes(std::vector<unsigned char> bytes, const std::string& path, const ResourceRoot& root,
                          Warnings& warnings) {
  const std::string file = fileNameOf(path);
  if (bytes.empty()) return Error{file + ": the file is empty"};
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  gltf::ParseFixups fixups;
  {
    Warnings found;
    std::string problem = gltf::checkDocument(bytes, binary, root, found, fixups);
    for (auto& w : found.items) warnings.add(file + ": " + w);
    if (!problem.empty()) return Error{file + ": " + problem};
  }
  tinygltf::TinyGLTF loader;
  gltf::confineLoader(loader, root);
  tinygltf::Model g;
  std::string err, warn;
  bool ok;
  if (bytes.size() > 0xFFFFFFF0ull) return Error{file + ": the file is larger than 4 GiB"};
  if (binary) {
    // Trailing bytes past the header's length were warned about; tinygltf sees the GLB proper.
    uint32_t glbLength;
    std::memcpy(&glbLength, bytes.data() + 8, 4);
    ok = loader.LoadBinaryFromMemory(&g, &err, &warn, bytes.data(), glbLength, root.folder);
  }
  else
    ok = loader.LoadASCIIFromString(&g, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                    static_cast<unsigned>(bytes.size()), root.folder);
  splitLines(warn, file + ": ", warnings);
  if (!ok) {
    err = trimmed(err);
    if (err.empty()) err = "tinygltf could not parse the file";
    // Keep tinygltf's wording but make it one readable line per problem.
    std::replace(err.begin(), err.end(), '\n', ';');
    return Error{file + ": " + err};
  }
  std::vector<std::string> decoded;
  {
    Warnings found;
    std::string problem = gltf::decompress(g, fixups, found, decoded);
    for (auto& w : found.items) warnings.add(file + ": " + w);
    if (!problem.empty()) return Error{file + ": " + problem};
  }
  Warnings structural;
  std::string problem = gltf::validateStructure(g, structural);
  for (auto& w : structural.items) warnings.add(file + ": " + w);
  if (!problem.empty()) return Error{file + ": " + problem};

  Converter c{g, file, warnings, {}, {}};
  c.out.path = path;
  c.out.decodedCompression = decoded;
  if (!c.run()) return Error{c.error};
  Model model = std::move(c.out);
  // Joint matrices with a negative determinant at rest: DQS falls back to LBS for their vertices.
  Pose rest = restPose(model);
  auto world = worldTransforms(model, rest);
  for (size_t si = 0; si < model.skins.size(); ++si) {
    auto jm = jointMatrices(model, static_cast<int>(si), world);
    size_t neg = 0;
    for (const auto& m : jm) neg += glm::determinant(glm::mat3(m)) < 0;
    if (neg)
      warnings.add(file + ": skins[" + std::to_string(si) + "]: " + std::to_string(neg) +
                   " joint matrices mirror (negative determinant) in the rest pose; DQS uses LBS for their vertices");
  }
  return model;
}

}  // namespace

Result<Model> importGltf(const std::string& path, Warnings& warnings) {
  std::vector<unsigned char> bytes;
  if (auto e = readWholeFile(path, bytes); !e.empty()) return Error{fileNameOf(path) + ": " + e};
  std::error_code ec;
  fs::path folder = fs::weakly_canonical(fs::absolute(fs::path(path), ec).parent_path(), ec);
  return importBytes(std::move(bytes), path, ResourceRoot{folder.string()}, warnings);
}

Result<Model> importGltfFromMemory(const std::string& name, std::vector<unsigned char> bytes, const MemoryFiles& files,
                                   Warnings& warnings) {
  // A folder that cannot exist on disk: nothing is ever looked up there, every file comes from `files`.
  ResourceRoot root{"/memory", &files};
  return importBytes(std::move(bytes), root.folder + "/" + name, root, warnings);
}

}  // namespace skin
