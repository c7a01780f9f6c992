#pragma once
// The backends createContext() chooses from; each lives in its own file.
#include "render/context/context.h"

namespace skin::render {
Result<std::unique_ptr<Context>> createOsmesaContext(const ContextRequest& request);
Result<std::unique_ptr<Context>> createEglContext(const ContextRequest& request);
Result<std::unique_ptr<Context>> createGlfwContext(const ContextRequest& request);
}  // namespace skin::render
