#pragma once
// Saving the document as the panels and actions ask for it: Save over the model's own file
// (Save As for the built-in rig), Save As elsewhere; both clear the autosaved copy, and a
// recovered copy once it is saved where it belongs. Writing over the model's own file when it
// changed on disk since it was loaded (another program, a checkout) asks first: the question
// (UiState::sourceChanged) stays open, and nothing is written, until it is answered.
#include "app/ui_state.h"
#include "app/viewer_state.h"

namespace skin::app {

void saveDocument(ViewerState& s, UiState& ui);
// `path` as the Save As dialog gives it: it has asked about replacing.
void saveDocumentAs(ViewerState& s, UiState& ui, const std::string& path);

// "Save and continue", each frame while one is pending and no dialog or question is open: saves
// the model (weights and clips; Save As for the built-in rig) and then the pose (File > Save
// Pose's browser) when they have unsaved edits, and once nothing is unsaved opens the model or
// quits as asked. A save cancelled or failed ends it, with a note, and nothing is dropped.
void continueAfterSave(ViewerState& s, UiState& ui);

// The answers to "changed on disk": overwrite it, save-as (the file browser, in the file's
// folder), or cancel. An error when no such question is open.
Status answerSourceChanged(ViewerState& s, UiState& ui, const std::string& answer);

}  // namespace skin::app
