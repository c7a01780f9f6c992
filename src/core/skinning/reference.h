#pragma once
// The CPU reference kernels: written to be read and trusted. The fast kernels (fast.h) and the
// GPU shaders must match these.
//
// LBS: M = sum_k w_k * M_jk; p' = M p; n' = normalize(mat3(M) n) (as three.js and the Khronos
//      sample viewer do; exact for rotations and uniform scale).
// DQS (Kavan et al. 2008, two-phase for scale): the influence with the largest weight is the
//      pivot; dual quaternions on the other hemisphere from the pivot are negated; the blend
//      b = sum_k s_k w_k q_jk is divided by |b.real|; the stretch S = sum_k w_k S_jk is applied first
//      in bind space, so p' = b(S p); normals n' = normalize(rot(b, cofactor(S) n)). A vertex that
//      touches a mirrored joint (det <= 0) is skinned with LBS.
#include <vector>

#include "core/skinning/job.h"
#include "core/skinning/palette.h"

namespace skin {

void skinLbsReference(const SkinningJob& job, const std::vector<glm::mat4>& jointMatrices);
void skinDqsReference(const SkinningJob& job, const DqsPalette& palette);

// One vertex of each, shared by the reference loops and by the fast kernels' fallbacks.
void lbsVertex(const SkinningJob& job, const glm::mat4* palette, size_t v);
void dqsVertex(const SkinningJob& job, const DqsPalette& palette, size_t v);

}  // namespace skin
