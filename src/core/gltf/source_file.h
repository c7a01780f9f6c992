#pragma once
// A model's source file as it was when loaded: its bytes, the buffers and images it names
// beside it, and a fingerprint of it. The model is imported from these bytes and a save rebuilds
// the file from them, so the two always agree: a source changed on disk since (by another
// program, a checkout) is never mixed into a save, and a save still works when the source was
// moved or deleted. Saving over the source first compares the disk with the fingerprint, so the
// viewer can ask before replacing what someone else wrote.
//
// Memory: the file and its resources once more (the model holds decoded arrays, not these): as
// measured by tests/core/save_compaction_test.cpp, 491 KB for CesiumMan.glb, 515 KB for its
// .gltf + .bin + .jpg, 591 KB for Godette's .vrm; a 4 MB .glb costs 4 MB. Reading and hashing
// them took 15 to 40 ms under the sanitizers on a loaded machine.
#include <cstdint>
#include <string>
#include <vector>

#include "core/gltf/safe_fs.h"
#include "core/model.h"
#include "core/util/result.h"

namespace skin {

struct FileFingerprint {
  uint64_t size = 0;
  int64_t modified = 0;  // mtime, nanoseconds since the epoch (shown, not compared: a touch is no change)
  uint64_t hash = 0;     // of the bytes (contentHash)
};

// A 64-bit hash of the bytes (FNV-1a over 8-byte words): it tells edits apart, not attackers.
uint64_t contentHash(const std::vector<unsigned char>& bytes);

struct SourceFile {
  std::string path;                 // as given
  std::vector<unsigned char> bytes;  // the file as loaded
  // Every buffer and image the document names by a relative URI, keyed as safe_fs.h's
  // MemoryFiles (percent-decoded, relative to the file's folder). One that was missing or
  // outside the folder is absent: the import reports it.
  MemoryFiles resources;
  FileFingerprint fingerprint;

  size_t memoryBytes() const;
};

// Reads the file and what it names (only inside its folder, as the importer would).
Result<SourceFile> readSourceFile(const std::string& path);

// The model from exactly these bytes (no other read of the disk); its path is the source's.
Result<Model> importSource(const SourceFile& source, Warnings& warnings);

// The source after a save wrote `written` to `path`: the new fingerprint, and the resources
// the written document still names (a .gltf saved beside its source keeps referring to them).
SourceFile savedSource(const SourceFile& before, const std::string& path, std::vector<unsigned char> written);

enum class DiskState { Same, Changed, Missing };
// Whether the file at the source's path still holds what was loaded (same size and content).
DiskState compareWithDisk(const SourceFile& source);

// A URI as a relative path (percent-decoding, "my%20model.bin" -> "my model.bin").
std::string uriToPath(const std::string& uri);

}  // namespace skin
