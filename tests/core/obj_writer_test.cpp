// The OBJ contract of `skinlab bake`, and atomic writes that never leave half a file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/mesh/obj_writer.h"
#include "core/util/text.h"

namespace skin {
namespace {

namespace fs = std::filesystem;

Model twoTriangleModel() {
  Model m;
  m.nodes.resize(3);
  m.nodes[1].mesh = 0;
  m.nodes[1].skin = 0;
  m.nodes[2].mesh = 0;
  m.nodes[2].skin = 0;
  Primitive p;
  p.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  p.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  p.indices = {0, 1, 2};
  p.influences = 4;
  p.joints.assign(12, 0);
  p.weights = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  m.meshes.push_back(Mesh{"tri", {p}, {}});
  return m;
}

TEST(Obj, FollowsTheContract) {
  Model m = twoTriangleModel();
  std::vector<SkinnedDraw> draws(2);
  draws[0].node = 1;
  draws[0].primitive = 0;
  draws[1].node = 2;
  draws[1].primitive = 0;
  DeformedPrimitive a{{{0.123456789f, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}}, {}};
  DeformedPrimitive b{{{0, 0, 2}, {1, 0, 2}, {0, 1, 2}}, {}, {}};
  std::string obj = formatObj(m, draws, {a, b});
  std::istringstream in(obj);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);)
    if (!l.empty() && l[0] != '#') lines.push_back(l);
  ASSERT_EQ(lines.size(), 1 + 3 + 3 + 1 + 1 + 3 + 1u);
  EXPECT_EQ(lines[0], "o node1_prim0");
  EXPECT_EQ(lines[1], "v 0.123456791 0 0");  // 9 significant digits of the float
  EXPECT_EQ(lines[4], "vn 0 0 1");
  EXPECT_EQ(lines[7], "f 1//1 2//2 3//3");
  EXPECT_EQ(lines[8], "o node2_prim0");
  EXPECT_EQ(lines[12], "f 4 5 6");  // indices run over all v lines of the file
}

TEST(Obj, FormatG9) {
  EXPECT_EQ(formatG9(1.0 / 3.0), "0.333333333");
  EXPECT_EQ(formatG9(-0.0), "0");
  EXPECT_EQ(formatG9(1e-12), "1e-12");
}

TEST(AtomicWrite, ReplacesWholeOrNotAtAll) {
  fs::path dir = fs::temp_directory_path() / ("skinlab-atomic-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::path f = dir / "out.obj";
  ASSERT_TRUE(writeFileAtomic(f.string(), "first\n").ok());
  ASSERT_TRUE(writeFileAtomic(f.string(), "second\n").ok());
  std::ifstream in(f);
  std::string s((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(s, "second\n");
  // A write that cannot happen leaves no temporary file and no partial target.
  Status bad = writeFileAtomic((dir / "missing" / "x.obj").string(), "data");
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("x.obj"), std::string::npos);
  size_t files = 0;
  for (auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace skin
