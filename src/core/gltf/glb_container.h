#pragma once
// The GLB container (header, a JSON chunk first, at most one BIN chunk, lengths consistent) and
// the JSON nesting bound, for the document check.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/util/result.h"

namespace skin::gltf {

constexpr uint32_t kChunkJson = 0x4E4F534Au, kChunkBin = 0x004E4942u;
// nlohmann and tinygltf both recurse over nesting: deeper documents are refused before parsing.
constexpr size_t kMaxNesting = 128;

struct Glb {
  size_t jsonOffset = 0, jsonLength = 0;
  bool hasBin = false;
  size_t binOffset = 0, binLength = 0;
};

uint32_t le32(const unsigned char* p);
void put32(std::vector<unsigned char>& out, uint32_t v);
// The deepest nesting of arrays and objects, skipping strings; stops counting past kMaxNesting.
size_t nestingDepth(const unsigned char* p, size_t n);
// The container's chunks into `g`; a problem ("GLB: ...") or empty; findings go to `w`.
std::string parseGlb(const std::vector<unsigned char>& b, Glb& g, Warnings& w);

}  // namespace skin::gltf
