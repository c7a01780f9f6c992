// The motion-import entries of the viewer's action table and its queries (app/motion_import.h):
// `import-motion PATH`, `motion-map TARGET SOURCE|none`, `motion-map-save PATH`,
// `motion-map-load PATH`, `retarget`; `motion`, `motion_map:TARGET`, `limb_error`.
#include "app/action_arguments.h"
#include "app/motion_import.h"

namespace skin::app {

std::vector<Action> motionActions() {
  using C = ActionContext;
  using A = const std::string&;
  return {
      {"import-motion", "PATH", "read a BVH file and retarget it onto the open rig as a new clip", true,
       [](C& c, A a) -> Status {
         if (a.empty()) return Error{"import-motion needs a BVH file"};
         return importMotion(c.s, a);
       }},
      {"motion-map", "TARGET SOURCE|none", "which motion joint drives a rig joint (none: it keeps its rest pose)", true,
       [](C& c, A a) -> Status {
         const auto space = a.rfind(' ');
         if (space == std::string::npos) return Error{"motion-map needs TARGET SOURCE (or none)"};
         const std::string source = a.substr(space + 1);
         return setMotionMapEntry(c.s, a.substr(0, space), source == "none" ? "" : source);
       }},
      {"motion-map-save", "PATH", "write the joint map as JSON", false, [](C& c, A a) { return saveMotionMap(c.s, a); }},
      {"motion-map-load", "PATH", "a joint map file over the automatic map", true,
       [](C& c, A a) { return loadMotionMap(c.s, a); }},
      {"retarget", "", "retarget the imported motion again with the map as it is", true,
       [](C& c, A) { return retargetAgain(c.s); }},
  };
}

std::vector<Query> motionQueries() {
  using C = ActionContext;
  using A = const std::string&;
  return {
      {"motion", "the imported motion's file name, or none",
       [](C& c, A) -> std::string {
         if (!c.s.motion) return "none";
         const auto slash = c.s.motion->path.find_last_of('/');
         return slash == std::string::npos ? c.s.motion->path : c.s.motion->path.substr(slash + 1);
       }},
      {"motion_map", "motion_map:TARGET, the motion joint driving a rig joint, or none",
       [](C& c, A a) -> std::string {
         if (!c.s.motion) return "none";
         for (const auto& e : c.s.motion->map.entries)
           if (e.target == a) return e.source;
         return "none";
       }},
      {"limb_error", "the last retarget's limb direction error: mean M deg, max X deg, or none",
       [](C& c, A) -> std::string {
         const std::string s = limbErrorSummary(c.s);
         return s.empty() ? "none" : s;
       }},
      {"limb_error_ok", "yes when the limb direction error is within 5 deg mean and 15 deg max",
       [](C& c, A) -> std::string {
         if (!c.s.motion || !c.s.motion->report) return "none";
         const auto& r = *c.s.motion->report;
         return r.limbMeanDeg <= 5 && r.limbMaxDeg <= 15 ? "yes" : "no";
       }},
  };
}

}  // namespace skin::app
