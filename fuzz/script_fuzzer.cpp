// libFuzzer target over the viewer's test-script parser (skinlab MODEL --script FILE): any text
// parses to steps or to a message naming the line, and the steps it returns are ones the runner
// can take as they are (at least one drag step, no negative waits).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "app/script.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto steps = skin::app::parseScript(text, "fuzz.txt");
  if (!steps) {
    if (steps.error().message.rfind("fuzz.txt:", 0) != 0) std::abort();  // every message names the line
    return 0;
  }
  for (const auto& st : steps.value()) {
    using K = skin::app::ScriptStep::Kind;
    if (st.kind == K::Drag && st.count < 1) std::abort();
    if (st.kind == K::Wait && st.count < 0) std::abort();
    if (st.kind == K::WaitFor && st.count < 1) std::abort();
  }
  return 0;
}
