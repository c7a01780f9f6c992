#pragma once
// Motion capture onto the open rig (File > Import Motion): a BVH file read, its joints mapped
// onto the rig's (automatically by names or the VRM humanoid map, each entry changeable, the map
// saved and loaded as JSON), retargeted into a new clip of the rig that plays, compares and saves
// like any other, with the quality report beside it. Retargeting again after a map change
// replaces that clip's keys, one undo step.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/motion/bvh_model.h"
#include "core/motion/joint_map.h"
#include "core/motion/retarget.h"

namespace skin::app {

struct ViewerState;

struct MotionImport {
  std::string path;                        // the BVH file
  std::shared_ptr<const BvhImport> source;  // its skeleton and motion
  JointMap automatic;                      // what the names (or the VRM map) gave
  JointMap map;                            // what is used: automatic with the user's changes
  RetargetOptions options;
  std::optional<RetargetReport> report;    // of the last retarget
  std::vector<std::string> notes;
  int clip = -1;         // the clip it made (index into doc.model.animations)
  std::string clipName;  // and its name: an index whose clip is another now (undone) is not reused
};

// Reads `path`, maps it onto the open rig and makes the new clip (opened on the timeline).
Status importMotion(ViewerState& s, const std::string& path);
// Retargets with the map and options as they are now, into the import's clip (or a new one).
Status retargetAgain(ViewerState& s);
// Sets which source joint drives `target` ("" leaves it unmapped); retargets again.
Status setMotionMapEntry(ViewerState& s, const std::string& target, const std::string& source);
Status saveMotionMap(const ViewerState& s, const std::string& path);
// A map file over the automatic map (a partial file changes only the joints it names).
Status loadMotionMap(ViewerState& s, const std::string& path);
// "mean 2.1 deg, max 9.8 deg" for the limbs, or "" before any retarget.
std::string limbErrorSummary(const ViewerState& s);

}  // namespace skin::app
