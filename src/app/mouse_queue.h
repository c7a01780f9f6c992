#pragma once
// Mouse events in the order they happened, handed to ImGui one button change per frame. ImGui
// 1.86 has no input queue: its GLFW backend reads the pointer's position once a frame, so a
// press followed by a move before the frame was taken where the pointer ended up, and a click on
// a joint missed it. The window's callbacks queue every move and button change here with the
// position it happened at; each frame takes the events up to and including the first button
// change, so the press lands where it was made and the moves after it come in the next frame.
// Free of GLFW and ImGui, so that tests can feed it.
#include <array>
#include <deque>

#include <glm/glm.hpp>

namespace skin::app {

class MouseQueue {
 public:
  static constexpr int kButtons = 5;
  struct State {
    glm::vec2 pos{0.0f};
    std::array<bool, kButtons> down{};
  };

  void move(glm::vec2 pos) { events_.push_back({false, pos, 0, false}); }
  void button(int button, bool down, glm::vec2 pos) {
    if (button >= 0 && button < kButtons) events_.push_back({true, pos, button, down});
  }
  // This frame's pointer: `state` after the events up to and including the first button change
  // (after all of them when there is none). False when nothing was queued (state unchanged).
  bool next(State& state);
  bool pending() const { return !events_.empty(); }

 private:
  struct Event {
    bool isButton;
    glm::vec2 pos;
    int button;
    bool down;
  };
  std::deque<Event> events_;
};

}  // namespace skin::app
