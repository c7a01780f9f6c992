#pragma once
// Key codes as ImGui's GLFW backend puts them in io.KeysDown (GLFW's own values); the viewer
// checks them against GLFW's header, and the script runner and the null-backend tests use them
// without including GLFW.
#include <string>

namespace skin::app::keys {

constexpr int kSpace = 32, kEscape = 256, kEnter = 257, kTab = 258, kBackspace = 259, kDelete = 261;
constexpr int kRight = 262, kLeft = 263, kDown = 264, kUp = 265, kHome = 268, kEnd = 269, kF1 = 290;
constexpr int kLeftShift = 340, kLeftControl = 341, kLeftAlt = 342;
// Letters and digits are their upper-case ASCII codes ('A' = 65).
constexpr int letter(char c) { return c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c; }

// The code of a script key name (a-z, 0-9, f1-f12, space, enter, ...); -1 when unknown.
int fromName(const std::string& name);

}  // namespace skin::app::keys
