#pragma once
// Poses as JSON: joint (node) names to local translation, rotation (x, y, z, w) and scale. Saved
// atomically; loading matches nodes by name and reports names the model does not have.
//
// With an IkSetup the file also carries, under "ik", the joints' limits and the limbs' poles by
// joint name (angles in radians, axes in the joint's rest frame, poles in world space):
//   "ik": {"limits": {"forearm.L": {"type": "hinge", "axis": [1, 0, 0], "min": -0.087, "max": 2.618},
//                     "upper_arm.L": {"type": "cone", "axis": [0, 1, 0], "swing": 2.09, "twist": [-1.57, 1.57]},
//                     "hand.R": {"type": "none"}},
//          "poles": {"hand.L": [0.4, 1.2, -0.5]}}
// Files without it (every pose file before it) load exactly as before.
#include <string>

#include "core/model.h"
#include "core/rig/ik_setup.h"
#include "core/rig/pose.h"
#include "core/util/result.h"

namespace skin {

// Every node of every skin (by name; unnamed joints as "node<N>") with its local TRS.
std::string poseToJson(const Model& model, const Pose& pose);
Status savePose(const Model& model, const Pose& pose, const std::string& path);

// Applies the file's transforms onto `pose`; unknown names and malformed entries are warnings.
Status loadPose(const Model& model, const std::string& path, Pose& pose, Warnings& warnings);
Status poseFromJson(const Model& model, const std::string& text, const std::string& where, Pose& pose,
                    Warnings& warnings);

// The same with the IK setup: limits and poles of skin joints (others are not saved: they have
// no name in the file's joint set).
std::string poseToJson(const Model& model, const Pose& pose, const IkSetup& ik);
Status savePose(const Model& model, const Pose& pose, const IkSetup& ik, const std::string& path);

// The pose as above (a bad transform fails the whole load and changes nothing); then the file's
// limits and poles go over `ik` joint by joint (a "none" limit frees its joint; joints the file
// does not name keep theirs, and a file without "ik" leaves `ik` as it was). A limit or pole entry
// that is malformed or names no joint is a warning naming the file and the entry, and is skipped.
Status loadPose(const Model& model, const std::string& path, Pose& pose, IkSetup& ik, Warnings& warnings);
Status poseFromJson(const Model& model, const std::string& text, const std::string& where, Pose& pose, IkSetup& ik,
                    Warnings& warnings);

}  // namespace skin
