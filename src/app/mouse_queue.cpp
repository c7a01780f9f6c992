#include "app/mouse_queue.h"

namespace skin::app {

bool MouseQueue::next(State& state) {
  if (events_.empty()) return false;
  while (!events_.empty()) {
    const Event e = events_.front();
    events_.pop_front();
    state.pos = e.pos;
    if (!e.isButton) continue;
    // A press and its release in one frame would never be seen down: one change per frame.
    state.down[e.button] = e.down;
    break;
  }
  return true;
}

}  // namespace skin::app
