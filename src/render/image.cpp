#include "render/image.h"

#include <algorithm>
#include <cstring>

#include <stb_easy_font.h>
#include <stb_image.h>
#include <stb_image_write.h>

#include "core/mesh/obj_writer.h"

namespace skin::render {

RgbaImage::RgbaImage(int w, int h, glm::u8vec4 fill) : width(w), height(h), pixels(size_t(w) * h * 4) {
  for (size_t i = 0; i < size_t(w) * h; ++i) std::memcpy(&pixels[i * 4], &fill, 4);
}

glm::u8vec4 RgbaImage::at(int x, int y) const {
  const uint8_t* p = &pixels[(size_t(y) * width + x) * 4];
  return {p[0], p[1], p[2], p[3]};
}

void RgbaImage::set(int x, int y, glm::u8vec4 c) {
  if (x < 0 || y < 0 || x >= width || y >= height) return;
  std::memcpy(&pixels[(size_t(y) * width + x) * 4], &c, 4);
}

void flipRows(RgbaImage& im) {
  std::vector<uint8_t> row(size_t(im.width) * 4);
  for (int y = 0; y < im.height / 2; ++y) {
    uint8_t* a = &im.pixels[size_t(y) * im.width * 4];
    uint8_t* b = &im.pixels[size_t(im.height - 1 - y) * im.width * 4];
    std::memcpy(row.data(), a, row.size());
    std::memcpy(a, b, row.size());
    std::memcpy(b, row.data(), row.size());
  }
}

RgbaImage crop(const RgbaImage& im, int x0, int y0, int x1, int y1) {
  x0 = std::clamp(x0, 0, im.width);
  y0 = std::clamp(y0, 0, im.height);
  x1 = std::clamp(x1, x0, im.width);
  y1 = std::clamp(y1, y0, im.height);
  RgbaImage out(x1 - x0, y1 - y0);
  for (int y = y0; y < y1; ++y)
    std::memcpy(&out.pixels[size_t(y - y0) * out.width * 4], &im.pixels[(size_t(y) * im.width + x0) * 4],
                size_t(out.width) * 4);
  return out;
}

RgbaImage besideEachOther(const std::vector<RgbaImage>& panels) {
  int w = 0, h = panels.empty() ? 0 : panels[0].height;
  for (const auto& p : panels) w += p.width;
  RgbaImage out(w, h);
  int x0 = 0;
  for (const auto& p : panels) {
    for (int y = 0; y < std::min(h, p.height); ++y)
      std::memcpy(&out.pixels[(size_t(y) * w + x0) * 4], &p.pixels[size_t(y) * p.width * 4], size_t(p.width) * 4);
    x0 += p.width;
  }
  return out;
}

RgbaImage grid(const std::vector<RgbaImage>& tiles, int columns) {
  if (tiles.empty()) return {};
  const int tw = tiles[0].width, th = tiles[0].height;
  const int rows = (static_cast<int>(tiles.size()) + columns - 1) / columns;
  // Cells past the last tile take the first tile's top-right pixel (its background), not black.
  const size_t corner = (static_cast<size_t>(tw) - 1) * 4;
  const glm::u8vec4 background = tiles[0].pixels.size() >= corner + 4
                                     ? glm::u8vec4(tiles[0].pixels[corner], tiles[0].pixels[corner + 1],
                                                   tiles[0].pixels[corner + 2], 255)
                                     : glm::u8vec4(0, 0, 0, 255);
  RgbaImage out(tw * columns, th * rows, background);
  for (size_t i = 0; i < tiles.size(); ++i) {
    int ox = static_cast<int>(i % columns) * tw, oy = static_cast<int>(i / columns) * th;
    for (int y = 0; y < th; ++y)
      std::memcpy(&out.pixels[(size_t(oy + y) * out.width + ox) * 4], &tiles[i].pixels[size_t(y) * tw * 4], size_t(tw) * 4);
  }
  return out;
}

void fillRect(RgbaImage& im, int x, int y, int w, int h, glm::u8vec4 c) {
  for (int yy = std::max(0, y); yy < std::min(im.height, y + h); ++yy)
    for (int xx = std::max(0, x); xx < std::min(im.width, x + w); ++xx) im.set(xx, yy, c);
}

int textWidth(const std::string& text, int scale) {
  return stb_easy_font_width(const_cast<char*>(text.c_str())) * scale;
}

void drawText(RgbaImage& im, int x, int y, const std::string& text, int scale, glm::u8vec4 color) {
  // stb_easy_font emits axis-aligned quads (4 vertices of 16 bytes: x, y, z, colour).
  static char buffer[64 * 1024];
  int quads = stb_easy_font_print(0, 0, const_cast<char*>(text.c_str()), nullptr, buffer, sizeof buffer);
  auto paint = [&](int dx, int dy, glm::u8vec4 c) {
    for (int q = 0; q < quads; ++q) {
      const float* v = reinterpret_cast<const float*>(buffer + q * 64);
      int x0 = static_cast<int>(v[0] * scale), y0 = static_cast<int>(v[1] * scale);
      int x1 = static_cast<int>(v[8] * scale), y1 = static_cast<int>(v[9] * scale);
      fillRect(im, x + dx + x0, y + dy + y0, x1 - x0, y1 - y0, c);
    }
  };
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if (dx || dy) paint(dx, dy, {20, 20, 24, 255});
  paint(0, 0, color);
}

std::vector<uint8_t> encodePng(const RgbaImage& im) {
  std::vector<uint8_t> out;
  stbi_write_png_to_func(
      [](void* ctx, void* data, int size) {
        auto* o = static_cast<std::vector<uint8_t>*>(ctx);
        o->insert(o->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
      },
      &out, im.width, im.height, 4, im.pixels.data(), im.width * 4);
  return out;
}

Status writePng(const RgbaImage& image, const std::string& path) {
  std::vector<uint8_t> png = encodePng(image);
  if (png.empty()) return Error{path + ": PNG encoding failed"};
  return writeFileAtomic(path, std::string(png.begin(), png.end()));
}

Result<RgbaImage> readPng(const std::string& path) {
  int w = 0, h = 0, comp = 0;
  stbi_uc* data = stbi_load(path.c_str(), &w, &h, &comp, 4);
  if (!data) return Error{path + ": cannot read the image (" + std::string(stbi_failure_reason()) + ")"};
  RgbaImage im(w, h);
  std::memcpy(im.pixels.data(), data, im.pixels.size());
  stbi_image_free(data);
  return im;
}

}  // namespace skin::render
