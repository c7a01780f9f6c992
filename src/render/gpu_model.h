#pragma once
// A model's meshes on the GPU: one vertex array per drawn (node, primitive), with the fixed
// attribute layout, material textures decoded with stb_image, and per-skin joint textures that
// update() refreshes for a pose. The CPU model stays the truth; this mirrors it.
#include <map>
#include <memory>
#include <vector>

#include "core/model.h"
#include "core/rig/pose.h"
#include "core/skinning/skin_model.h"
#include "core/util/result.h"
#include "render/gl/objects.h"
#include "render/joint_texture.h"

namespace skin::render {

struct GpuDraw {
  int node = -1;
  int primitive = -1;
  int skin = -1;  // -1: rigid, placed by the node's world transform
  int material = -1;
  size_t vertexCount = 0;
  gl::VertexArray vao;
  gl::Buffer positions, normals, texcoords, joints, weights, indices;
  GLenum mode = GL_TRIANGLES;
  GLsizei elementCount = 0;  // indices, or vertices when not indexed
  bool indexed = false;
  bool morphed = false;  // positions/normals re-uploaded per pose
  bool hasNormals = true;  // false: the fragment shader derives flat normals
  glm::mat4 world{1.0f};  // rigid draws: world from mesh, refreshed by update()
  int skinned = -1;       // skinned draws: the index in skinnedDraws(model)
};

class GpuModel {
 public:
  // Uploads everything the default scene draws. Vertices with more than 8 influences are
  // reduced to their 8 largest (renormalised), with a warning.
  static Result<std::unique_ptr<GpuModel>> upload(const Model& model, Warnings& warnings);

  // Joint textures and morphed vertices for `pose`; rigid draws get their node's world matrix.
  // `methods` are those about to be drawn: the per-vertex data of those that have some is made
  // and uploaded on first use (the precomputation is cached until the weights or the values of
  // `settings` change), and those the GPU draws from the CPU's result are skinned here.
  void update(const Model& model, const Pose& pose, const std::vector<Method>& methods = {},
              const MethodSettings& settings = {});
  // The per-vertex data of `methods`, made and uploaded where missing (cheap when it is there).
  void prepareMethods(const Model& model, const std::vector<Method>& methods, const MethodSettings& settings = {});
  // Binds the per-vertex data of each of `methods` that has some, for `draw`, to texture units
  // from kMethodDataUnit on, and points the program's samplers at them.
  void bindMethodData(GLuint program, const GpuDraw& draw, const std::vector<Method>& methods) const;
  // The weights changed: method data is made again on the next update() (or, with a shared
  // deferred cache, once the caller has put it there: the stale data draws meanwhile).
  void invalidateMethodData();
  // Takes the methods' precomputations from `cache` (the viewer's, deferred, filled by a
  // background job) instead of making them itself; null: its own cache again.
  void shareMethodData(MethodDataCache* cache) { sharedCache_ = cache; }
  // False while a method that draws from per-vertex data has none for some draw yet (the
  // caller draws another method, or says so).
  bool methodReady(Method m) const;
  static constexpr int kMethodDataUnit = 2;  // 0: joints, 1: base colour

  // Re-uploads the influences of vertices [first, last] of one mesh primitive, in every draw of
  // it (weight painting touches a few vertices; nothing else moves). `draws` resolves the
  // joints of vertices that follow the skeleton root.
  void updateInfluences(const Model& model, const std::vector<SkinnedDraw>& draws, int mesh, int primitive,
                        uint32_t first, uint32_t last);

  std::vector<GpuDraw>& draws() { return draws_; }
  // The skinned draw of a (node, primitive), or null.
  const GpuDraw* skinnedDraw(int node, int primitive) const;
  const JointTexture& joints(int skin) const { return *jointTextures_.at(skin); }
  GLuint texture(int textureIndex) const;  // 0 when the texture has no decodable image

 private:
  // A whole primitive's influences packed into new, mapped storage of `d`'s buffers (false:
  // mapping failed, nothing uploaded).
  bool mapWhole(GpuDraw& d, size_t count, const uint16_t* joints, const float* weights, int influences);
  struct MethodBuffer {
    gl::Buffer buffer;
    gl::Texture texture;
    std::shared_ptr<const MethodData> source;  // what was uploaded (null: a CPU result)
  };
  MethodDataCache& methodCache() { return sharedCache_ ? *sharedCache_ : methodData_; }
  void uploadMethodData(Method m, int draw, std::shared_ptr<const MethodData> source,
                        const std::vector<glm::vec4>& texels);
  // Methods the GPU draws from the CPU's result: skinned on the CPU for this pose, uploaded.
  void refreshSkinned(const Model& model);
  void uploadCpuResults(const Model& model, const Pose& pose, const std::vector<Method>& methods,
                        const MethodSettings& settings);
  std::vector<GpuDraw> draws_;
  std::vector<SkinnedDraw> skinned_;  // what the methods' precomputations read
  bool skinnedStale_ = false;         // the weights changed: skinned_ is made again when needed
  MethodDataCache methodData_;
  MethodDataCache* sharedCache_ = nullptr;
  std::map<std::pair<Method, int>, MethodBuffer> methodBuffers_;  // (method, draw index)
  std::map<int, std::unique_ptr<JointTexture>> jointTextures_;
  std::vector<gl::Texture> images_;  // per model image; 0-name when undecodable
  std::vector<int> textureImage_;    // model texture -> image
};

}  // namespace skin::render
