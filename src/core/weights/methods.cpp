#include "core/weights/methods.h"

#include "core/weights/bbw.h"

namespace skin::weights {

const std::vector<AutoWeightsMethod>& autoWeightsMethods() {
  static const std::vector<AutoWeightsMethod> table = {
      {"envelope", "Envelope", "capsules around each bone, default radii from the mesh", true,
       [](const Primitive& p, const std::vector<Bone>& bones, const std::vector<Envelope>& envelopes, int k,
          const Progress&) {
         return envelopeWeights(bones, envelopes.size() == bones.size() ? envelopes : defaultEnvelopes(bones, p.positions),
                                p.positions, k);
       }},
      {"heat", "Bone heat", "bone heat (Baran and Popovic 2007)", false,
       [](const Primitive& p, const std::vector<Bone>& bones, const std::vector<Envelope>&, int k,
          const Progress& progress) -> WeightResult { return heatWeights(p, bones, k, progress); }},
      {"bbw", "Bounded biharmonic", "bounded biharmonic weights on the surface (Jacobson et al. 2011)", false,
       [](const Primitive& p, const std::vector<Bone>& bones, const std::vector<Envelope>&, int k,
          const Progress& progress) -> WeightResult { return bbwWeights(p, bones, k, progress); }},
  };
  return table;
}

const AutoWeightsMethod* findAutoWeightsMethod(const std::string& id) {
  for (const auto& m : autoWeightsMethods())
    if (m.id == id) return &m;
  return nullptr;
}

std::string autoWeightsMethodIds(const std::string& separator) {
  std::string s;
  for (const auto& m : autoWeightsMethods()) s += (s.empty() ? "" : separator) + m.id;
  return s;
}

}  // namespace skin::weights
