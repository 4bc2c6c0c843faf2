// Creations: a PNG any reader shows as the world drawn, that opens as the world itself; every
// kind of damage to its chunk refused in one line, and plain scene PNGs opening as before.
#include "sandfall/creation.h"

#include <gtest/gtest.h>

#include <cstring>

#include "grid.h"
#include "sandfall/io.h"
#include "sandfall/render.h"
#include "temp_dir.h"

namespace sandfall::test {
namespace {

WorldDef Def(bool bodies = true) {
  WorldDef def = DefaultWorldDef();
  def.materials = Materials();
  def.bodies = bodies;
  return def;
}

World Demo(int steps = 90, bool bodies = true) {
  World w = io::LoadScene(std::string(SANDFALL_SOURCE_DIR) + "/scenes/demo.png", Def(bodies));
  w.Step(steps);
  return w;
}

std::vector<uint8_t> Picture(const World& world) {
  io::Image image(world.Width(), world.Height());
  render::Render(world, image.rgba);
  return io::EncodePng(image);
}

std::vector<uint8_t> Creation(const World& world, const io::CreationInfo& info = {"demo", ""}) {
  return io::EncodeCreation(Picture(world), world, info);
}

/// Where a chunk of `type` begins (its length field), or 0.
size_t FindChunk(const std::vector<uint8_t>& b, const char* type) {
  size_t pos = 8;
  while (pos + 12 <= b.size()) {
    const size_t length = (size_t{b[pos]} << 24) | (size_t{b[pos + 1]} << 16) |
                          (size_t{b[pos + 2]} << 8) | b[pos + 3];
    if (std::memcmp(&b[pos + 4], type, 4) == 0) return pos;
    pos += 12 + length;
  }
  return 0;
}

size_t ChunkLength(const std::vector<uint8_t>& b, size_t at) {
  return (size_t{b[at]} << 24) | (size_t{b[at + 1]} << 16) | (size_t{b[at + 2]} << 8) | b[at + 3];
}

/// Makes the CRC of the chunk at `at` right again after a deliberate change to it.
void Reseal(std::vector<uint8_t>& b, size_t at) {
  const size_t length = ChunkLength(b, at);
  const uint32_t crc = io::PngCrc({b.data() + at + 4, length + 4});
  for (int i = 0; i < 4; ++i) b[at + 8 + length + i] = static_cast<uint8_t>(crc >> (24 - 8 * i));
}

std::string OpenError(const std::vector<uint8_t>& bytes) {
  try {
    io::WorldFromPng(bytes, "shared.png", Def());
  } catch (const io::Error& e) {
    EXPECT_EQ(e.kind, io::Error::Kind::kInput);
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
    EXPECT_EQ(message.rfind("shared.png", 0), 0u) << message;
    return message;
  }
  ADD_FAILURE() << "the creation opened";
  return "";
}

TEST(Creation, OpensAsTheWorldItWasMadeFromWithTheSameHash) {
  const World made = Demo();
  const World opened = io::WorldFromPng(Creation(made), "shared.png", Def());
  EXPECT_EQ(opened.Hash(), made.Hash());
  EXPECT_EQ(opened.StepCount(), made.StepCount());
  EXPECT_EQ(io::EncodeWorld(opened), io::EncodeWorld(made)) << "the very save it was made of";
}

// Without rigid bodies, as a save goes on exactly only where no body is moving
// (docs/save-format.md).
TEST(Creation, GoesOnAsTheWorldItWasMadeFrom) {
  World made = Demo(30, false);
  World opened = io::WorldFromPng(Creation(made), "shared.png", Def(false));
  made.Step(40), opened.Step(40);
  EXPECT_EQ(opened.Hash(), made.Hash());
}

TEST(Creation, IsThePictureOfTheWorldToAnyPngReader) {
  const World made = Demo();
  io::Image drawn(made.Width(), made.Height());
  render::Render(made, drawn.rgba);
  const io::Image read = io::DecodePng(Creation(made), "shared.png");
  EXPECT_EQ(read.width, made.Width());
  EXPECT_EQ(read.rgba, drawn.rgba);
}

TEST(Creation, TheSameWorldAlwaysGivesTheSameBytes) {
  const World made = Demo(20);
  EXPECT_EQ(Creation(made), Creation(made));
}

TEST(Creation, KeepsItsTitleAndTheMaterialsItWasMadeUnder) {
  const World made = Demo(10);
  const std::string text(io::DefaultMaterialsText());
  io::CreationInfo got;
  io::LoadOptions load;
  load.creation = &got;
  const World opened =
      io::WorldFromPng(Creation(made, {"A hut in the rain", text}), "shared.png", Def(), load);
  EXPECT_EQ(got.title, "A hut in the rain");
  EXPECT_EQ(got.materials_text, text);
  EXPECT_NE(&opened.Materials(), &made.Materials()) << "opened under the materials it carries";
  EXPECT_EQ(opened.Hash(), made.Hash());
}

TEST(Creation, ItsTitleIsOneAnyViewerReads) {
  const std::vector<uint8_t> b = Creation(Demo(1), {"Volcano", ""});
  const size_t at = FindChunk(b, "iTXt");
  ASSERT_NE(at, 0u);
  const std::string data(b.begin() + static_cast<long>(at) + 8,
                         b.begin() + static_cast<long>(at + 8 + ChunkLength(b, at)));
  EXPECT_EQ(data, std::string("Title\0\0\0\0\0Volcano", 17));
}

TEST(Creation, CarriedMaterialsThatAreBrokenAreRefusedNamingTheFile) {
  const World made = Demo(1);
  const std::string message = OpenError(Creation(made, {"t", "[[material]]\nname = 3\n"}));
  EXPECT_NE(message.find("shared.png (its materials):2"), std::string::npos) << message;
}

TEST(Creation, WithoutItsMaterialsOpensUnderTheCallersByName) {
  const World made = Demo(5);
  io::LoadOptions load;
  load.creation_materials = false;
  const World opened = io::WorldFromPng(Creation(made, {"t", "[[material]]\nname = 3\n"}),
                                        "shared.png", Def(), load);
  EXPECT_EQ(opened.Hash(), made.Hash());
}

TEST(Creation, StrippedOfItsWorldChunkSaysSoInOneLine) {
  std::vector<uint8_t> b = Creation(Demo(1));
  const size_t at = FindChunk(b, io::kCreationChunk);
  ASSERT_NE(at, 0u);
  b.erase(b.begin() + static_cast<long>(at),
          b.begin() + static_cast<long>(at + 12 + ChunkLength(b, at)));
  ASSERT_NO_THROW(io::DecodePng(b, "shared.png")) << "still a picture";
  EXPECT_NE(OpenError(b).find("world was stripped"), std::string::npos);
}

TEST(Creation, ReencodedWholeSaysItMayBeAStrippedCreation) {
  const std::vector<uint8_t> b = io::EncodePng(io::DecodePng(Creation(Demo(1)), "shared.png"));
  const std::string message = OpenError(b);
  EXPECT_NE(message.find("no material's scene colour"), std::string::npos) << message;
  EXPECT_NE(message.find("shared creation"), std::string::npos) << message;
}

TEST(Creation, OfANewerSaveVersionSaysSo) {
  std::vector<uint8_t> b = Creation(Demo(1));
  const size_t at = FindChunk(b, io::kCreationChunk);
  b[at + 8 + 4] = static_cast<uint8_t>(io::kSaveVersion + 1);
  Reseal(b, at);
  const std::string message = OpenError(b);
  EXPECT_NE(message.find("save version " + std::to_string(io::kSaveVersion + 1) + ", newer"),
            std::string::npos)
      << message;
}

TEST(Creation, OfANewerLayoutSaysSo) {
  std::vector<uint8_t> b = Creation(Demo(1));
  const size_t at = FindChunk(b, io::kCreationChunk);
  b[at + 8] = static_cast<uint8_t>(io::kCreationVersion + 1);
  Reseal(b, at);
  EXPECT_NE(OpenError(b).find("newer than this sandfall"), std::string::npos);
}

TEST(Creation, ADamagedChunkIsRefusedByItsCrc) {
  std::vector<uint8_t> b = Creation(Demo(1));
  const size_t at = FindChunk(b, io::kCreationChunk);
  b[at + 8 + ChunkLength(b, at) / 2] ^= 0x10;
  EXPECT_NE(OpenError(b).find("CRC does not match"), std::string::npos);
}

TEST(Creation, ADamagedSaveUnderAGoodCrcIsRefusedByTheSavesChecks) {
  std::vector<uint8_t> b = Creation(Demo(1));
  const size_t at = FindChunk(b, io::kCreationChunk);
  b[at + 8 + ChunkLength(b, at) - 20] ^= 0x10;
  Reseal(b, at);
  EXPECT_NE(OpenError(b).find("checksum"), std::string::npos);
}

TEST(Creation, CutShortInsideItsChunkSaysSo) {
  std::vector<uint8_t> b = Creation(Demo(1));
  const size_t at = FindChunk(b, io::kCreationChunk);
  b.resize(at + 8 + ChunkLength(b, at) / 2);
  EXPECT_NE(OpenError(b).find("cut short"), std::string::npos);
}

TEST(Creation, LengthsThatRunPastTheChunkAreRefused) {
  const std::vector<uint8_t> good = Creation(Demo(1), {"", ""});
  const size_t at = FindChunk(good, io::kCreationChunk);
  for (const auto& [field, what] :
       {std::pair<size_t, const char*>{8, "title is 65535 bytes"}, {10, "materials are"}}) {
    std::vector<uint8_t> b = good;
    for (size_t i = field; i < field + (field == 8 ? 2 : 4); ++i) b[at + 8 + i] = 0xff;
    Reseal(b, at);
    EXPECT_NE(OpenError(b).find(what), std::string::npos) << what;
  }
  std::vector<uint8_t> b = good;  // a title that fits its bound but not its chunk
  b[at + 8 + 8] = 100;
  b.resize(at + 8 + 20);
  const uint8_t length[4] = {0, 0, 0, 20};
  std::memcpy(&b[at], length, 4);
  b.resize(at + 8 + 20 + 4);
  Reseal(b, at);
  EXPECT_NE(OpenError(b).find("title runs past its chunk"), std::string::npos);
}

TEST(Creation, APlainScenePngStillOpensAsAScene) {
  const World made = Demo(0);
  const World opened = io::WorldFromPng(io::EncodePng(io::SceneImage(made)), "scene.png", Def());
  EXPECT_EQ(opened.Hash(), io::SceneFromImage(io::SceneImage(made), Def(), "scene.png").Hash());
  EXPECT_THROW(io::DecodeCreation(io::EncodePng(io::SceneImage(made)), "scene.png", Def()),
               io::Error);
}

TEST(Creation, OpensFromAFileAsAnyWorldDoes) {
  TempDir dir;
  const World made = Demo(15);
  const std::vector<uint8_t> b = Creation(made);
  const std::string path = dir.Write("shared.png", std::string(b.begin(), b.end()));
  EXPECT_EQ(io::LoadAny(path, Def()).Hash(), made.Hash());
}

TEST(Creation, APictureThatIsNoPngIsRefused) {
  const World made = Demo(0);
  const std::vector<uint8_t> junk = {'n', 'o', 't', ' ', 'a', ' ', 'p', 'n', 'g'};
  EXPECT_THROW(io::EncodeCreation(junk, made, {}), io::Error);
  EXPECT_THROW(io::EncodeCreation(Picture(made), made, {std::string(300, 'x'), ""}), io::Error);
}

}  // namespace
}  // namespace sandfall::test
