// Shader problems come back as errors with the driver's log, never as a crash or a black image.
#include <gtest/gtest.h>

#include "gl_test_context.h"
#include "render/gl/program.h"

namespace skin {
namespace {

TEST(Program, CompileErrorCarriesTheDriversLog) {
  test::glContext();
  auto p = render::gl::buildProgramFromSource("#version 330 core\nvoid main() { gl_Position = undefinedThing; }\n", "",
                                              {}, "broken.vert");
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error().message.find("broken.vert: compile failed"), std::string::npos) << p.error().message;
  EXPECT_NE(p.error().message.find("undefinedThing"), std::string::npos) << p.error().message;
}

TEST(Program, LinkErrorCarriesTheDriversLog) {
  test::glContext();
  // A function declared but defined nowhere compiles, then fails to link.
  auto p = render::gl::buildProgramFromSource("#version 330 core\nvec4 f();\nvoid main() { gl_Position = f(); }\n",
                                              "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1); }\n", {},
                                              "mismatch");
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error().message.find("mismatch: link failed"), std::string::npos) << p.error().message;
}

TEST(Program, EveryShippedProgramBuilds) {
  test::glContext();
  for (auto spec : {render::gl::ProgramSpec{"draw.vert", "shade.frag", {}},
                    render::gl::ProgramSpec{"capture.vert", "", {"tf_position", "tf_normal"}},
                    render::gl::ProgramSpec{"overlay.vert", "overlay.frag", {}}}) {
    auto p = render::gl::buildProgram(spec);
    EXPECT_TRUE(p.ok()) << p.error().message;
  }
  auto missing = render::gl::expandIncludes("nonexistent.vert");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("nonexistent.vert"), std::string::npos);
}

}  // namespace
}  // namespace skin
