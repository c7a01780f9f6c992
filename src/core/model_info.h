#pragma once
// The report `skinlab info` prints.
#include <string>

#include "core/model.h"
#include "core/util/result.h"

namespace skin {

// Largest number of non-zero weights on any vertex of the primitive.
int maxInfluencesUsed(const Primitive& prim);

std::string describeModel(const Model& model, const Warnings& warnings);

}  // namespace skin
