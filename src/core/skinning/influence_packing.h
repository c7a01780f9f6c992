#pragma once
// Influences in the fixed form the shaders read: 8 slots per vertex (JOINTS_0/1, WEIGHTS_0/1).
// A vertex with more keeps its 8 largest weights, renormalised; fewer are padded with zeros.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace skin {

struct PackedInfluences {
  std::vector<uint16_t> joints;  // vertexCount * 8
  std::vector<float> weights;    // vertexCount * 8, each row summing to 1
  size_t reducedVertices = 0;    // vertices that had more than 8 non-zero influences
};

// joints/weights: vertexCount rows of `influences` slots.
PackedInfluences packInfluences(const uint16_t* joints, const float* weights, size_t vertexCount, int influences);
// The same into memory of the caller's (vertexCount * 8 of each: a mapped GPU buffer, so a
// whole mesh's upload is written once, not packed and then copied); returns reducedVertices.
size_t packInfluencesInto(const uint16_t* joints, const float* weights, size_t vertexCount, int influences,
                          uint16_t* outJoints, float* outWeights);

}  // namespace skin
