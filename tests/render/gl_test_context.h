#pragma once
// One headless OSMesa context per render test binary (what CI has: no display, no GPU).
#include <gtest/gtest.h>

#include "render/context/context.h"

namespace skin::test {

inline render::Context& glContext() {
  static auto context = [] {
    render::ContextRequest r;
    r.backend = "osmesa";
    auto c = render::createContext(r);
    if (!c) {
      ADD_FAILURE() << c.error().message;
      std::abort();
    }
    return std::move(*c);
  }();
  return *context;
}

}  // namespace skin::test
