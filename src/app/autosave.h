#pragma once
// Autosave of unsaved weight edits: a copy of the painted model in the config folder's
// autosave/ folder (with a note naming the file it came from), written at an interval while
// edits are unsaved, removed once they are saved or discarded, and offered for recovery at the
// next start.
#include <string>
#include <vector>

#include "core/util/result.h"

namespace skin::app {

struct ViewerState;

struct Recovery {
  std::string copy;    // the autosaved .glb
  std::string source;  // the file it was painted from ("" for the built-in rig)
  std::string saved;   // when, as local time text
};

std::string autosaveFolder();
// Writes the copy for the open model (the source is untouched).
Status autosave(const ViewerState& s);
// The copies a crash or a quit left behind.
std::vector<Recovery> findRecoveries();
void removeRecovery(const Recovery& r);
// The copy for the model at `path` ("" for the built-in rig), if any: after a save there is none.
void removeAutosaveOf(const std::string& path);

}  // namespace skin::app
