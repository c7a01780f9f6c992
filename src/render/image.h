#pragma once
// RGBA8 images as read back from the GPU, and the little the command line composes with them:
// side-by-side panels, contact-sheet grids, text labels (stb_easy_font), PNG files.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/util/result.h"

namespace skin::render {

struct RgbaImage {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;  // rows top to bottom, 4 bytes per pixel
  RgbaImage() = default;
  RgbaImage(int w, int h, glm::u8vec4 fill = {0, 0, 0, 255});
  glm::u8vec4 at(int x, int y) const;
  void set(int x, int y, glm::u8vec4 c);
};

// Turns the rows upside down (GL reads bottom to top).
void flipRows(RgbaImage& image);
// The rectangle [x0, x1) x [y0, y1), clipped to the image.
RgbaImage crop(const RgbaImage& image, int x0, int y0, int x1, int y1);

// Panels left to right (same height).
RgbaImage besideEachOther(const std::vector<RgbaImage>& panels);
// Tiles in rows of `columns`, all the size of the first.
RgbaImage grid(const std::vector<RgbaImage>& tiles, int columns);
// Text at (x, y) top-left, `scale` pixels per font unit, with a dark outline for legibility.
void drawText(RgbaImage& image, int x, int y, const std::string& text, int scale, glm::u8vec4 color);
int textWidth(const std::string& text, int scale);
// Fills a rectangle, clipped to the image.
void fillRect(RgbaImage& image, int x, int y, int w, int h, glm::u8vec4 color);

std::vector<uint8_t> encodePng(const RgbaImage& image);
// Atomic write (temporary file, then rename).
Status writePng(const RgbaImage& image, const std::string& path);
Result<RgbaImage> readPng(const std::string& path);

}  // namespace skin::render
