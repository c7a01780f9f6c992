// EXT_texture_webp: a WebP image (encoded here with libwebp) becomes a texture like a PNG does,
// and its pixels reach the screen.
#include <gtest/gtest.h>
#include <webp/encode.h>

#include "core/model.h"
#include "core/rig/pose.h"
#include "gl_test_context.h"
#include "render/camera.h"
#include "render/gpu_model.h"
#include "render/renderer.h"

namespace skin {
namespace {

std::vector<unsigned char> webpOf(int w, int h, const std::vector<unsigned char>& rgba) {
  uint8_t* out = nullptr;
  const size_t n = WebPEncodeLosslessRGBA(rgba.data(), w, h, w * 4, &out);
  std::vector<unsigned char> bytes(out, out + n);
  WebPFree(out);
  return bytes;
}

// A unit quad facing +Z, textured with one colour, unlit so that the colour arrives as it is.
Model texturedQuad(const std::vector<unsigned char>& image) {
  Model m;
  m.path = "quad.gltf";
  Primitive p;
  p.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  p.normals.assign(4, glm::vec3(0, 0, 1));
  p.texcoords = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  p.indices = {0, 1, 2, 0, 2, 3};
  p.material = 0;
  Mesh mesh;
  mesh.primitives.push_back(p);
  m.meshes.push_back(mesh);
  Node n;
  n.mesh = 0;
  m.nodes.push_back(n);
  m.nodeOrder = {0};
  m.scenes.push_back(Scene{"", {0}});
  m.defaultScene = 0;
  Material mat;
  mat.baseColorTexture = 0;
  mat.unlit = true;
  m.materials.push_back(mat);
  m.textures.push_back(Texture{0});
  Image im;
  im.mimeType = "image/webp";
  im.encoded = image;
  m.images.push_back(im);
  return m;
}

TEST(WebpTexture, DecodesAndReachesTheScreen) {
  test::glContext();
  std::vector<unsigned char> rgba;
  for (int i = 0; i < 16; ++i) rgba.insert(rgba.end(), {230, 40, 20, 255});
  Model m = texturedQuad(webpOf(4, 4, rgba));
  Warnings w;
  auto gpu = render::GpuModel::upload(m, w);
  ASSERT_TRUE(gpu.ok()) << gpu.error().message;
  EXPECT_TRUE(w.items.empty()) << w.items.front();
  EXPECT_NE((*gpu)->texture(0), 0u);
  auto renderer = render::Renderer::create();
  ASSERT_TRUE(renderer.ok());
  Pose pose = restPose(m);
  (*gpu)->update(m, pose);
  Bounds b;
  for (const auto& q : m.meshes[0].primitives[0].positions) b.add(q);
  render::DrawSettings s;
  s.grid = false;
  s.skeleton = false;
  auto im = (*renderer)->renderImage(m, **gpu, pose, render::frame(b, 0.0f, 0.0f, 1.0f), s, 64, 64);
  ASSERT_TRUE(im.ok()) << im.error().message;
  const unsigned char* c = &im->pixels[(32 * 64 + 32) * 4];
  EXPECT_GT(c[0], 2 * c[1]) << int(c[0]) << " " << int(c[1]) << " " << int(c[2]);
  EXPECT_GT(c[0], 2 * c[2]);
}

TEST(WebpTexture, UndecodableBytesWarnAndDrawUntextured) {
  test::glContext();
  Model m = texturedQuad({'R', 'I', 'F', 'F', 9, 0, 0, 0, 'W', 'E', 'B', 'P', 1});
  Warnings w;
  auto gpu = render::GpuModel::upload(m, w);
  ASSERT_TRUE(gpu.ok());
  ASSERT_EQ(w.items.size(), 1u);
  EXPECT_NE(w.items[0].find("images[0]: cannot decode (libwebp"), std::string::npos) << w.items[0];
  EXPECT_EQ((*gpu)->texture(0), 0u);
}

}  // namespace
}  // namespace skin
