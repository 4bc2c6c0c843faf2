// Scene PNGs: each pixel a material's exact colour; black or transparent is empty; a scene
// written back loads again unchanged.
#include <gtest/gtest.h>

#include <string>

#include "grid.h"
#include "sandfall/io.h"
#include "sandfall/replay.h"

namespace sandfall::io {
namespace {

using test::Id;

void Put(Image& img, int x, int y, uint32_t rgb, uint8_t alpha = 255) {
  uint8_t* p = &img.rgba[(static_cast<size_t>(y) * img.width + x) * 4];
  p[0] = static_cast<uint8_t>(rgb >> 16), p[1] = static_cast<uint8_t>(rgb >> 8);
  p[2] = static_cast<uint8_t>(rgb), p[3] = alpha;
}

uint32_t Color(const std::string& name) {
  return DefaultMaterials()->Def(DefaultMaterials()->Find(name)).color;
}

WorldDef Def() {
  WorldDef def = DefaultWorldDef();
  def.materials = DefaultMaterials();
  return def;
}

std::string SceneError(const Image& img, const std::string& name) {
  try {
    SceneFromImage(img, Def(), name);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind, Error::Kind::kInput) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

TEST(Scene, MapsExactColoursToMaterials) {
  Image img(5, 3);
  Put(img, 0, 0, Color("sand"));
  Put(img, 1, 0, Color("water"));
  Put(img, 2, 1, Color("wall"));
  Put(img, 3, 2, Color("oil"));
  Put(img, 4, 2, Color("wood"));
  World w = SceneFromImage(img, Def(), "scene.png");
  EXPECT_EQ(w.Width(), 5);
  EXPECT_EQ(w.Height(), 3);
  EXPECT_EQ(w.At(0, 0).material, Id("sand"));
  EXPECT_EQ(w.At(1, 0).material, Id("water"));
  EXPECT_EQ(w.At(2, 1).material, Id("wall"));
  EXPECT_EQ(w.At(3, 2).material, Id("oil"));
  EXPECT_EQ(w.At(4, 2).material, Id("wood"));
  EXPECT_EQ(w.Particles(), 5);
  EXPECT_EQ(w.At(4, 0).material, Id("empty"));
}

TEST(Scene, AFansAlphaSaysTheWayItBlowsAndTheSceneWrittenBackKeepsIt) {
  Image img(10, 1);
  for (int d = 0; d < 8; ++d) Put(img, d, 0, Color("fan"), static_cast<uint8_t>(255 - d));
  Put(img, 8, 0, Color("sand"), 250);  // for any other material the alpha says nothing
  World w = SceneFromImage(img, Def(), "fans.png");
  for (int d = 0; d < 8; ++d) {
    EXPECT_EQ(w.At(d, 0).material, Id("fan"));
    EXPECT_EQ(w.At(d, 0).timer, d) << "pixel " << d << " blows " << kDirectionNames[d];
  }
  EXPECT_EQ(w.At(8, 0).material, Id("sand"));
  const Image back = SceneImage(w);
  for (int d = 0; d < 8; ++d) EXPECT_EQ(back.rgba[static_cast<size_t>(d) * 4 + 3], 255 - d);
  EXPECT_EQ(back.rgba[8 * 4 + 3], 255);
  const World again = SceneFromImage(back, Def(), "back.png");
  for (int d = 0; d < 8; ++d) EXPECT_EQ(again.At(d, 0).timer, d);
}

TEST(Scene, EveryMaterialColourLoads) {
  auto table = DefaultMaterials();
  Image img(table->Size(), 1);
  for (int id = 0; id < table->Size(); ++id) Put(img, id, 0, table->Def(id).color);
  World w = SceneFromImage(img, Def(), "all.png");
  for (int id = 0; id < table->Size(); ++id)
    EXPECT_EQ(w.At(id, 0).material, id) << table->Def(id).name;
}

TEST(Scene, TakesTheImageSizeAndTheRestFromTheDef) {
  WorldDef def = Def();
  def.width = 3, def.height = 3, def.seed = 77;
  Image img(17, 9);
  World w = SceneFromImage(img, def, "blank.png");
  EXPECT_EQ(w.Width(), 17);
  EXPECT_EQ(w.Height(), 9);
  EXPECT_EQ(w.Seed(), 77u);
  EXPECT_EQ(w.Particles(), 0);
}

TEST(Scene, UsesTheBuiltInMaterialsWhenTheDefHasNone) {
  WorldDef def = DefaultWorldDef();
  def.materials = nullptr;
  Image img(2, 2);
  Put(img, 1, 1, Color("sand"));
  World w = SceneFromImage(img, def, "s.png");
  EXPECT_EQ(w.At(1, 1).material, Id("sand"));
}

TEST(Scene, BlackAndTransparentAreEmpty) {
  Image img(4, 1);
  Put(img, 0, 0, 0x000000, 255);       // opaque black
  Put(img, 1, 0, 0x123456, 0);         // transparent, any colour
  Put(img, 2, 0, Color("sand"), 0);    // transparent sand colour
  Put(img, 3, 0, Color("sand"), 128);  // half-transparent: the RGB still counts
  World w = SceneFromImage(img, Def(), "s.png");
  EXPECT_EQ(w.At(0, 0).material, Id("empty"));
  EXPECT_EQ(w.At(1, 0).material, Id("empty"));
  EXPECT_EQ(w.At(2, 0).material, Id("empty"));
  EXPECT_EQ(w.At(3, 0).material, Id("sand"));
}

TEST(Scene, UnknownColourNamesTheColourAndFirstPixel) {
  Image img(6, 4);
  Put(img, 1, 1, Color("sand"));
  Put(img, 4, 2, 0x123456);  // first in reading order
  Put(img, 0, 3, 0xABCDEF);
  Put(img, 5, 3, 0x123456);
  std::string m = SceneError(img, "odd.png");
  EXPECT_EQ(m.rfind("odd.png: ", 0), 0u) << m;
  EXPECT_NE(m.find("#123456"), std::string::npos) << m;
  EXPECT_NE(m.find("(4, 2)"), std::string::npos) << m;
  EXPECT_NE(m.find("3 pixels"), std::string::npos) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
}

TEST(Scene, ANearMissColourIsUnknown) {
  Image img(2, 2);
  Put(img, 0, 1, Color("sand") ^ 1);
  std::string m = SceneError(img, "near.png");
  EXPECT_NE(m.find(ColorHex(Color("sand") ^ 1)), std::string::npos) << m;
  EXPECT_NE(m.find("(0, 1)"), std::string::npos) << m;
}

TEST(Scene, CustomMaterialsGiveCustomColours) {
  auto table = ParseMaterials(
      "[[material]]\nname = \"empty\"\ncolor = \"#000000\"\nkind = \"empty\"\n"
      "[[material]]\nname = \"goo\"\ncolor = \"#00ff00\"\nkind = \"liquid\"\n",
      "goo.toml");
  WorldDef def = DefaultWorldDef();
  def.materials = table;
  Image img(2, 1);
  Put(img, 0, 0, 0x00FF00);
  World w = SceneFromImage(img, def, "goo.png");
  EXPECT_EQ(w.At(0, 0).material, 1);
  Put(img, 1, 0, Color("sand"));
  EXPECT_THROW(SceneFromImage(img, def, "goo.png"), Error) << "sand is not in this table";
}

TEST(Scene, SceneImageIsOpaqueMaterialColours) {
  World w = test::FromGrid({"s.w", "#o."});
  Image img = SceneImage(w);
  ASSERT_EQ(img.width, 3);
  ASSERT_EQ(img.height, 2);
  auto rgb = [&](int x, int y) {
    const uint8_t* p = &img.rgba[(static_cast<size_t>(y) * 3 + x) * 4];
    EXPECT_EQ(p[3], 255);
    return (uint32_t{p[0]} << 16) | (uint32_t{p[1]} << 8) | p[2];
  };
  EXPECT_EQ(rgb(0, 0), Color("sand"));
  EXPECT_EQ(rgb(1, 0), 0u);
  EXPECT_EQ(rgb(2, 0), Color("water"));
  EXPECT_EQ(rgb(0, 1), Color("wall"));
  EXPECT_EQ(rgb(1, 1), Color("oil"));
}

TEST(Scene, SceneImageLoadsBackCellForCell) {
  World w = LoadScene(std::string(SANDFALL_SOURCE_DIR) + "/scenes/demo.png", Def());
  w.Step(40);  // mixed, moving and burning
  Image img = SceneImage(w);
  World back = SceneFromImage(img, Def(), "back.png");
  ASSERT_EQ(back.Width(), w.Width());
  ASSERT_EQ(back.Height(), w.Height());
  int64_t differ = 0;
  for (int y = 0; y < w.Height(); ++y)
    for (int x = 0; x < w.Width(); ++x) differ += w.At(x, y).material != back.At(x, y).material;
  EXPECT_EQ(differ, 0);
  EXPECT_EQ(back.Counts(), w.Counts());
}

TEST(Scene, SceneImageSurvivesAPngRoundTrip) {
  World w = LoadScene(std::string(SANDFALL_SOURCE_DIR) + "/scenes/sand_and_water.png", Def());
  w.Step(10);
  Image decoded = DecodePng(EncodePng(SceneImage(w)), "mem.png");
  World back = SceneFromImage(decoded, Def(), "mem.png");
  EXPECT_EQ(back.Counts(), w.Counts());
  EXPECT_EQ(SceneImage(back).rgba, SceneImage(w).rgba);
}

TEST(Scene, LoadSceneOfAMissingFileNamesIt) {
  std::string path = "/tmp/sandfall-no-such-scene-file.png";
  try {
    LoadScene(path, Def());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
  }
}

TEST(Scene, ShippedScenesAllLoad) {
  for (const char* name :
       {"campfire", "cement_pour", "demo", "hourglass", "oil_on_water", "sand_and_water"}) {
    std::string path = std::string(SANDFALL_SOURCE_DIR) + "/scenes/" + name + ".png";
    World w = LoadScene(path, Def());
    EXPECT_GT(w.Particles(), 0) << name;
  }
}

}  // namespace
}  // namespace sandfall::io
