#pragma once
// Poses as JSON: joint (node) names to local translation, rotation (x, y, z, w) and scale. Saved
// atomically; loading matches nodes by name and reports names the model does not have.
#include <string>

#include "core/model.h"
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

}  // namespace skin
