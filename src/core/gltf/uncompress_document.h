#pragma once
// Saving a compressed source uncompressed: every EXT_meshopt_compression bufferView and every
// KHR_draco_mesh_compression primitive of the document is decoded (with the same decoders the
// importer uses) into plain bytes, the views and accessors are pointed at them, and the
// extensions leave the document. KHR_mesh_quantization stays: quantized data is plain glTF
// with that extension. skinlab does not re-encode: Debian's libdraco could, but a Draco
// re-encode requantizes the positions on every save, so repeated saves would drift.
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/util/result.h"

namespace skin {

struct Uncompressed {
  std::vector<unsigned char> bytes;  // the decoded data: the document's new last buffer
  std::vector<std::string> removed;  // the compression extensions that left the document
};

// `bufferBytes(i)` gives buffers[i]'s content. On return the document names one more buffer
// (index = the old count minus dropped fallbacks) for `bytes`, without a uri: the caller stores
// it. Meshopt fallback buffers nothing uses any more are dropped and buffer indices renumbered.
// A document without compression comes back unchanged with empty `bytes` and no new buffer.
Result<Uncompressed> uncompressDocument(nlohmann::ordered_json& doc,
                                        const std::function<Result<std::vector<unsigned char>>(size_t)>& bufferBytes);

}  // namespace skin
