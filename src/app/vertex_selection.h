#pragma once
// Vertex selection in the viewer (paint mode's Select tool, B): a click selects the vertex under
// the pointer, a drag a box, Alt+drag a lasso, front-facing vertices only unless "through" is on;
// Shift adds, Ctrl takes away. Grow and shrink by mesh neighbours, select by the selected
// joint's influence. Kept per vertex of each primitive (ModelState::vertexSelection), so it
// survives posing; fills and the whole-mesh operations act on it when there is one.
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "app/paint_groups.h"
#include "app/viewer_state.h"
#include "app/viewport_rect.h"
#include "core/paint/selection.h"

namespace skin::app {

enum class SelectMode { Replace, Add, Subtract };

size_t selectedVertexCount(const ViewerState& s);
bool hasVertexSelection(const ViewerState& s);
// The flags of one primitive (empty when nothing of it is selected).
const std::vector<char>* vertexSelectionOf(const ViewerState& s, int mesh, int primitive);
// The selection over a surface's parts (app/paint_groups.h), in its numbering; empty when none
// of its vertices is selected.
std::vector<char> selectionOver(const ViewerState& s, const PaintGroup& group, const paint::Parts& parts);

// Vertices inside `polygon` (window pixels) in viewport `v`, as the viewport shows them posed.
void selectInPolygon(ViewerState& s, const ui::ViewportRect& v, const std::vector<glm::vec2>& polygon, SelectMode mode);
// The vertex of a pick (and its welded copies); a miss with Replace clears the selection.
void selectAtHit(ViewerState& s, const RayHit& hit, SelectMode mode);

enum class SelectionOp { All, None, Invert, Grow, Shrink };
void editVertexSelection(ViewerState& s, SelectionOp op);
// Every vertex where the selected joint weighs more than `threshold` (replacing the selection);
// false when no joint of a skin is selected.
bool selectByInfluence(ViewerState& s, float threshold);

// The selection's influences over every primitive (joint names, average and range), largest
// average first, for the inspector.
struct SelectionInfluence {
  std::string joint;
  float average = 0, min = 0, max = 0;
};
std::vector<SelectionInfluence> selectionInfluences(ViewerState& s);

}  // namespace skin::app
