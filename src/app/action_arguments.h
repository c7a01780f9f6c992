#pragma once
// Parsing the arguments of the viewer's actions, shared by the files that define them.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "app/actions.h"

namespace skin::app::args {

inline bool parseOnOff(const std::string& a, bool current) {
  if (a == "on" || a == "true" || a == "1") return true;
  if (a == "off" || a == "false" || a == "0") return false;
  return !current;  // no argument: toggle
}

inline bool number(const std::string& a, float& out) {
  char* end = nullptr;
  out = std::strtof(a.c_str(), &end);
  return !a.empty() && *end == 0 && std::isfinite(out);
}

inline Status needsHost(const ActionContext& c, const std::string& name) {
  if (c.host) return Ok{};
  return Error{name + " needs the viewer's window"};
}

// A choice among named values: `what` names the action in the error.
template <class T>
Status choose(const std::map<std::string, T>& values, const std::string& a, const std::string& what, T& out) {
  auto it = values.find(a);
  if (it != values.end()) {
    out = it->second;
    return Ok{};
  }
  std::string names;
  for (const auto& [k, v] : values) names += (names.empty() ? "" : ", ") + k;
  return Error{what + " needs one of " + names};
}

inline Status methodArgument(const std::string& a, const std::string& what, Method& out) {
  if (auto m = findMethod(a)) {
    out = *m;
    return Ok{};
  }
  return Error{what + " needs a method: " + methodChoices()};
}

inline Status skinSlot(const ActionContext& c, const std::string& joint, uint16_t& slot) {
  const int node = findNode(c.s, joint), skin = activeSkin(c.s);
  if (node < 0 || skin < 0) return Error{"no joint '" + joint + "'"};
  const int j = skinSlotOf(c.s.doc.model.skins[skin], node);
  if (j < 0) return Error{"'" + joint + "' is not a joint of the skin"};
  slot = static_cast<uint16_t>(j);
  return Ok{};
}

inline Status toggle(bool& flag, const std::string& a) {
  flag = parseOnOff(a, flag);
  return Ok{};
}

}  // namespace skin::app::args

namespace skin::app {
// The weight-painting entries of the action table (painting_actions.cpp).
std::vector<Action> paintingActions();
// The camera (camera_actions.cpp): framing, views, its own undo history, and the queries.
std::vector<Action> cameraActions();
std::vector<Query> cameraQueries();
// Queries about painted surfaces of several primitives (painting_queries.cpp).
std::vector<Query> paintingQueries();
// Binding a mesh to a skin (binding_actions.cpp).
std::vector<Action> bindingActions();
// Sweeps (sweep_actions.cpp): the actions and the queries.
std::vector<Action> sweepActions();
std::vector<Query> sweepQueries();
// Keyframing (keying_actions.cpp): the actions and the queries.
std::vector<Action> keyingActions();
std::vector<Query> keyingQueries();
// Motion import and retargeting (motion_actions.cpp): the actions and the queries.
std::vector<Action> motionActions();
std::vector<Query> motionQueries();
}  // namespace skin::app
