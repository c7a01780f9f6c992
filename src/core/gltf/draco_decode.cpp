#include "core/gltf/draco_decode.h"

#include <atomic>
#include <chrono>
#include <cstring>
#include <draco/compression/decode.h>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <draco/mesh/mesh.h>

namespace skin::gltf {
namespace {

template <class T>
bool convert(const draco::PointAttribute& att, uint32_t points, int components, std::vector<unsigned char>& out) {
  if (!att.is_mapping_identity() && att.indices_map_size() < points) return false;
  out.resize(size_t(points) * components * sizeof(T));
  T value[16] = {};
  for (uint32_t i = 0; i < points; ++i) {
    const draco::AttributeValueIndex v = att.mapped_index(draco::PointIndex(i));
    if (v.value() >= att.size()) return false;
    std::memset(value, 0, sizeof(value));
    if (!att.ConvertValue<T>(v, static_cast<int8_t>(components), value)) return false;
    std::memcpy(out.data() + size_t(i) * components * sizeof(T), value, components * sizeof(T));
  }
  return true;
}

bool convertAs(int componentType, const draco::PointAttribute& att, uint32_t points, int components,
               std::vector<unsigned char>& out) {
  switch (componentType) {
    case 5120: return convert<int8_t>(att, points, components, out);
    case 5121: return convert<uint8_t>(att, points, components, out);
    case 5122: return convert<int16_t>(att, points, components, out);
    case 5123: return convert<uint16_t>(att, points, components, out);
    case 5125: return convert<uint32_t>(att, points, components, out);
    case 5126: return convert<float>(att, points, components, out);
    default: return false;
  }
}

}  // namespace

static Result<DracoPrimitive> decodeNow(const unsigned char* bytes, size_t length,
                                 const std::vector<DracoAttributeRequest>& attributes) {
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(bytes), length);
  auto type = draco::Decoder::GetEncodedGeometryType(&buffer);
  if (!type.ok()) return Error{"not Draco data (" + type.status().error_msg_string() + ")"};
  if (type.value() != draco::TRIANGULAR_MESH) return Error{"the Draco data is a point cloud, not a triangle mesh"};
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok()) return Error{"Draco cannot decode it: " + decoded.status().error_msg_string()};
  const draco::Mesh& mesh = *decoded.value();

  DracoPrimitive out;
  out.points = mesh.num_points();
  out.indices.resize(size_t(mesh.num_faces()) * 3);
  for (draco::FaceIndex f(0); f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const uint32_t i = mesh.face(f)[k].value();
      if (i >= out.points)
        return Error{"Draco face " + std::to_string(f.value()) + " names vertex " + std::to_string(i) + " of " +
                     std::to_string(out.points)};
      out.indices[size_t(f.value()) * 3 + k] = i;
    }
  for (const auto& request : attributes) {
    if (request.dracoId < 0 || request.dracoId > 0xFFFFFFFFll)
      return Error{"attributes." + request.name + ": " + std::to_string(request.dracoId) + " is not a Draco attribute id"};
    const draco::PointAttribute* att = mesh.GetAttributeByUniqueId(static_cast<uint32_t>(request.dracoId));
    if (!att)
      return Error{"attributes." + request.name + ": the Draco data has no attribute with id " +
                   std::to_string(request.dracoId)};
    if (request.components < 1 || request.components > 16)
      return Error{"attributes." + request.name + ": unsupported accessor type"};
    out.data.emplace_back();
    if (!convertAs(request.componentType, *att, out.points, request.components, out.data.back()))
      return Error{"attributes." + request.name + ": the Draco attribute (" + std::to_string(att->num_components()) +
                   " components) cannot be read as the accessor's component type " +
                   std::to_string(request.componentType)};
  }
  return out;
}

// Debian's libdraco 1.5.5 trusts counts it reads from the stream: a malformed one (found by
// fuzz/importer_fuzzer.cpp) makes its texture-coordinate predictor loop over up to 2^31
// "orientations" for many seconds, with no way to stop it from outside. So the decode runs on a
// worker with a deadline; past it the import gets an error at once and the worker, which owns
// its copy of the data, finishes on its own. While one such worker runs, further Draco data is
// refused at once, so hostile files cannot pile them up.
namespace {

std::atomic<int> runawayDecodes{0};

struct DecodeJob {
  std::vector<unsigned char> bytes;
  std::vector<DracoAttributeRequest> attributes;
  std::optional<Result<DracoPrimitive>> result;
  std::mutex mutex;
  bool abandoned = false;
};

}  // namespace

Result<DracoPrimitive> decodeDraco(const unsigned char* bytes, size_t length,
                                   const std::vector<DracoAttributeRequest>& attributes) {
  if (runawayDecodes.load() > 0)
    return Error{"refused: libdraco is still busy with earlier malformed Draco data of this session (try again in a few seconds)"};
  auto job = std::make_shared<DecodeJob>();
  job->bytes.assign(bytes, bytes + length);
  job->attributes = attributes;
  std::promise<void> done;
  std::future<void> finished = done.get_future();
  std::thread worker([job, done = std::move(done)]() mutable {
    auto r = decodeNow(job->bytes.data(), job->bytes.size(), job->attributes);
    std::lock_guard<std::mutex> lock(job->mutex);
    job->result.emplace(std::move(r));
    if (job->abandoned) --runawayDecodes;
    done.set_value();
  });
  // Real files decode at tens of MB/s; this is ample for them under the sanitizers too.
  const auto deadline = std::chrono::milliseconds(3000 + length / 1000);
  if (finished.wait_for(deadline) != std::future_status::ready) {
    std::lock_guard<std::mutex> lock(job->mutex);
    if (!job->result) {
      job->abandoned = true;
      ++runawayDecodes;
      worker.detach();
      return Error{"libdraco did not finish decoding it within " + std::to_string(deadline.count() / 1000) +
                   " s (malformed Draco data; Debian's libdraco 1.5.5 loops over counts read from the stream)"};
    }
  }
  worker.join();
  return std::move(*job->result);
}

}  // namespace skin::gltf
