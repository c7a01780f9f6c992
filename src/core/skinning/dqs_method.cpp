// Dual quaternion skinning (Kavan et al. 2008), two-phase for joints that carry scale; see
// reference.h for the rules (pivot, hemisphere, stretch, the LBS fallback for mirrored joints).
#include "core/skinning/fast.h"
#include "core/skinning/method.h"
#include "core/skinning/reference.h"

namespace skin {

const SkinningMethod kDqsMethod = {
    "dqs",
    "DQS",
    "dual quaternion skinning",
    [](const SkinningJob& job, const JointFrame& joints, const MethodData*, int) {
      skinDqsReference(job, joints.dqs());
    },
    [](const SkinningJob& job, const JointFrame& joints, const MethodData*, int threads) {
      skinDqs(job, joints.dqs(), threads);
    },
    nullptr,
    {"dqs", "dqs.glsl", ""},
};

}  // namespace skin
