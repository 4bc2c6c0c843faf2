// Links: a small world as URL text that opens as the same world, and every kind of damage a
// link picks up on its way (cut short, changed, from a newer sandfall, too long) refused in one
// line naming it.
#include "sandfall/link.h"

#include <gtest/gtest.h>

#include "grid.h"
#include "sandfall/io.h"

namespace sandfall::test {
namespace {

WorldDef Def() {
  WorldDef def = DefaultWorldDef();
  def.materials = Materials();
  return def;
}

/// A sketch as a player paints one in the page: a wall and strokes of sand, water and oil (the
/// page's brush: radius 4, 60 % poured), run on.
World Sketch(int width = 300, int height = 200) {
  WorldDef def = Def();
  def.width = width, def.height = height;
  World w(def);
  const MaterialTable& m = w.Materials();
  Brush solid;
  solid.radius = 2;
  Brush poured;
  poured.density = 0.6f;
  w.PaintLine(width / 4, height * 3 / 4, width * 3 / 4, height * 3 / 4, m.Find("wall"), solid);
  w.PaintLine(width / 3, height / 6, width / 3 + 100, height / 6, m.Find("sand"), poured);
  w.PaintLine(width / 3 + 50, height / 3, width / 3 + 150, height / 3, m.Find("water"), poured);
  w.PaintLine(width / 2, height * 5 / 12, width / 2 + 100, height * 5 / 12, m.Find("oil"), poured);
  w.Step(120);
  return w;
}

std::string Refusal(std::string_view text) {
  try {
    io::DecodeLink(text, "link", Def());
  } catch (const io::Error& e) {
    EXPECT_EQ(e.kind, io::Error::Kind::kInput);
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line";
    EXPECT_EQ(std::string(e.what()).rfind("link: ", 0), 0u) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "the link opened";
  return "";
}

TEST(Links, ALinkOpensAsTheSameWorldAndGoesOnAsItWould) {
  World w = Sketch();
  const std::string text = io::EncodeLink(w);
  World opened = io::DecodeLink(text, "link", Def());
  EXPECT_EQ(opened.Hash(), w.Hash());
  EXPECT_EQ(opened.StepCount(), w.StepCount());
  w.Step(60);
  opened.Step(60);
  EXPECT_EQ(opened.Hash(), w.Hash());
  EXPECT_EQ(io::EncodeLink(w), io::EncodeLink(w)) << "the same world gives the same text";
}

TEST(Links, ASketchOfAFewStrokesFitsAUrlOf8Kb) {
  World w = Sketch(600, 600);
  const std::string text = io::EncodeLink(w);
  EXPECT_LE(text.size(), io::kLinkTextChars) << "the page's own 600x600 world with a few strokes";
  EXPECT_LT(text.size() * 3 / 4, io::EncodeWorld(w).size()) << "smaller than its save";
  for (char c : text)
    EXPECT_TRUE(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_');
}

TEST(Links, ALinkCutShortSaysSo) {
  const std::string text = io::EncodeLink(Sketch());
  for (size_t keep : {size_t{0}, size_t{3}, size_t{20}, text.size() / 2, text.size() - 2})
    EXPECT_NE(Refusal(text.substr(0, keep)).find("link"), std::string::npos) << keep;
  EXPECT_NE(Refusal(text.substr(0, text.size() / 2)).find("cut short"), std::string::npos);
}

TEST(Links, ALinkChangedOnItsWaySaysItIsDamaged) {
  std::string text = io::EncodeLink(Sketch());
  std::string changed = text;
  changed[changed.size() / 2] = changed[changed.size() / 2] == 'A' ? 'B' : 'A';
  EXPECT_NE(Refusal(changed).find("damaged"), std::string::npos);
  std::string spaced = text;
  spaced[10] = ' ';
  EXPECT_NE(Refusal(spaced).find("not base64url"), std::string::npos);
}

TEST(Links, ALinkOfANewerLayoutOrSaveAsksForANewerSandfall) {
  std::vector<uint8_t> bytes;
  ASSERT_TRUE(io::FromBase64Url(io::EncodeLink(Sketch()), bytes));
  bytes[0] = io::kLinkVersion + 1;
  EXPECT_NE(Refusal(io::Base64Url(bytes)).find("newer than this sandfall reads"),
            std::string::npos);
  bytes[0] = io::kLinkVersion;
  bytes[1] = io::kSaveVersion + 1;
  EXPECT_NE(Refusal(io::Base64Url(bytes)).find("save version 7, newer"), std::string::npos);
}

TEST(Links, ATooLongTextIsRefusedBeforeItIsDecoded) {
  EXPECT_NE(Refusal(std::string(io::kMaxLinkChars + 1, 'A')).find("at most"), std::string::npos);
}

TEST(Links, Base64UrlGivesBackTheBytesAndRefusesOtherText) {
  std::vector<uint8_t> bytes;
  for (int n = 0; n < 10; ++n) {
    std::vector<uint8_t> in(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) in[static_cast<size_t>(i)] = static_cast<uint8_t>(251 * i + 7);
    ASSERT_TRUE(io::FromBase64Url(io::Base64Url(in), bytes));
    EXPECT_EQ(bytes, in);
  }
  EXPECT_EQ(io::Base64Url(std::vector<uint8_t>{0xfb, 0xff}), "-_8");
  EXPECT_FALSE(io::FromBase64Url("AB=C", bytes));
  ASSERT_TRUE(io::FromBase64Url("AQI", bytes)) << "a text cut short gives the bytes it holds";
  EXPECT_EQ(bytes, (std::vector<uint8_t>{1, 2}));
}

}  // namespace
}  // namespace sandfall::test
