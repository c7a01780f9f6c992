#pragma once
// Compaction of a glTF document about to be written: accessors, bufferViews and buffers that
// nothing references any more are dropped, the bytes of the buffers that may move are repacked
// to hold only what the kept bufferViews cover, and every reference is renumbered. saveEdited
// runs it after writing the new skin attributes, so the replaced ones do not stay in the file
// (without it every save grew by the old skin data).
//
// What counts as a reference (every other index in the file names something that is never
// dropped: nodes, meshes, materials, textures, images, samplers):
//   accessors:   meshes[].primitives[].attributes / indices / targets[], skins[].inverseBindMatrices,
//                animations[].samplers[].input / output, nodes[].extensions.EXT_mesh_gpu_instancing.attributes
//   bufferViews: accessors[].bufferView and sparse.indices / sparse.values, images[].bufferView,
//                primitives' KHR_draco_mesh_compression.bufferView
//   buffers:     bufferViews[].buffer and their EXT_meshopt_compression / KHR_meshopt_compression.buffer
//                (whose byteOffset / byteLength ranges are kept and moved like the view's own)
// An extension that is not in the table of known ones (compact.cpp) may name an accessor or a
// bufferView under any key (EXT_structural_metadata's "values", CESIUM_primitive_outline's
// "indices"), so its presence keeps everything: nothing is dropped and `keptAllBecause` says why.
// Guessing by key names would corrupt such a file silently; keeping the old data only costs bytes.
// Extras are the application's own and are not searched for indices.
//
// Alignment: a moved range keeps its byte offset modulo 4, so every accessor stays aligned to
// its component size as it was (and 4-byte aligned data stays 4-byte aligned).
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/util/result.h"

namespace skin {

struct CompactBuffer {
  std::vector<unsigned char> bytes;  // the buffer's content (unused when !movable)
  // False for a buffer the output keeps referring to where it is (an external .bin beside the
  // output): its views keep their offsets; it is only dropped when nothing uses it any more.
  bool movable = true;
};

struct CompactReport {
  size_t accessorsDropped = 0, viewsDropped = 0, buffersDropped = 0;
  size_t bytesBefore = 0, bytesAfter = 0;  // of the movable buffers
  std::string keptAllBecause;              // non-empty: nothing was dropped, and why
};

// `buffers` runs parallel to doc["buffers"] on entry and on return (dropped ones removed). Movable
// buffers come back repacked with doc's byteLength set to their size (a multiple of 4). An index
// out of range anywhere it looks is an error naming the place, and the document is then unchanged.
Result<CompactReport> compactDocument(nlohmann::ordered_json& doc, std::vector<CompactBuffer>& buffers);

}  // namespace skin
