// Each headless backend gives a 3.3+ core context through the same interface, and a wrong name
// is a clear error. (The viewer's GLFW backend is tested with the viewer, under Xvfb.)
#include <gtest/gtest.h>

#include "render/context/context.h"
#include "render/gl/gl.h"

namespace skin {
namespace {

void expectCoreContext(const char* backend) {
  render::ContextRequest r;
  r.backend = backend;
  auto c = render::createContext(r);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_STREQ((*c)->backend(), backend);
  GLint major = 0, minor = 0, profile = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_TRUE(major > 3 || (major == 3 && minor >= 3)) << major << "." << minor;
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
  std::printf("[ context ] %s: %s\n", backend, render::describeCurrentContext().c_str());
}

TEST(Context, OsmesaGivesCore33) { expectCoreContext("osmesa"); }
// scripts/test installs Mesa's EGL driver (libegl-mesa0), so surfaceless EGL must work too.
TEST(Context, EglGivesCore33) { expectCoreContext("egl"); }

TEST(Context, UnknownBackendIsAnError) {
  render::ContextRequest r;
  r.backend = "vulkan";
  auto c = render::createContext(r);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message.find("expected auto, osmesa, egl or glfw"), std::string::npos);
}

}  // namespace
}  // namespace skin
