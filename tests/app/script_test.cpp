// The viewer's input scripts parse to exact steps, and every mistake names its line.
#include <gtest/gtest.h>

#include "app/script.h"

namespace skin {
namespace {

using Kind = app::ScriptStep::Kind;

TEST(Script, ParsesEveryCommand) {
  auto s = app::parseScript(R"(# select the tip and drag it
move 400 300
command select Tip
drag left 400 300 460 250 5
key z ctrl
key z ctrl shift
scroll -2
wait 3
expect selected Tip
screenshot out/a.png
press middle
release middle
quit
)",
                            "t.txt");
  ASSERT_TRUE(s.ok()) << s.error().message;
  const auto& v = *s;
  ASSERT_EQ(v.size(), 12u);
  EXPECT_EQ(v[0].kind, Kind::Move);
  EXPECT_EQ(v[0].line, 2);
  EXPECT_EQ(v[1].name, "select");
  EXPECT_EQ(v[1].argument, "Tip");
  EXPECT_EQ(v[2].kind, Kind::Drag);
  EXPECT_EQ(v[2].count, 5);
  EXPECT_FLOAT_EQ(v[2].x1, 460);
  EXPECT_TRUE(v[3].ctrl);
  EXPECT_FALSE(v[3].shift);
  EXPECT_TRUE(v[4].shift);
  EXPECT_EQ(v[5].count, -2);
  EXPECT_EQ(v[7].kind, Kind::Expect);
  EXPECT_EQ(v[8].name, "out/a.png");
  EXPECT_EQ(v[9].button, app::Button::Middle);
  EXPECT_EQ(v[11].kind, Kind::Quit);
}

TEST(Script, ErrorsNameTheLine) {
  for (auto [text, want] : {std::pair{"move 1\n", "t.txt:1: move needs X Y"},
                            std::pair{"\n\ndrag left 1 2 3\n", "t.txt:3: drag needs"},
                            std::pair{"key notakey\n", "t.txt:1: key needs a key name"},
                            std::pair{"key a meta\n", "t.txt:1: unknown modifier 'meta'"},
                            std::pair{"jump\n", "t.txt:1: unknown command 'jump'"},
                            std::pair{"wait -1\n", "t.txt:1: wait needs FRAMES"}}) {
    auto s = app::parseScript(text, "t.txt");
    ASSERT_FALSE(s.ok()) << text;
    EXPECT_EQ(s.error().message.rfind(want, 0), 0u) << s.error().message;
  }
}

}  // namespace
}  // namespace skin
