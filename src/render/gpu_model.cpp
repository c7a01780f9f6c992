#include "render/gpu_model.h"

#include <cstring>
#include <stb_image.h>
#include <webp/decode.h>

#include "core/mesh/morph.h"
#include "core/skinning/influence_packing.h"
#include "core/skinning/palette.h"
#include "core/util/text.h"
#include "render/gl/attributes.h"
#include "render/gl/shader_contract.h"

namespace skin::render {
namespace {

template <class T>
void arrayBuffer(gl::Buffer& b, const std::vector<T>& data, GLenum usage = GL_STATIC_DRAW) {
  b = gl::makeBuffer();
  glBindBuffer(GL_ARRAY_BUFFER, b.id());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(T)), data.data(), usage);
}

void floatAttribute(GLuint location, const gl::Buffer& b, int components, int stride, size_t offset) {
  glBindBuffer(GL_ARRAY_BUFFER, b.id());
  glEnableVertexAttribArray(location);
  glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offset));
}

GLenum glMode(PrimitiveMode m) {
  switch (m) {
    case PrimitiveMode::Points: return GL_POINTS;
    case PrimitiveMode::Lines: return GL_LINES;
    case PrimitiveMode::LineLoop: return GL_LINE_LOOP;
    case PrimitiveMode::LineStrip: return GL_LINE_STRIP;
    case PrimitiveMode::TriangleStrip: return GL_TRIANGLE_STRIP;
    case PrimitiveMode::TriangleFan: return GL_TRIANGLE_FAN;
    default: return GL_TRIANGLES;
  }
}

bool isWebp(const std::vector<unsigned char>& b) {
  return b.size() >= 12 && std::memcmp(b.data(), "RIFF", 4) == 0 && std::memcmp(b.data() + 8, "WEBP", 4) == 0;
}

// RGBA8 pixels of PNG/JPEG (stb_image) or WebP (libwebp, for EXT_texture_webp) bytes; the kind
// is told by the bytes' signature, not the mimeType, which files get wrong.
struct Pixels {
  int w = 0, h = 0;
  unsigned char* data = nullptr;
  bool webp = false;
  ~Pixels() {
    if (!data) return;
    if (webp) WebPFree(data);
    else stbi_image_free(data);
  }
};

bool decodePixels(const std::vector<unsigned char>& bytes, Pixels& px, std::string& error) {
  if (bytes.size() > 0x7FFFFFFF) {
    error = "larger than 2 GiB";
    return false;
  }
  if (isWebp(bytes)) {
    px.webp = true;
    px.data = WebPDecodeRGBA(bytes.data(), bytes.size(), &px.w, &px.h);
    if (!px.data) error = "libwebp cannot decode it";
    return px.data != nullptr;
  }
  int comp = 0;
  px.data = stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &px.w, &px.h, &comp, 4);
  if (!px.data) error = stbi_failure_reason() ? stbi_failure_reason() : "undecodable";
  return px.data != nullptr;
}

// sRGB colour textures with mipmaps, decoded from the file's PNG/JPEG/WebP bytes.
gl::Texture decodeImage(const Image& im, std::string& error) {
  Pixels px;
  if (!decodePixels(im.encoded, px, error)) return {};
  const int w = px.w, h = px.h;
  const unsigned char* pixels = px.data;
  gl::Texture t = gl::makeTexture();
  glBindTexture(GL_TEXTURE_2D, t.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  return t;
}

}  // namespace

Result<std::unique_ptr<GpuModel>> GpuModel::upload(const Model& model, Warnings& warnings) {
  auto gpu = std::make_unique<GpuModel>();
  const std::string file = fileNameOf(model.path);
  for (size_t i = 0; i < model.images.size(); ++i) {
    std::string error;
    gpu->images_.push_back(model.images[i].encoded.empty() ? gl::Texture() : decodeImage(model.images[i], error));
    if (!error.empty()) warnings.add(file + ": images[" + std::to_string(i) + "]: cannot decode (" + error + "); drawn untextured");
  }
  for (const auto& t : model.textures) gpu->textureImage_.push_back(t.image);

  auto add = [&](int node, int p, int skinIndex, const uint16_t* joints) {
    const Primitive& prim = model.meshes[model.nodes[node].mesh].primitives[p];
    if (prim.positions.empty()) return;
    GpuDraw d;
    d.node = node;
    d.primitive = p;
    d.skin = skinIndex;
    d.material = prim.material;
    d.vertexCount = prim.vertexCount();
    d.mode = glMode(prim.mode);
    d.morphed = !prim.targets.empty();
    d.hasNormals = !prim.normals.empty();
    d.vao = gl::makeVertexArray();
    glBindVertexArray(d.vao.id());
    const GLenum dynamic = d.morphed ? GL_DYNAMIC_DRAW : GL_STATIC_DRAW;
    arrayBuffer(d.positions, prim.positions, dynamic);
    floatAttribute(attr::kPosition, d.positions, 3, 0, 0);
    // Missing normals: a placeholder keeps one vertex layout; the fragment shader shades flat.
    arrayBuffer(d.normals, prim.normals.empty() ? std::vector<glm::vec3>(d.vertexCount, glm::vec3(0, 1, 0)) : prim.normals,
                dynamic);
    floatAttribute(attr::kNormal, d.normals, 3, 0, 0);
    if (!prim.texcoords.empty()) {
      arrayBuffer(d.texcoords, prim.texcoords);
      floatAttribute(attr::kTexcoord, d.texcoords, 2, 0, 0);
    } else {
      glVertexAttrib2f(attr::kTexcoord, 0, 0);
    }
    if (skinIndex >= 0) {
      PackedInfluences packed = packInfluences(joints, prim.weights.data(), d.vertexCount, prim.influences);
      if (packed.reducedVertices)
        warnings.add(file + ": meshes[" + std::to_string(model.nodes[node].mesh) + "].primitives[" + std::to_string(p) +
                     "]: " + std::to_string(packed.reducedVertices) +
                     " vertices have more than 8 influences; the GPU uses their 8 largest, renormalized");
      arrayBuffer(d.joints, packed.joints);
      glBindBuffer(GL_ARRAY_BUFFER, d.joints.id());
      for (GLuint set = 0; set < 2; ++set) {
        glEnableVertexAttribArray(attr::kJoints0 + set);
        // Integer attributes: the shader reads uvec4, never floats.
        glVertexAttribIPointer(attr::kJoints0 + set, 4, GL_UNSIGNED_SHORT, 16, reinterpret_cast<const void*>(8 * size_t(set)));
      }
      arrayBuffer(d.weights, packed.weights);
      for (GLuint set = 0; set < 2; ++set) floatAttribute(attr::kWeights0 + set, d.weights, 4, 32, 16 * size_t(set));
    } else {
      glVertexAttribI4ui(attr::kJoints0, 0, 0, 0, 0);
      glVertexAttribI4ui(attr::kJoints1, 0, 0, 0, 0);
      glVertexAttrib4f(attr::kWeights0, 0, 0, 0, 0);
      glVertexAttrib4f(attr::kWeights1, 0, 0, 0, 0);
    }
    if (!prim.indices.empty()) {
      d.indices = gl::makeBuffer();
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, d.indices.id());
      glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(prim.indices.size() * 4), prim.indices.data(),
                   GL_STATIC_DRAW);
      d.indexed = true;
      d.elementCount = static_cast<GLsizei>(prim.indices.size());
    } else {
      d.elementCount = static_cast<GLsizei>(d.vertexCount);
    }
    glBindVertexArray(0);
    gpu->draws_.push_back(std::move(d));
  };

  gpu->skinned_ = skinnedDraws(model);
  for (size_t i = 0; i < gpu->skinned_.size(); ++i) {
    const SkinnedDraw& s = gpu->skinned_[i];
    const size_t before = gpu->draws_.size();
    add(s.node, s.primitive, s.skin, s.joints(model));
    if (gpu->draws_.size() > before) gpu->draws_.back().skinned = static_cast<int>(i);
  }
  // Everything else the default scene holds is drawn rigidly with its node (RobotExpressive's
  // body parts hang under joints this way).
  for (int n : model.sceneNodes()) {
    const Node& node = model.nodes[n];
    if (node.mesh < 0) continue;
    const auto& prims = model.meshes[node.mesh].primitives;
    for (size_t p = 0; p < prims.size(); ++p)
      if (node.skin < 0 || !prims[p].influences) add(n, static_cast<int>(p), -1, nullptr);
  }
  for (const auto& d : gpu->draws_)
    if (d.skin >= 0 && !gpu->jointTextures_.count(d.skin)) gpu->jointTextures_[d.skin] = std::make_unique<JointTexture>();
  if (std::string e = gl::errorString(); !e.empty()) return Error{file + ": uploading to the GPU failed (" + e + ")"};
  return gpu;
}

void GpuModel::update(const Model& model, const Pose& pose, const std::vector<Method>& methods,
                      const MethodSettings& settings) {
  prepareMethods(model, methods, settings);
  const std::vector<glm::mat4> world = worldTransforms(model, pose);
  for (auto& [skin, texture] : jointTextures_) {
    std::vector<glm::mat4> m = jointMatrices(model, skin, world);
    texture->upload(m, makeDqsPalette(m));
  }
  MorphedAttributes morphed;
  for (auto& d : draws_) {
    d.world = world[d.node];
    if (!d.morphed) continue;
    const Primitive& prim = model.meshes[model.nodes[d.node].mesh].primitives[d.primitive];
    const bool any = applyMorphTargets(prim, pose.morphWeights[d.node], morphed);
    const auto& p = any ? morphed.positions : prim.positions;
    glBindBuffer(GL_ARRAY_BUFFER, d.positions.id());
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(p.size() * sizeof(glm::vec3)), p.data());
    if (!prim.normals.empty()) {
      const auto& n = any ? morphed.normals : prim.normals;
      glBindBuffer(GL_ARRAY_BUFFER, d.normals.id());
      glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(n.size() * sizeof(glm::vec3)), n.data());
    }
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  uploadCpuResults(model, pose, methods, settings);
}

void GpuModel::uploadMethodData(Method m, int draw, std::shared_ptr<const MethodData> source,
                                const std::vector<glm::vec4>& texels) {
  auto it = methodBuffers_.find({m, draw});
  const bool made = it == methodBuffers_.end();
  if (made)
    it = methodBuffers_.emplace(std::pair{m, draw}, MethodBuffer{gl::makeBuffer(), gl::makeTexture(), nullptr}).first;
  // Respecified each time: a new frame of a CPU result, or new data (other weights or values).
  // The buffer has its store before the texture points at it (a name never bound is no buffer).
  glBindBuffer(GL_TEXTURE_BUFFER, it->second.buffer.id());
  glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(texels.size() * sizeof(glm::vec4)), texels.data(),
               m->gpuDrawsCpuResult ? GL_STREAM_DRAW : GL_STATIC_DRAW);
  if (made) {
    glBindTexture(GL_TEXTURE_BUFFER, it->second.texture.id());
    glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, it->second.buffer.id());
    glBindTexture(GL_TEXTURE_BUFFER, 0);
  }
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
  it->second.source = std::move(source);
}

void GpuModel::refreshSkinned(const Model& model) {
  if (!skinnedStale_) return;
  skinned_ = skinnedDraws(model);
  skinnedStale_ = false;
}

void GpuModel::prepareMethods(const Model& model, const std::vector<Method>& methods, const MethodSettings& settings) {
  for (Method m : methods) {
    if (!m->precompute || m->gpuDrawsCpuResult) continue;
    refreshSkinned(model);
    const MethodParameterValues values = settings.values(m);
    for (size_t i = 0; i < draws_.size(); ++i) {
      const GpuDraw& d = draws_[i];
      if (d.skinned < 0) continue;
      const std::pair key{m, static_cast<int>(i)};
      auto data = methodCache().acquire(m, model, skinned_, static_cast<size_t>(d.skinned), values);
      if (!data || data->gpuVertexData.empty()) {
        methodBuffers_.erase(key);
        continue;
      }
      auto it = methodBuffers_.find(key);
      if (it == methodBuffers_.end() || it->second.source != data) uploadMethodData(m, static_cast<int>(i), data, data->gpuVertexData);
    }
  }
}

bool GpuModel::methodReady(Method m) const {
  if (!m->precompute || m->gpuDrawsCpuResult) return true;
  for (size_t i = 0; i < draws_.size(); ++i)
    if (draws_[i].skinned >= 0 && !methodBuffers_.count({m, static_cast<int>(i)})) return false;
  return true;
}

void GpuModel::uploadCpuResults(const Model& model, const Pose& pose, const std::vector<Method>& methods,
                                const MethodSettings& settings) {
  for (Method m : methods) {
    if (!m->gpuDrawsCpuResult) continue;
    refreshSkinned(model);
    DeformOptions opt;
    opt.method = m;
    opt.threads = 0;
    opt.cache = &methodCache();
    opt.settings = settings;
    const std::vector<DeformedPrimitive> out = deformDraws(model, skinned_, pose, opt);
    std::vector<glm::vec4> texels;
    for (size_t i = 0; i < draws_.size(); ++i) {
      const GpuDraw& d = draws_[i];
      if (d.skinned < 0 || static_cast<size_t>(d.skinned) >= out.size()) continue;
      const DeformedPrimitive& p = out[d.skinned];
      texels.resize(2 * p.positions.size());
      for (size_t v = 0; v < p.positions.size(); ++v) {
        texels[2 * v] = glm::vec4(p.positions[v], 1.0f);
        texels[2 * v + 1] = glm::vec4(p.normals.empty() ? glm::vec3(0.0f) : p.normals[v], 0.0f);
      }
      uploadMethodData(m, static_cast<int>(i), nullptr, texels);
    }
  }
}

void GpuModel::bindMethodData(GLuint program, const GpuDraw& draw, const std::vector<Method>& methods) const {
  const int index = static_cast<int>(&draw - draws_.data());
  int unit = kMethodDataUnit;
  for (Method m : methods) {
    auto it = methodBuffers_.find({m, index});
    if (it == methodBuffers_.end()) continue;
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_BUFFER, it->second.texture.id());
    glUniform1i(glGetUniformLocation(program, gl::methodDataSampler(m).c_str()), unit);
    ++unit;
  }
  glActiveTexture(GL_TEXTURE0);
}

void GpuModel::invalidateMethodData() {
  // Vertices that gained or lost every weight resolve again, but only once a method needs it:
  // a stroke marks the weights changed every frame. A shared cache decides itself what is
  // stale; the buffers follow what it hands out.
  skinnedStale_ = true;
  if (!sharedCache_) methodData_.invalidate();
}

const GpuDraw* GpuModel::skinnedDraw(int node, int primitive) const {
  for (const auto& d : draws_)
    if (d.node == node && d.primitive == primitive && d.skin >= 0) return &d;
  return nullptr;
}

GLuint GpuModel::texture(int t) const {
  if (t < 0 || t >= static_cast<int>(textureImage_.size())) return 0;
  int im = textureImage_[t];
  return im >= 0 && im < static_cast<int>(images_.size()) ? images_[im].id() : 0;
}

namespace {

// New storage for a buffer of `bytes`, mapped for writing (null when the driver refuses).
void* mapNewStorage(GLuint buffer, size_t bytes) {
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), nullptr, GL_DYNAMIC_DRAW);
  return glMapBufferRange(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT);
}

}  // namespace

bool GpuModel::mapWhole(GpuDraw& d, size_t count, const uint16_t* joints, const float* weights, int influences) {
  // Packed straight into the buffers' new storage: at 1M vertices, 48 MB written once rather
  // than packed into memory of our own and copied (half the upload's time after automatic weights).
  void* j = mapNewStorage(d.joints.id(), count * 16);
  void* w = j ? mapNewStorage(d.weights.id(), count * 32) : nullptr;
  if (j && w) packInfluencesInto(joints, weights, count, influences, static_cast<uint16_t*>(j), static_cast<float*>(w));
  bool ok = true;
  if (w) ok = glUnmapBuffer(GL_ARRAY_BUFFER) == GL_TRUE && ok;  // the weights buffer is bound
  if (j) {
    glBindBuffer(GL_ARRAY_BUFFER, d.joints.id());
    ok = glUnmapBuffer(GL_ARRAY_BUFFER) == GL_TRUE && ok;
  }
  // Unmapping can fail (the storage was lost): the caller uploads the ordinary way.
  return j && w && ok;
}

void GpuModel::updateInfluences(const Model& model, const std::vector<SkinnedDraw>& draws, int mesh, int primitive,
                                uint32_t first, uint32_t last) {
  const Primitive& prim = model.meshes[mesh].primitives[primitive];
  if (prim.influences == 0 || first > last || last >= prim.vertexCount()) return;
  // The whole mesh (touch() sends one range over all of it when most changed): new storage for
  // the buffer rather than a write into the storage the frame in flight still reads, which makes
  // the driver wait for that frame (under llvmpipe at 1M vertices, a second of rasterising).
  const bool whole = first == 0 && last + 1 == prim.vertexCount();
  const size_t count = size_t(last - first) + 1;
  for (GpuDraw& d : draws_) {
    if (d.skin < 0 || d.primitive != primitive || model.nodes[d.node].mesh != mesh) continue;
    const uint16_t* joints = prim.joints.data();
    for (const SkinnedDraw& s : draws)
      if (s.node == d.node && s.primitive == d.primitive) joints = s.joints(model);
    const size_t k = static_cast<size_t>(prim.influences);
    if (whole && mapWhole(d, count, joints, prim.weights.data(), prim.influences)) continue;
    PackedInfluences packed = packInfluences(joints + first * k, prim.weights.data() + first * k, count, prim.influences);
    auto put = [&](GLuint buffer, size_t stride, const void* data) {
      glBindBuffer(GL_ARRAY_BUFFER, buffer);
      if (whole) glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(count * stride), data, GL_DYNAMIC_DRAW);
      else glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(first * stride), static_cast<GLsizeiptr>(count * stride), data);
    };
    put(d.joints.id(), 16, packed.joints.data());
    put(d.weights.id(), 32, packed.weights.data());
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

}  // namespace skin::render
