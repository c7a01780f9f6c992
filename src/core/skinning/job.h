#pragma once
// A skinning job (after ozz-animation's SkinningJob): plain spans in and out, no allocation,
// no ownership. Shapes: V = vertexCount, K = influences (slots per vertex).
#include <cstddef>
#include <cstdint>
#include <string>

#include <glm/glm.hpp>

namespace skin {

struct SkinningJob {
  size_t vertexCount = 0;
  int influences = 0;                    // K >= 1
  const glm::vec3* positions = nullptr;  // V rest (bind-space) positions
  const glm::vec3* normals = nullptr;    // V unit normals, or null
  const glm::vec4* tangents = nullptr;   // V tangents (w = handedness), or null
  const uint16_t* joints = nullptr;      // V*K palette indices, each < palette size
  const float* weights = nullptr;        // V*K weights, each row summing to 1
  glm::vec3* outPositions = nullptr;     // V skinned positions
  glm::vec3* outNormals = nullptr;       // V unit normals; required when normals is set
  glm::vec4* outTangents = nullptr;      // V tangents; required when tangents is set

  // Empty when the job can run against a palette of `paletteSize` joints; else what is wrong.
  // Checks every joint index, so call it once per mesh, not per frame.
  std::string validate(size_t paletteSize) const;
};

}  // namespace skin
