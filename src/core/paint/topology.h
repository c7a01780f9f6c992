#pragma once
// Painting's topology is the shared one (core/mesh/topology.h); these names keep the painting
// code, which spells them paint::, pointing at it.
#include "core/mesh/topology.h"

namespace skin::paint {

using skin::buildTopology;
using skin::island;
using skin::Topology;
using skin::weldTopology;

}  // namespace skin::paint
