#include "core/gltf/glb_container.h"

#include <cstring>

namespace skin::gltf {

uint32_t le32(const unsigned char* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}
void put32(std::vector<unsigned char>& out, uint32_t v) {
  unsigned char b[4];
  std::memcpy(b, &v, 4);
  out.insert(out.end(), b, b + 4);
}


// The deepest nesting of arrays and objects, skipping strings; stops counting past the limit.
size_t nestingDepth(const unsigned char* p, size_t n) {
  size_t depth = 0, deepest = 0;
  bool inString = false;
  for (size_t i = 0; i < n; ++i) {
    const unsigned char c = p[i];
    if (inString) {
      if (c == '\\') ++i;
      else if (c == '"') inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
      if (deepest > kMaxNesting) break;
    } else if ((c == ']' || c == '}') && depth) {
      --depth;
    }
  }
  return deepest;
}


// The GLB container: header, a JSON chunk first, at most one BIN chunk, lengths consistent.
std::string parseGlb(const std::vector<unsigned char>& b, Glb& g, Warnings& w) {
  if (b.size() < 12) return "GLB: the file is " + std::to_string(b.size()) + " bytes, shorter than the 12-byte header";
  if (std::memcmp(b.data(), "glTF", 4) != 0) return "GLB: wrong magic (not 'glTF')";
  if (le32(&b[4]) != 2) return "GLB: version " + std::to_string(le32(&b[4])) + ", only version 2 is supported";
  const uint64_t length = le32(&b[8]);
  if (length > b.size())
    return "GLB: the header says " + std::to_string(length) + " bytes, the file has only " + std::to_string(b.size());
  if (length < b.size())
    w.add("GLB: " + std::to_string(b.size() - length) + " bytes after the length the header gives (ignored)");
  size_t at = 12;
  int chunk = 0;
  while (at < length) {
    if (length - at < 8) return "GLB: chunk " + std::to_string(chunk) + " header is cut off at byte " + std::to_string(at);
    const uint64_t len = le32(&b[at]);
    const uint32_t type = le32(&b[at + 4]);
    if (len > length - at - 8)
      return "GLB: chunk " + std::to_string(chunk) + " claims " + std::to_string(len) + " bytes, only " +
             std::to_string(length - at - 8) + " remain";
    if (len % 4) w.add("GLB: chunk " + std::to_string(chunk) + " length " + std::to_string(len) + " is not a multiple of 4");
    if (chunk == 0 && type != kChunkJson) return "GLB: the first chunk must be JSON";
    if (chunk == 0) {
      if (len == 0) return "GLB: the JSON chunk is empty";
      g.jsonOffset = at + 8;
      g.jsonLength = len;
    } else if (type == kChunkJson) {
      return "GLB: a second JSON chunk (chunk " + std::to_string(chunk) + ")";
    } else if (type == kChunkBin) {
      if (chunk != 1) return "GLB: the BIN chunk must directly follow the JSON chunk";
      if (g.hasBin) return "GLB: a second BIN chunk";
      g.hasBin = true;
      g.binOffset = at + 8;
      g.binLength = len;
      if (len == 0) w.add("GLB: the BIN chunk is empty");
    } else {
      w.add("GLB: chunk " + std::to_string(chunk) + " has an unknown type (ignored)");
    }
    at += 8 + len;
    ++chunk;
  }
  if (chunk == 0) return "GLB: no JSON chunk";
  return {};
}

}  // namespace skin::gltf
