#pragma once
// Opening and saving as the panels ask for them (File menu, Ctrl+S, the dialogs, a dropped
// file): an open with unsaved edits asks first, Save without a file is Save As, a save clears
// the autosaved copy and a recovered copy once it is saved where it belongs.
#include "app/actions.h"

namespace skin::app {

// Carries out the open and save requests in the state; true when the document's file changed.
bool carryOutFileRequests(ActionContext& c);

}  // namespace skin::app
