#pragma once
// The automatic-weight methods as one table: the command line's --method, the viewer's panel,
// its worker job and the help all read it, so adding a method is one entry.
#include <string>
#include <vector>

#include "core/model.h"
#include "core/weights/bones.h"
#include "core/weights/envelope.h"
#include "core/weights/heat.h"

namespace skin::weights {

struct AutoWeightsMethod {
  std::string id;           // "heat": command lines, scripts
  std::string label;        // "Bone heat": the panel
  std::string description;  // for help texts
  bool usesEnvelopes;       // reads the bones' envelopes (the panel edits them)
  // Weights for one primitive in bind space; `envelopes` has one per bone when usesEnvelopes.
  WeightResult (*compute)(const Primitive& prim, const std::vector<Bone>& bones, const std::vector<Envelope>& envelopes,
                          int maxInfluences, const Progress& progress);
};

const std::vector<AutoWeightsMethod>& autoWeightsMethods();
// The method with this id, or null.
const AutoWeightsMethod* findAutoWeightsMethod(const std::string& id);
// "envelope|heat|bbw", or with another separator.
std::string autoWeightsMethodIds(const std::string& separator = "|");

}  // namespace skin::weights
