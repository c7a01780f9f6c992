#pragma once
// The importer fuzzer's input: a glTF document plus the files it names, in one byte string, so
// that a .gltf with external buffers and images is fuzzed whole (the document, then named
// resources). Header-only: the fuzzer, the seed encoder (pack.cpp) and the gcc regression tests
// (tests/core/fuzz_regressions_test.cpp) share it.
//
//   "SKB1"                              magic; without it the whole input is the document
//   u32 length, bytes                   the document (JSON or GLB: the importer decides by its bytes)
//   { u8 length, name, u32 length, bytes }*   the resources, keyed by their path beside the document
//
// Integers are little-endian. Decoding never fails: a length past the end takes what is left, so
// every mutation of a bundle is still a bundle.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace skin::fuzz {

constexpr char kBundleMagic[4] = {'S', 'K', 'B', '1'};

struct Bundle {
  std::vector<unsigned char> document;
  std::map<std::string, std::vector<unsigned char>> files;  // = MemoryFiles
};

inline Bundle decodeBundle(const uint8_t* data, size_t size) {
  Bundle b;
  if (size < 4 || std::memcmp(data, kBundleMagic, 4) != 0) {
    b.document.assign(data, data + size);
    return b;
  }
  size_t at = 4;
  auto u32 = [&]() -> size_t {
    uint32_t v = 0;
    for (int i = 0; i < 4 && at < size; ++i) v |= uint32_t(data[at++]) << (8 * i);
    return v;
  };
  auto bytes = [&](size_t n, std::vector<unsigned char>& out) {
    n = std::min(n, size - at);
    out.assign(data + at, data + at + n);
    at += n;
  };
  bytes(u32(), b.document);
  while (at < size) {
    size_t nameLength = data[at++];
    std::vector<unsigned char> name;
    bytes(nameLength, name);
    std::vector<unsigned char> content;
    bytes(u32(), content);
    b.files[std::string(name.begin(), name.end())] = std::move(content);  // a repeated name: the last wins
  }
  return b;
}

// Names longer than 255 bytes are cut (no glTF the seeds come from has one).
inline std::vector<unsigned char> encodeBundle(const Bundle& b) {
  std::vector<unsigned char> out(kBundleMagic, kBundleMagic + 4);
  auto u32 = [&](size_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<unsigned char>(v >> (8 * i)));
  };
  u32(b.document.size());
  out.insert(out.end(), b.document.begin(), b.document.end());
  for (const auto& [name, content] : b.files) {
    size_t n = std::min<size_t>(name.size(), 255);
    out.push_back(static_cast<unsigned char>(n));
    out.insert(out.end(), name.begin(), name.begin() + n);
    u32(content.size());
    out.insert(out.end(), content.begin(), content.end());
  }
  return out;
}

}  // namespace skin::fuzz
