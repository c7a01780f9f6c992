// Linear blend skinning: M = sum_k w_k M_k; p' = M p; n' = normalize(mat3(M) n), as three.js
// and the Khronos sample viewer do (exact for rotations and uniform scale).
#include "core/skinning/fast.h"
#include "core/skinning/method.h"
#include "core/skinning/reference.h"

namespace skin {

const SkinningMethod kLbsMethod = {
    "lbs",
    "LBS",
    "linear blend skinning",
    [](const SkinningJob& job, const JointFrame& joints, const MethodData*, int) {
      skinLbsReference(job, joints.matrices());
    },
    [](const SkinningJob& job, const JointFrame& joints, const MethodData*, int threads) {
      skinLbs(job, joints.matrices(), threads);
    },
    nullptr,
    {"lbs", "lbs.glsl", ""},
};

}  // namespace skin
