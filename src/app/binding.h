#pragma once
// Binding an unskinned mesh node to a skin in the viewer: started from the inspector's "Bind to
// skin" or the `bind` action, computed on a worker thread (BindJob), applied by the frame loop
// as one undo step; then every mirror of the model follows (modelChanged).
#include <string>

#include "app/viewer_state.h"

namespace skin::app {

// A node the viewer offers to bind: it draws a mesh and has no skin, and the file has a skin.
bool bindable(const ViewerState& s, int node);
// Starts binding `node` to `skin` with the automatic-weight method `method`; an error (nothing
// started) when it cannot be bound or a binding is being computed.
Status startBind(ViewerState& s, int node, int skin, const std::string& method);
// The frame loop: applies a finished binding (one undo step), or says why it failed.
void pollBind(ViewerState& s);
void cancelBind(ViewerState& s);
// The model's structure changed (a binding, or its undo): draws, posable nodes, the comparison,
// the painted surface follow; the GPU model sees Change::Model.
void modelChanged(ViewerState& s);

}  // namespace skin::app
