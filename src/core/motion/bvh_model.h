#pragma once
// A BVH file as a skinlab Model: a stick-figure skeleton with one skin over every joint (so the
// viewer's skeleton overlay, joint tree and selection work without a mesh) and one animation.
//
// The Model:
//   nodes      one per BVH joint in file order, End Sites included (named "<parent>_End");
//              rest = translation OFFSET x scale, identity rotation, unit scale.
//   nodeOrder  file order (parents first); one Scene {name = file stem, roots = every ROOT (0 for
//              the usual single hierarchy)}, defaultScene 0; path = the file's path.
//   skins[0]   name = file stem, joints = every node in order, inverseBind = inverse of each
//              node's rest world matrix, root = 0, skeleton = 0. No meshes.
//   animations[0] (when the file has frames): name = file stem, fileIndex -1, edited false,
//              LINEAR samplers with one key per frame at i x frameTime: a rotation channel for
//              every joint with rotation channels, a translation channel for every joint with
//              position channels; start 0, end (frames - 1) x frameTime.
#include <string>

#include "core/model.h"
#include "core/motion/bvh.h"
#include "core/motion/bvh_units.h"
#include "core/util/result.h"

namespace skin {

struct BvhImport {
  Model model;
  BvhUnits units;
  int frames = 0;
  double frameTime = 0.0;
};

// A joint's local rotation at one frame from its rotation channels, composed in the file's
// channel order: "Zrotation Xrotation Yrotation" gives R = Rz * Rx * Ry (angles in degrees).
glm::dquat bvhLocalRotation(const BvhMotion& motion, const BvhJoint& joint, int frame);

// A joint's local translation at one frame, in file units: OFFSET plus its position channels
// (components without a channel are 0).
glm::dvec3 bvhLocalTranslation(const BvhMotion& motion, const BvhJoint& joint, int frame);

// `path` is the file's path (model.path; its stem names the skin, scene and animation).
// scale: metres per file unit; 0 = detectUnits. A negative, non-finite or absurd (> 1e6) scale
// is an error. A file with 0 frames loads as a rest pose without an animation (a warning).
Result<BvhImport> bvhToModel(const BvhMotion& motion, const std::string& path, double scale, Warnings& warnings);
Result<BvhImport> bvhToModel(const BvhMotion& motion, const std::string& path, double scale);

// readBvh + bvhToModel; the parser's warnings and the assumed unit go into `warnings`.
Result<BvhImport> importBvh(const std::string& path, double scale, Warnings& warnings);

}  // namespace skin
