#include "core/gltf/source_file.h"

#include <sys/stat.h>

#include <cctype>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/gltf/import.h"

namespace skin {
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<unsigned char>;

int64_t modifiedNs(const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) return 0;
  return static_cast<int64_t>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
}

FileFingerprint fingerprintOf(const std::string& path, const Bytes& bytes) {
  return {bytes.size(), modifiedNs(path), contentHash(bytes)};
}

// The document's JSON (the first chunk of a .glb), or a discarded value when it cannot be read:
// the importer then gives the reason.
nlohmann::json documentJson(const Bytes& bytes) {
  if (bytes.size() >= 20 && std::memcmp(bytes.data(), "glTF", 4) == 0) {
    uint32_t length, type;
    std::memcpy(&length, bytes.data() + 12, 4);
    std::memcpy(&type, bytes.data() + 16, 4);
    if (type != 0x4E4F534Au || length > bytes.size() - 20) return nlohmann::json(nlohmann::json::value_t::discarded);
    return nlohmann::json::parse(bytes.begin() + 20, bytes.begin() + 20 + length, nullptr, false);
  }
  return nlohmann::json::parse(bytes.begin(), bytes.end(), nullptr, false);
}

std::string canonicalFolder(const std::string& path) {
  std::error_code ec;
  return fs::weakly_canonical(fs::absolute(path, ec).parent_path(), ec).string();
}

// The relative files a document names (buffers' and images' URIs), as MemoryFiles keys.
std::vector<std::string> namedFiles(const Bytes& bytes) {
  std::vector<std::string> out;
  const auto j = documentJson(bytes);
  if (!j.is_object()) return out;
  for (const char* array : {"buffers", "images"}) {
    if (!j.contains(array) || !j[array].is_array()) continue;
    for (const auto& o : j[array]) {
      if (!o.is_object() || !o.contains("uri") || !o["uri"].is_string()) continue;
      const std::string uri = o["uri"];
      if (uri.rfind("data:", 0) == 0 || uri.find("://") != std::string::npos) continue;
      const fs::path rel = fs::path(uriToPath(uri)).lexically_normal();
      if (rel.empty() || rel.is_absolute() || *rel.begin() == "..") continue;  // the importer refuses it
      out.push_back(rel.generic_string());
    }
  }
  return out;
}

}  // namespace

uint64_t contentHash(const Bytes& bytes) {
  uint64_t h = 1469598103934665603ull;
  size_t i = 0;
  for (; i + 8 <= bytes.size(); i += 8) {
    uint64_t w;
    std::memcpy(&w, bytes.data() + i, 8);
    h = (h ^ w) * 1099511628211ull;
    h ^= h >> 29;
  }
  for (; i < bytes.size(); ++i) h = (h ^ bytes[i]) * 1099511628211ull;
  return h ^ bytes.size();
}

size_t SourceFile::memoryBytes() const {
  size_t n = bytes.capacity();
  for (const auto& r : resources) n += r.first.size() + r.second.capacity();
  return n;
}

std::string uriToPath(const std::string& uri) {
  std::string path;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      path += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      path += uri[i];
    }
  }
  return path;
}

Result<SourceFile> readSourceFile(const std::string& path) {
  SourceFile s;
  s.path = path;
  if (auto e = readWholeFile(path, s.bytes); !e.empty()) return Error{fs::path(path).filename().string() + ": " + e};
  s.fingerprint = fingerprintOf(path, s.bytes);
  const ResourceRoot root{canonicalFolder(path)};
  for (const auto& rel : namedFiles(s.bytes)) {
    if (s.resources.count(rel)) continue;
    Bytes b;
    if (readResource(root, root.folder + "/" + rel, b).empty()) s.resources[rel] = std::move(b);
  }
  return s;
}

Result<Model> importSource(const SourceFile& source, Warnings& warnings) {
  auto model = importGltfFromMemory(fs::path(source.path).filename().string(), source.bytes, source.resources, warnings);
  if (model) model->path = source.path;
  return model;
}

SourceFile savedSource(const SourceFile& before, const std::string& path, Bytes written) {
  SourceFile s;
  s.path = path;
  s.bytes = std::move(written);
  s.fingerprint = fingerprintOf(path, s.bytes);
  const bool sameFolder = canonicalFolder(path) == canonicalFolder(before.path);
  const ResourceRoot root{canonicalFolder(path)};
  for (const auto& rel : namedFiles(s.bytes)) {
    auto it = before.resources.find(rel);
    if (sameFolder && it != before.resources.end()) {
      s.resources[rel] = it->second;
      continue;
    }
    Bytes b;
    if (readResource(root, root.folder + "/" + rel, b).empty()) s.resources[rel] = std::move(b);
  }
  return s;
}

DiskState compareWithDisk(const SourceFile& source) {
  std::error_code ec;
  if (!fs::exists(source.path, ec)) return DiskState::Missing;
  const auto size = fs::file_size(source.path, ec);
  if (ec || size != source.fingerprint.size) return DiskState::Changed;
  Bytes now;
  if (!readWholeFile(source.path, now).empty()) return DiskState::Changed;
  return contentHash(now) == source.fingerprint.hash ? DiskState::Same : DiskState::Changed;
}

}  // namespace skin
