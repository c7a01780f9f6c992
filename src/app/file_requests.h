#pragma once
// Saving the document as the panels and actions ask for it: Save over the model's own file
// (Save As for the built-in rig), Save As elsewhere; both clear the autosaved copy, and a
// recovered copy once it is saved where it belongs.
#include "app/ui_state.h"
#include "app/viewer_state.h"

namespace skin::app {

void saveDocument(ViewerState& s, UiState& ui);
// `path` as the Save As dialog gives it: it has asked about replacing.
void saveDocumentAs(ViewerState& s, const std::string& path);

}  // namespace skin::app
