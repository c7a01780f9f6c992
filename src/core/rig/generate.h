#pragma once
// Rigs the project makes itself (written to assets/ by `skinlab make-rigs`): small, exact,
// and built to show the textbook artifacts of LBS.
#include "core/model.h"

namespace skin {

// A closed cylinder along +x, length 2 and radius 0.25, with a two-joint chain: `Base` at
// x = 0 and `Tip` at x = 1 (the joint). Weights blend smoothly (smoothstep) over x in [0.6, 1.4].
// Animation 0 `twist` turns Tip about +x from 0 to 180 degrees over 2 s (candy wrapper),
// animation 1 `bend` turns it about +z from 0 to 150 degrees over 2 s (joint collapse).
struct CandyWrapperShape {
  static constexpr float kLength = 2.0f;
  static constexpr float kRadius = 0.25f;
  static constexpr float kJointX = 1.0f;
  static constexpr float kBlendHalfWidth = 0.4f;
  static constexpr float kDuration = 2.0f;
};
Model makeCandyWrapperRig();

// The candy wrapper with its cylinder cut in two primitives of one mesh at x = kSeamX, as an
// exporter splits a mesh by material: `Sleeve` (x up to the seam) and `Glove` (beyond it), the
// seam ring's vertices copied into both, at the same positions with the same weights. One node
// draws both under one skin: painting treats them as one surface (app/paint_groups.h).
struct GlovedArmShape {
  static constexpr float kSeamX = 1.25f;
};
Model makeGlovedArmRig();

// A tube along +y with a chain of 8 joints; every vertex has 8 non-zero influences (JOINTS_0 and
// JOINTS_1), Gaussian in the distance to each joint. Animation 0 `wave` bends the chain.
Model makeEightInfluenceRig();

// The candy wrapper's skeleton with the cylinder not bound yet, as Blender exports a mesh before
// it is parented to the armature: node `Cylinder` draws the mesh (coarser: 24 rings, 16 segments,
// no JOINTS/WEIGHTS) with its own transform (translation, rotation and non-uniform scale), the
// vertices stored so that in the world the cylinder lies where the skinned one does, and one
// morph target `Bulge` (default weight 0.5) that swells the middle. For `skinlab bind` and its
// tests (tests/data/unbound_candy_wrapper.glb).
Model makeUnboundCandyWrapperRig();

}  // namespace skin
