#pragma once
// skinlab's own model types: what the importer produces and everything else consumes.
// Plain data, no tinygltf types. Indices refer into the Model's arrays like glTF's do.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/avatar.h"
#include "core/math/transform.h"

namespace skin {

// A joint slot that stands for "the skeleton root of whichever skin draws this mesh": import puts
// it, with weight 1, on vertices whose weights were all zero.
constexpr uint16_t kFollowRoot = 0xFFFF;

struct Node {
  std::string name;
  int parent = -1;
  std::vector<int> children;
  Trs rest;                 // the file's transform (rest pose); `matrix` nodes are decomposed
  glm::mat4 restMatrix{1};  // exactly the file's matrix (or T*R*S), for nodes that are never posed
  bool hadMatrix = false;   // the file used `matrix`; animation may not target it
  int mesh = -1;
  int skin = -1;
  std::vector<float> morphWeights;  // node.weights, else the mesh's default weights
};

struct MorphTarget {
  std::vector<glm::vec3> positions;  // displacements; empty when the target has none
  std::vector<glm::vec3> normals;
  std::vector<glm::vec3> tangents;
};

enum class PrimitiveMode : int { Points = 0, Lines = 1, LineLoop = 2, LineStrip = 3, Triangles = 4, TriangleStrip = 5, TriangleFan = 6 };

struct Primitive {
  PrimitiveMode mode = PrimitiveMode::Triangles;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;    // empty or one per vertex
  std::vector<glm::vec4> tangents;   // empty or one per vertex (w = handedness)
  std::vector<glm::vec2> texcoords;  // TEXCOORD_0, empty or one per vertex
  std::vector<uint32_t> indices;     // as the file has them; empty = non-indexed
  // Influences: `influences` slots per vertex (4 per JOINTS_n/WEIGHTS_n set), row-major by vertex.
  int influences = 0;
  std::vector<uint16_t> joints;  // vertexCount * influences, indices into the skin's joints
  std::vector<float> weights;    // vertexCount * influences, normalised to sum 1 on import
  std::vector<MorphTarget> targets;
  int material = -1;
  // The geometry is no longer the file's (binding baked the node's transform into it): saving
  // writes POSITION, NORMAL, TANGENT, the indices and the targets' deltas anew.
  bool geometryEdited = false;

  size_t vertexCount() const { return positions.size(); }
  // Triangle list over the vertices, whatever the mode (strips and fans expanded). Empty for
  // points and lines.
  std::vector<uint32_t> triangles() const;
  size_t triangleCount() const;
};

struct Mesh {
  std::string name;
  std::vector<Primitive> primitives;
  std::vector<float> defaultWeights;
  // A mesh the file does not have: a copy of the file's mesh `copyOf`, made when one node of
  // several drawing it was bound to a skin. Saving appends it after the file's meshes.
  int copyOf = -1;
};

struct Skin {
  std::string name;
  std::vector<int> joints;                  // node indices
  std::vector<glm::mat4> inverseBind;       // one per joint (identity when absent)
  int skeleton = -1;                        // the file's `skeleton`, or -1
  int root = 0;                             // index into joints of the root (rig/pose.h findRootJoint)
};

// The slot of `node` in `skin` (its index into skin.joints, what vertices' joint indices name),
// or -1 when the skin does not use the node.
int skinSlotOf(const Skin& skin, int node);

enum class AnimPath { Translation, Rotation, Scale, Weights };
enum class Interpolation { Step, Linear, CubicSpline };

struct AnimSampler {
  Interpolation interpolation = Interpolation::Linear;
  std::vector<float> times;   // strictly increasing
  std::vector<float> values;  // times.size() * width (x3 for CUBICSPLINE: in, value, out)
  int width = 0;              // components per key: 3, 4, or the morph target count
};

struct AnimChannel {
  int node = -1;
  AnimPath path = AnimPath::Translation;
  int sampler = -1;
};

struct Animation {
  std::string name;
  std::vector<AnimSampler> samplers;
  std::vector<AnimChannel> channels;
  float start = 0.0f;
  float end = 0.0f;
  // Where the clip came from: its index in the file's `animations` (the importer drops broken
  // ones, so indices can differ), or -1 for a clip made in skinlab (keys, retargeted motion),
  // which a save appends as a new animation.
  int fileIndex = -1;
  // Keys changed since the clip was loaded or saved: a save writes its samplers and channels
  // anew; an unedited file clip is kept as the file has it.
  bool edited = false;
  float duration() const { return end - start; }
};

struct Texture {
  int image = -1;
};

struct Image {
  std::string name;
  std::string mimeType;
  std::vector<unsigned char> encoded;  // PNG/JPEG bytes as stored; decoded by the renderer
};

struct Material {
  std::string name;
  glm::vec4 baseColorFactor{1.0f};
  int baseColorTexture = -1;  // index into textures
  int baseColorTexCoord = 0;
  // KHR_texture_transform of the base colour texture: uv' = (baseColorUv * vec3(uv, 1)).xy.
  glm::mat3 baseColorUv{1.0f};
  // emissiveFactor x KHR_materials_emissive_strength (linear, added to the lit colour).
  glm::vec3 emissive{0.0f};
  bool unlit = false;  // KHR_materials_unlit: the base colour as it is, no lighting
  bool doubleSided = false;
  float alphaCutoff = 0.5f;
  int alphaMode = 0;  // 0 OPAQUE, 1 MASK, 2 BLEND
};

struct Scene {
  std::string name;
  std::vector<int> roots;
};

struct Model {
  std::string path;  // as given to the importer
  std::vector<Node> nodes;
  std::vector<Mesh> meshes;
  std::vector<Skin> skins;
  std::vector<Animation> animations;
  std::vector<Scene> scenes;
  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::vector<Image> images;
  int defaultScene = -1;  // `scene`, else 0, else -1 when the file has no scenes
  // Every node once, parents before children: the order forward kinematics walks.
  std::vector<int> nodeOrder;
  std::vector<std::string> extensionsUsed;
  // Compression the importer decoded (KHR_draco_mesh_compression, EXT_meshopt_compression): the
  // arrays above hold the decoded data, and a save writes them uncompressed.
  std::vector<std::string> decodedCompression;
  // A VRM avatar's humanoid bone map and meta (core/gltf/vrm.h); version None for other files.
  Avatar avatar;

  // Nodes of the default scene (each reachable node once), ascending.
  std::vector<int> sceneNodes() const;
};

}  // namespace skin
