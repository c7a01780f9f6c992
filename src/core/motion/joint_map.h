#pragma once
// Which source joint drives which target joint when motion moves from one skeleton to another:
// found automatically through the humanoid bones both skeletons have (humanoid.h), read from
// and saved to JSON, and overridden entry by entry by a (possibly partial) map file.
//
// The file (what writeJointMap writes; every part optional):
//   { "skinlabJointMap": 1,
//     "joints": [ {"bone": "leftUpperArm", "source": "LeftShoulder", "target": "arm_joint_L_1",
//                  "confidence": 1}, ... ],
//     "pairs": { "LeftElbow": "arm_joint_L_2", ... } }
// A "joints" entry needs a target and a bone or a source (a bone alone takes the source the
// automatic map found for it); "target": "" (or null) unmaps the bone or source it names.
// "pairs" are source-to-target names without bones. A file holding only string pairs at the top
// level ({"Hips": "torso_joint_1", ...}) is read as pairs too.
#include <string>
#include <vector>

#include "core/model.h"
#include "core/util/result.h"

namespace skin {

struct JointMapEntry {
  std::string bone;  // canonical humanoid bone (humanoid.h); "" for a custom pair
  std::string source, target;  // node names; target "" in an override: leave unmapped
  float confidence = 1;
};

struct JointMap {
  std::vector<JointMapEntry> entries;
};

// Every humanoid bone both models have, source joint to target joint, with the lower of the two
// matches' confidences. `targetSkin`: only that skin's joints on the target (-1: any skin's).
JointMap autoMap(const Model& source, const Model& target, int targetSkin = -1);

// `name` is what messages call the text (the file's name).
Result<JointMap> parseJointMap(const std::string& text, const std::string& name);
Result<JointMap> readJointMap(const std::string& path);
std::string jointMapToJson(const JointMap& map);
Status writeJointMap(const JointMap& map, const std::string& path);

// `automatic` with the file's entries in force: each replaces the entries that share its bone,
// source or target (or only removes them, for a target of ""); a bone without a source takes the
// source `automatic` had for that bone.
JointMap overrideJointMap(const JointMap& automatic, const JointMap& overrides);

// A name's node: a skin joint of that name first (glTF names need not be unique: RobotExpressive
// has a mesh node "Foot.L" beside the joint), else any node; -1 when none.
int findJointNode(const Model& model, const std::string& name);

// Every source and target name exists in its model, bones are canonical names, no target is
// driven twice. `where` prefixes the messages (a file name, "--map a.json"); the error names
// every unknown joint.
Status validateJointMap(const JointMap& map, const Model& source, const Model& target, const std::string& where);

}  // namespace skin
