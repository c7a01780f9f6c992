// The OBJ contract of `skinlab bake`, and atomic writes that never leave half a file.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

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

std::string readAll(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

size_t regularFiles(const fs::path& dir) {
  size_t files = 0;
  for (auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  return files;
}

TEST(AtomicWrite, ReplacesWholeOrNotAtAll) {
  fs::path dir = fs::temp_directory_path() / ("skinlab-atomic-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::path f = dir / "out.obj";
  ASSERT_TRUE(writeFileAtomic(f.string(), "first\n").ok());
  ASSERT_TRUE(writeFileAtomic(f.string(), "second\n").ok());
  EXPECT_EQ(readAll(f), "second\n");

  // A write that fails halfway (the file-size limit stops it after 64 KiB of 1 MiB): the target
  // keeps its old contents whole and the partial temporary file is gone.
  {
    struct rlimit old {};
    ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
    struct rlimit small = old;
    small.rlim_cur = 64 << 10;
    auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);  // write() then fails with EFBIG
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    Status partial = writeFileAtomic(f.string(), std::string(1 << 20, 'x'));
    ::setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, oldHandler);
    ASSERT_FALSE(partial.ok());
    EXPECT_NE(partial.error().message.find("write failed"), std::string::npos) << partial.error().message;
    EXPECT_EQ(readAll(f), "second\n");
    EXPECT_EQ(regularFiles(dir), 1u);
  }

  // A write whose rename cannot happen (the target is a folder that holds a file): the folder and
  // its file are untouched and the written temporary file is gone.
  {
    fs::create_directories(dir / "taken.obj");
    std::ofstream(dir / "taken.obj" / "inside") << "keep\n";
    Status renamed = writeFileAtomic((dir / "taken.obj").string(), "data");
    ASSERT_FALSE(renamed.ok());
    EXPECT_NE(renamed.error().message.find("rename"), std::string::npos) << renamed.error().message;
    EXPECT_TRUE(fs::is_directory(dir / "taken.obj"));
    EXPECT_EQ(readAll(dir / "taken.obj" / "inside"), "keep\n");
    EXPECT_EQ(regularFiles(dir), 1u);
    fs::remove_all(dir / "taken.obj");
  }

  // A write into a folder that does not exist fails with the file's name and leaves nothing.
  Status bad = writeFileAtomic((dir / "missing" / "x.obj").string(), "data");
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("x.obj"), std::string::npos);
  EXPECT_EQ(regularFiles(dir), 1u);
  EXPECT_EQ(readAll(f), "second\n");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace skin
