// .sand saves: exact round trips, a loaded world goes on as the saved one, every kind of
// damaged file refused with its own message, materials found by name, and saving that
// survives being killed at any moment.
#include "sandfall/save.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zstd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <random>
#include <thread>

#include "grid.h"
#include "sandfall/io.h"
#include "temp_dir.h"

namespace sandfall::test {
namespace {

// Without rigid bodies: a save goes on exactly as the run that saved it only where no body is
// moving (Box2D's contacts are not saved, docs/save-format.md); saves of bodies are tested below.
World Busy(uint64_t seed = 3) {
  WorldDef def = DefaultWorldDef();
  def.seed = seed;
  def.bodies = false;
  def.materials = Materials();
  World w = io::LoadScene(std::string(SANDFALL_SOURCE_DIR) + "/scenes/demo.png", def);
  w.Step(90);  // fire burning, cement flowing, sand falling, water sloshing
  return w;
}

WorldDef Def(bool bodies = false) {
  WorldDef def = DefaultWorldDef();
  def.bodies = bodies;
  def.materials = Materials();
  return def;
}

std::string LoadError(const std::vector<uint8_t>& bytes, const io::LoadOptions& o = {}) {
  try {
    io::DecodeWorld(bytes, "w.sand", Def(), o);
  } catch (const io::Error& e) {
    EXPECT_EQ(e.kind, io::Error::Kind::kInput);
    return e.what();
  }
  return "";
}

/// Recomputes the checksum at the end after a deliberate change.
void Reseal(std::vector<uint8_t>& b) {
  const uint64_t c = io::SaveChecksum(std::span(b).first(b.size() - 8));
  for (int i = 0; i < 8; ++i)
    b[b.size() - 8 + static_cast<size_t>(i)] = static_cast<uint8_t>(c >> (8 * i));
}

}  // namespace

TEST(Save, TheAirIsSavedAndGoesOnTheSame) {
  World w = Busy(5);
  w.Blow(60, 40, 3.0f, -1.0f, 12);  // a gust over the scene
  Brush right;
  right.radius = 2, right.direction = 2;
  w.Paint(20, 20, Id("fan"), right);
  w.Step(20);
  ASSERT_FALSE(w.AirStill());
  World loaded = io::DecodeWorld(io::EncodeWorld(w), "w.sand", Def());
  EXPECT_EQ(loaded.Hash(), w.Hash());
  EXPECT_EQ(loaded.AirAt(60, 40).wind_x, w.AirAt(60, 40).wind_x);
  EXPECT_EQ(loaded.AirAt(60, 40).pressure, w.AirAt(60, 40).pressure);
  for (int i = 0; i < 100; ++i) {
    w.Step(), loaded.Step();
    ASSERT_EQ(w.Hash(), loaded.Hash()) << "step " << i;
  }
}

TEST(Save, SaveLoadSaveGivesTheSameBytes) {
  World w = Busy();
  const std::vector<uint8_t> a = io::EncodeWorld(w);
  World loaded = io::DecodeWorld(a, "w.sand", Def());
  EXPECT_EQ(loaded.Hash(), w.Hash());
  EXPECT_EQ(loaded.StepCount(), w.StepCount());
  EXPECT_EQ(loaded.Seed(), w.Seed());
  EXPECT_EQ(io::EncodeWorld(loaded), a);
}

TEST(Save, ALoadedWorldGoesOnExactlyAsTheSavedOne) {
  for (uint64_t seed : {1, 7}) {
    World w = Busy(seed);
    World loaded = io::DecodeWorld(io::EncodeWorld(w), "w.sand", Def());
    Brush b;
    b.radius = 5, b.density = 0.5f;
    w.Paint(100, 50, Id("sand"), b);  // edits go on the same too
    loaded.Paint(100, 50, Id("sand"), b);
    for (int i = 0; i < 300; ++i) {
      w.Step(), loaded.Step();
      ASSERT_EQ(w.Hash(), loaded.Hash()) << "seed " << seed << " step " << i;
    }
  }
}

TEST(Save, BodiesAreSavedAndGoOnTheSameFromTheSave) {
  World w = EmptyWithBodies(100, 70);
  Walls(w);
  Fill(w, 20, 20, 45, 24, "wood");  // a plank on a stalk from the ceiling, cut: it falls
  Fill(w, 30, 1, 30, 19, "wood");
  Fill(w, 30, 10, 30, 10, "empty");
  w.Step(12);
  ASSERT_EQ(w.Bodies().size(), 1u);
  ASSERT_TRUE(w.Bodies()[0].awake);
  const std::vector<uint8_t> bytes = io::EncodeWorld(w);
  World a = io::DecodeWorld(bytes, "w.sand", Def(true)),
        b = io::DecodeWorld(bytes, "w.sand", Def(true));
  EXPECT_EQ(a.Hash(), w.Hash());
  EXPECT_EQ(a.Bodies(), w.Bodies());
  EXPECT_EQ(io::EncodeWorld(a), bytes);
  // Box2D's contacts are not saved: from the save on, every load goes on the same.
  for (int i = 0; i < 200; ++i) {
    a.Step(), b.Step();
    ASSERT_EQ(a.Hash(), b.Hash()) << "step " << i;
  }
  EXPECT_EQ(a.Bodies(), b.Bodies());
  EXPECT_GT(a.Bodies()[0].y, w.Bodies()[0].y + 20.0f);  // it went on falling
  // Without bodies, the same save loads with the plank as static cells where it was.
  World still = io::DecodeWorld(bytes, "w.sand", Def(false));
  EXPECT_TRUE(still.Bodies().empty());
  EXPECT_EQ(still.Hash(), w.Hash());
}

TEST(Save, ABodyOnACellThatIsNotRigidIsRefused) {
  World w = EmptyWithBodies(100, 70);
  Walls(w);
  Fill(w, 20, 20, 45, 24, "wood");
  Fill(w, 30, 1, 30, 19, "wood");
  Fill(w, 30, 10, 30, 10, "empty");
  w.Step(12);
  ASSERT_EQ(w.Bodies().size(), 1u);
  // The bodies section is the last of the payload: a body cell moved onto an empty cell is
  // refused when the engine checks it, however the file was made.
  World moved = EmptyWithBodies(100, 70);
  Walls(moved);
  std::vector<BodyInfo> bodies = w.Bodies();
  bodies[0].cells[0].x = 50, bodies[0].cells[0].y = 50;
  EXPECT_THROW(moved.RestoreBodies(bodies), std::invalid_argument);
  const std::vector<uint8_t> section = io::EncodeBodies(w);
  EXPECT_EQ(io::DecodeBodies(section, "w.sand", 100 * 70), w.Bodies());
  std::vector<uint8_t> cut(section.begin(), section.end() - 3);
  EXPECT_THROW(io::DecodeBodies(cut, "w.sand", 100 * 70), io::Error);
}

TEST(Save, MaterialsAreFoundByNameWhenIdsChange) {
  // The same materials in another order: ids differ, names do not.
  std::vector<MaterialDef> defs(Materials()->Defs().begin(), Materials()->Defs().end());
  std::vector<ReactionDef> reactions(Materials()->Reactions().begin(),
                                     Materials()->Reactions().end());
  std::reverse(defs.begin() + 1, defs.end());
  auto other = std::make_shared<const MaterialTable>(defs, reactions);
  World w = Busy();
  WorldDef def = Def();
  def.materials = other;
  World loaded = io::DecodeWorld(io::EncodeWorld(w), "w.sand", def);
  for (int id = 0; id < Materials()->Size(); ++id) {
    const std::string& name = Materials()->Def(id).name;
    EXPECT_EQ(loaded.Counts()[static_cast<size_t>(other->Find(name))],
              w.Counts()[static_cast<size_t>(id)])
        << name;
  }
}

TEST(Save, ASourceStillPoursWhatItPouredAfterIdsChange) {
  World w = Empty(20, 20);
  Cell source;
  source.material = static_cast<uint8_t>(Id("source"));
  source.timer = static_cast<uint8_t>(Id("oil"));
  w.SetCell(10, 2, source);
  std::vector<MaterialDef> defs(Materials()->Defs().begin(), Materials()->Defs().end());
  std::swap(defs[2], defs[5]);  // two materials change places
  auto other = std::make_shared<const MaterialTable>(
      defs,
      std::vector<ReactionDef>(Materials()->Reactions().begin(), Materials()->Reactions().end()));
  WorldDef def = Def();
  def.materials = other;
  World loaded = io::DecodeWorld(io::EncodeWorld(w), "w.sand", def);
  EXPECT_EQ(loaded.At(10, 2).timer, other->Find("oil"));
}

TEST(Save, UnknownMaterialsAreAnErrorOrDroppedOnRequest) {
  std::vector<MaterialDef> defs(Materials()->Defs().begin(), Materials()->Defs().end());
  MaterialDef goo = defs[static_cast<size_t>(Id("oil"))];
  goo.name = "goo";
  goo.color = 0x123456;
  defs.push_back(goo);
  auto with_goo = std::make_shared<const MaterialTable>(defs, std::vector<ReactionDef>{});
  WorldDef def = Def();
  def.materials = with_goo;
  def.width = 30, def.height = 30;
  World w(def);
  Brush b;
  b.radius = 3;
  w.Paint(15, 15, with_goo->Find("goo"), b);
  w.Paint(5, 5, with_goo->Find("sand"), b);
  const std::vector<uint8_t> bytes = io::EncodeWorld(w);
  EXPECT_NE(LoadError(bytes).find("cells are of material \"goo\""), std::string::npos);
  int64_t dropped = 0;
  io::LoadOptions o;
  o.drop_unknown = true;
  o.dropped = &dropped;
  World loaded = io::DecodeWorld(bytes, "w.sand", Def(), o);
  EXPECT_EQ(dropped, w.Counts()[static_cast<size_t>(with_goo->Find("goo"))]);
  EXPECT_EQ(Count(loaded, "sand"), w.Counts()[static_cast<size_t>(with_goo->Find("sand"))]);
}

TEST(Save, EveryDamagedFileGetsItsOwnError) {
  const std::vector<uint8_t> good = io::EncodeWorld(Busy());
  auto with = [&](auto change) {
    std::vector<uint8_t> b = good;
    change(b);
    return LoadError(b);
  };
  EXPECT_NE(with([](auto& b) { b[0] = 'X'; }).find("wrong magic"), std::string::npos);
  EXPECT_NE(with([](auto& b) { b[8] = 9; }).find("unknown save version 9"), std::string::npos);
  EXPECT_NE(with([](auto& b) { b[b.size() / 2] ^= 0x40; }).find("checksum mismatch"),
            std::string::npos);
  // A size over the limit, and one that disagrees with the payload (resealed, so only the
  // size is wrong).
  EXPECT_NE(with([](auto& b) {
              b[12] = 0x10, b[13] = 0x27, b[14] = 0, b[15] = 0;
            }).find("world size 10000x600 is outside"),
            std::string::npos);
  EXPECT_NE(with([](auto& b) {
              b[16] = 0x59;  // 600 -> 601 rows high
              b[17] = 0x02;
              Reseal(b);
            }).find("bytes, not the"),
            std::string::npos);
  // Truncated anywhere: an error, never a crash.
  for (size_t n : {size_t{0}, size_t{4}, size_t{10}, size_t{30}, size_t{60}, good.size() / 3,
                   good.size() - 9, good.size() - 1}) {
    const std::string e = LoadError(std::vector<uint8_t>(good.begin(), good.begin() + n));
    EXPECT_FALSE(e.empty()) << n;
    EXPECT_EQ(e.rfind("w.sand: ", 0), 0u) << e;
  }
}

TEST(Save, AnOutOfRangeMaterialIsRefused) {
  // A save whose cell is of the last material, with that material's name then taken off the
  // list (and the checksum made good): the cell's id is now beyond the names.
  std::vector<MaterialDef> defs(Materials()->Defs().begin(), Materials()->Defs().end());
  auto table = std::make_shared<const MaterialTable>(defs, std::vector<ReactionDef>{});
  WorldDef def = Def();
  def.materials = table;
  def.width = def.height = 4;
  World v(def);
  v.Set(0, 0, Materials()->Size() - 1);  // the last material
  std::vector<uint8_t> c = io::EncodeWorld(v);
  const size_t count_at = 8 + 4 + 8 + 24;
  c[count_at] = static_cast<uint8_t>(c[count_at] - 1);
  const size_t names_end = [&] {
    size_t p = count_at + 2;
    for (int i = 0; i < c[count_at]; ++i) p += 1 + c[p];
    return p;
  }();
  c.erase(c.begin() + static_cast<long>(names_end),
          c.begin() + static_cast<long>(names_end + 1 + c[names_end]));
  Reseal(c);
  EXPECT_NE(LoadError(c).find("but the save names only"), std::string::npos) << LoadError(c);
}

TEST(Save, AVersionOneSaveStillLoads) {
  // Made by the first sandfall that saved (cells interleaved rather than in planes); kept in the
  // fuzz corpus too. It loads, and saving it again writes the current version.
  const std::vector<uint8_t> v1 =
      io::ReadFile(std::string(SANDFALL_SOURCE_DIR) + "/fuzz/corpus/sand/burning.sand", 1 << 20);
  ASSERT_EQ(v1[8], 1);
  World w = io::DecodeWorld(v1, "burning.sand", Def());
  EXPECT_GT(w.Particles(), 0);
  EXPECT_GT(Count(w, "fire") + Count(w, "smoke"), 0);
  const std::vector<uint8_t> v2 = io::EncodeWorld(w);
  EXPECT_EQ(v2[8], io::kSaveVersion);
  EXPECT_EQ(io::DecodeWorld(v2, "w.sand", Def()).Hash(), w.Hash());
}

TEST(Save, FieldsAMaterialCannotHaveAreCleared) {
  // Burning stone, moving wall and an empty cell with a shade: none of them can be.
  WorldDef def = Def();
  def.width = def.height = 3;
  World v(def);
  Cell stone{static_cast<uint8_t>(Id("stone")), 7, 3, Cell::kBurning};
  Cell wall{static_cast<uint8_t>(Id("wall")), 9, 0, 0};
  wall.SetSpeed(12);
  v.SetCell(0, 0, stone);
  v.SetCell(1, 0, wall);
  v.SetCell(2, 0, Cell{0, 200, 5, 6});
  World w = io::DecodeWorld(io::EncodeWorld(v), "w.sand", def);
  EXPECT_FALSE(w.At(0, 0).Burning());
  EXPECT_EQ(w.At(0, 0).shade, 7);
  EXPECT_EQ(w.At(1, 0).Speed(), 0);
  EXPECT_EQ(w.At(2, 0), Cell{});
}

TEST(Save, AWorldCarriesOverToReloadedMaterialsByName) {
  auto def_of = [](const std::string& name, Kind kind, uint32_t color) {
    MaterialDef m;
    m.name = name, m.kind = kind, m.color = color;
    return m;
  };
  const MaterialDef empty = def_of("empty", Kind::kEmpty, 0),
                    wall = def_of("wall", Kind::kStatic, 1),
                    sand = def_of("sand", Kind::kPowder, 2),
                    water = def_of("water", Kind::kLiquid, 3);
  auto before = std::make_shared<const MaterialTable>(std::vector{empty, wall, sand, water},
                                                      std::vector<ReactionDef>{});
  auto after = std::make_shared<const MaterialTable>(std::vector{empty, sand, wall},
                                                     std::vector<ReactionDef>{});
  WorldDef def = Def();
  def.materials = before;
  def.width = def.height = 8;
  World w(def);
  w.Set(1, 7, 1);  // wall
  w.Set(2, 7, 2);  // sand
  w.Set(3, 7, 3);  // water
  w.Set(4, 7, 3);
  w.SetTemperature(3, 7, 80.0f);
  w.Step(3);
  def.materials = after;
  int64_t dropped = -1;
  World moved = io::WithMaterials(w, def, &dropped);
  EXPECT_EQ(dropped, 2);
  EXPECT_EQ(moved.StepCount(), w.StepCount());
  EXPECT_EQ(moved.At(1, 7).material, 2) << "wall, by name";
  EXPECT_EQ(moved.At(2, 7).material, 1) << "sand, by name";
  EXPECT_EQ(moved.At(2, 7).shade, w.At(2, 7).shade);
  EXPECT_EQ(moved.At(3, 7), Cell{}) << "water is gone";
  EXPECT_EQ(moved.Temperature(3, 7), w.Temperature(3, 7)) << "its heat stays in the air";
}

TEST(Save, CrashingWhileSavingLeavesTheOldSaveOrTheNew) {
  TempDir dir;
  const std::string path = dir / "world.sand";
  const std::string scene = std::string(SANDFALL_SOURCE_DIR) + "/scenes/demo.png";
  const std::string bin = SANDFALL_BINARY;
  ASSERT_EQ(std::system((bin + " run " + scene + " --steps 1 --save " + path).c_str()), 0);
  const uint64_t old_hash = io::LoadWorld(path, Def()).Hash();
  const size_t size = io::ReadFile(path, 1 << 30).size();
  // Crash after every part of the new save's bytes: the old save must stay whole.
  for (size_t after : {size_t{0}, size_t{1}, size_t{100}, size / 2, size - 1}) {
    const std::string cmd = "SANDFALL_TEST_CRASH_AFTER=" + std::to_string(after) + " " + bin +
                            " run " + scene + " --steps 30 --save " + path + " 2>/dev/null";
    const int code = std::system(cmd.c_str());
    ASSERT_EQ(WEXITSTATUS(code), 86) << "the fault was not injected after " << after;
    EXPECT_EQ(io::LoadWorld(path, Def()).Hash(), old_hash) << "after " << after << " bytes";
  }
}

TEST(Save, KillingASaveAtRandomMomentsNeverBreaksIt) {
  TempDir dir;
  const std::string path = dir / "world.sand";
  const std::string scene = std::string(SANDFALL_SOURCE_DIR) + "/scenes/demo.png";
  std::mt19937 rng(11);
  int killed = 0;
  for (int i = 0; i < 25; ++i) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::execl(SANDFALL_BINARY, SANDFALL_BINARY, "run", scene.c_str(), "--steps",
              std::to_string(1 + i % 7).c_str(), "--save", path.c_str(),
              static_cast<char*>(nullptr));
      ::_exit(127);
    }
    std::this_thread::sleep_for(std::chrono::microseconds(rng() % 60000));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    killed += WIFSIGNALED(status) ? 1 : 0;
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) {
      EXPECT_NO_THROW(io::LoadWorld(path, Def())) << "try " << i;
    }
  }
  EXPECT_GT(killed, 5) << "few processes were killed mid-run";
}

}  // namespace sandfall::test

namespace sandfall::test {
namespace {

/// Where the compressed cells of a save begin, and how many bytes they take.
std::pair<size_t, size_t> Payload(const std::vector<uint8_t>& b) {
  size_t p = 8 + 4 + 4 + 4 + 8 + 8 + 8;
  const size_t count = b[p] | (b[p + 1] << 8);
  p += 2;
  for (size_t i = 0; i < count; ++i) p += 1 + b[p];
  if (b[8] < 4) {
    p += 4;  // bytes per cell
  } else {
    const size_t layers = b[p] | (b[p + 1] << 8);
    p += 2;
    for (size_t i = 0; i < layers; ++i) p += 1 + b[p] + 2;  // name, element bytes, scale
  }
  p += 8 + 8;
  if (b[8] >= 6) p += 8;  // the size of the bodies section
  size_t size = 0;
  for (int i = 0; i < 8; ++i)
    size |= static_cast<size_t>(b[p - 8 + static_cast<size_t>(i)]) << (8 * i);
  return {p, size};
}

/// Whether the zstd frame at `at` says it ends with a checksum of its content.
bool FrameHasChecksum(const std::vector<uint8_t>& b, size_t at) {
  EXPECT_EQ(b[at], 0x28);  // the frame's magic, 0xFD2FB528
  return (b[at + 4] & 0x04) != 0;
}

}  // namespace

TEST(Save, AnyDamageToTheCellsIsRefusedEvenUnderAGoodChecksum) {
  // A small world, so every byte of its payload can be damaged in turn; the outer checksum is
  // made good each time, so only zstd's own checksum stands in the way.
  WorldDef def = Def();
  def.width = 40, def.height = 30;
  World w(def);
  Fill(w, 5, 3, 30, 6, "sand");
  Fill(w, 2, 20, 37, 26, "water");
  Fill(w, 10, 10, 12, 12, "fire");
  w.Step(5);
  const std::vector<uint8_t> good = io::EncodeWorld(w);
  const auto [at, size] = Payload(good);
  EXPECT_TRUE(FrameHasChecksum(good, at)) << "new saves carry zstd's content checksum";
  int refused = 0;
  for (size_t i = at; i < at + size; ++i) {
    for (uint8_t flip : {uint8_t{0x01}, uint8_t{0x80}}) {
      std::vector<uint8_t> b = good;
      b[i] ^= flip;
      Reseal(b);
      const std::string e = LoadError(b);
      if (e.empty()) {
        // Some bits of a frame mean nothing to its content (an unused code of an entropy
        // table, say): such a file gives the very world that was saved.
        EXPECT_EQ(io::DecodeWorld(b, "w.sand", Def()).Hash(), w.Hash()) << "byte " << i - at;
      } else {
        EXPECT_EQ(e.rfind("w.sand: ", 0), 0u) << e;
        ++refused;
      }
    }
  }
  EXPECT_GT(refused, static_cast<int>(2 * size * 9 / 10));
  std::vector<uint8_t> b = good;
  b[at + size - 2] ^= 0x10;  // inside the checksum itself
  Reseal(b);
  EXPECT_NE(LoadError(b).find("the payload's own checksum does not match"), std::string::npos)
      << LoadError(b);
}

TEST(Save, AVersionThreeSaveWithoutAFrameChecksumStillLoads) {
  // Written by sandfall before its frames carried a checksum (kept in the fuzz corpus too).
  const std::vector<uint8_t> old = io::ReadFile(
      std::string(SANDFALL_SOURCE_DIR) + "/fuzz/corpus/sand/v3-no-frame-checksum.sand", 1 << 20);
  ASSERT_EQ(old[8], 3);
  ASSERT_FALSE(FrameHasChecksum(old, Payload(old).first));
  World w = io::DecodeWorld(old, "old.sand", Def());
  EXPECT_EQ(w.StepCount(), 6u);
  EXPECT_GT(Count(w, "sand"), 100);
  EXPECT_GT(Count(w, "wall"), 100);
  const std::vector<uint8_t> again = io::EncodeWorld(w);
  EXPECT_EQ(again[8], io::kSaveVersion) << "the format did not change; only the frame's flag";
  EXPECT_TRUE(FrameHasChecksum(again, Payload(again).first));
  EXPECT_EQ(io::DecodeWorld(again, "w.sand", Def()).Hash(), w.Hash());
}

TEST(Save, CountersThatWouldWrapAreRefused) {
  WorldDef def = Def();
  def.width = def.height = 8;
  const std::vector<uint8_t> good = io::EncodeWorld(World(def));
  auto with = [&](size_t at, uint64_t value) {
    std::vector<uint8_t> b = good;
    for (int i = 0; i < 8; ++i)
      b[at + static_cast<size_t>(i)] = static_cast<uint8_t>(value >> (8 * i));
    Reseal(b);
    return b;
  };
  const size_t step = 20, edits = 36;
  EXPECT_NE(
      LoadError(with(step, ~uint64_t{0})).find("step count 18446744073709551615 is beyond 2^63"),
      std::string::npos);
  EXPECT_NE(LoadError(with(edits, (uint64_t{1} << 63) + 1)).find("edit count"), std::string::npos);
  World far = io::DecodeWorld(with(step, uint64_t{1} << 63), "w.sand", Def());
  far.Step();
  EXPECT_EQ(far.StepCount(), (uint64_t{1} << 63) + 1) << "2^63 is far from wrapping";
}

}  // namespace sandfall::test

namespace sandfall::test {

TEST(Save, ALayerThisSandfallDoesNotKnowIsRefusedByName) {
  WorldDef def = Def();
  def.width = 20, def.height = 10;
  World w(def);
  Fill(w, 2, 2, 8, 5, "sand");
  std::vector<uint8_t> b = io::EncodeWorld(w);
  const std::string plane = "temperature";
  auto at = std::search(b.begin(), b.end(), plane.begin(), plane.end());
  ASSERT_NE(at, b.end());
  *(at + static_cast<std::ptrdiff_t>(plane.size()) - 1) = 'x';
  Reseal(b);
  EXPECT_NE(LoadError(b).find("layer \"temperaturx\" is not one this sandfall knows"),
            std::string::npos)
      << LoadError(b);
}

}  // namespace sandfall::test

// [SECTION] Saves of version 6 made to do harm

namespace sandfall::test {
namespace {

/// `good` with its payload replaced by `layers` zero bytes and a bodies section of `bytes` bytes
/// that says it holds `bodies` bodies (all its other bytes zero), resealed: compressed a piece at
/// a time, so a payload of a gigabyte costs the test a few megabytes.
std::vector<uint8_t> WithBodiesSection(const std::vector<uint8_t>& good, uint32_t bodies,
                                       uint64_t bytes) {
  const size_t at = Payload(good).first;
  uint64_t layers = 0;
  for (int i = 0; i < 8; ++i) layers |= uint64_t{good[at - 24 + static_cast<size_t>(i)]} << (8 * i);
  std::vector<uint8_t> out(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(at));
  const std::unique_ptr<ZSTD_CCtx, size_t (*)(ZSTD_CCtx*)> cctx(ZSTD_createCCtx(), ZSTD_freeCCtx);
  EXPECT_FALSE(ZSTD_isError(ZSTD_CCtx_setPledgedSrcSize(cctx.get(), layers + bytes)));
  std::vector<uint8_t> piece(1 << 20, 0), packed(ZSTD_compressBound(piece.size()));
  auto feed = [&](uint64_t n, ZSTD_EndDirective end) {
    ZSTD_inBuffer in{piece.data(), static_cast<size_t>(n), 0};
    for (;;) {
      ZSTD_outBuffer o{packed.data(), packed.size(), 0};
      const size_t left = ZSTD_compressStream2(cctx.get(), &o, &in, end);
      EXPECT_FALSE(ZSTD_isError(left));
      out.insert(out.end(), packed.begin(), packed.begin() + static_cast<std::ptrdiff_t>(o.pos));
      if (end == ZSTD_e_end ? left == 0 : in.pos == in.size) return;
    }
  };
  auto zeros = [&](uint64_t n) {
    for (; n > piece.size(); n -= piece.size()) feed(piece.size(), ZSTD_e_continue);
    feed(n, ZSTD_e_continue);
  };
  zeros(layers);
  for (int i = 0; i < 4; ++i)
    piece[static_cast<size_t>(i)] = static_cast<uint8_t>(bodies >> (8 * i));
  feed(4, ZSTD_e_continue);
  std::fill_n(piece.begin(), 4, 0);
  zeros(bytes - 4);
  feed(0, ZSTD_e_end);
  const uint64_t frame = out.size() - at;
  for (int i = 0; i < 8; ++i) {
    out[at - 16 + static_cast<size_t>(i)] = static_cast<uint8_t>(bytes >> (8 * i));
    out[at - 8 + static_cast<size_t>(i)] = static_cast<uint8_t>(frame >> (8 * i));
  }
  out.resize(out.size() + 8);
  Reseal(out);
  return out;
}

/// The most memory this process has held, bytes.
uint64_t PeakBytes() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return static_cast<uint64_t>(u.ru_maxrss) * 1024;
}

}  // namespace

TEST(Save, ABodiesSectionTooBigForTheWorldIsRefusedBeforeItIsUnpacked) {
  // 37 million bodies of no cells in a 200x150 world, a gigabyte that packs into a few dozen
  // KB: it took 3.0 GB to find that body 0 has no cells.
  WorldDef def = Def();
  def.width = 200, def.height = 150;
  const std::vector<uint8_t> b =
      WithBodiesSection(io::EncodeWorld(World(def)), 37000000, uint64_t{37000000} * 29 + 4);
  EXPECT_LT(b.size(), 200u * 1024);
  const uint64_t before = PeakBytes();
  EXPECT_NE(LoadError(b).find("the bodies section's 1073000004 bytes are more than the bodies of "
                              "a 200x150 world can take (1110004)"),
            std::string::npos)
      << LoadError(b);
  EXPECT_LT(PeakBytes(), before + (64u << 20)) << "nothing unpacked";
}

TEST(Save, ABodiesSectionThatClaimsMoreThanItHoldsFailsAtItsFirstBadBody) {
  // Within the world's bound: 1000 bodies named in 30 KB of zeros, as many as the world could
  // hold, the first of them with no cells.
  WorldDef def = Def();
  def.width = 200, def.height = 150;
  const std::vector<uint8_t> b =
      WithBodiesSection(io::EncodeWorld(World(def)), 1000, 1000 * 29 + 4);
  EXPECT_EQ(LoadError(b), "w.sand: body 0 has no cells");
  std::vector<uint8_t> many(4 + 29 * 31000, 0);
  many[0] = 31000 & 0xff, many[1] = 31000 >> 8;
  EXPECT_THROW(
      {
        try {
          io::DecodeBodies(many, "w.sand", 200 * 150);
        } catch (const io::Error& e) {
          EXPECT_STREQ(e.what(),
                       "w.sand: the bodies section holds 31000 bodies, more than the world's "
                       "30000 cells");
          throw;
        }
      },
      io::Error);
}

}  // namespace sandfall::test

namespace sandfall::test {

TEST(Save, ABodyOfAMaterialDroppedOrNoLongerRigidLoadsAsCellsAndIsCounted) {
  // A falling plank of wood, saved; loaded under tables where wood is gone, static but not
  // rigid, and a powder: "body 1's cell (58, 40) is not of a rigid material", even with
  // --drop-unknown, and the window's reload of the materials (F5) failed the same way.
  auto def_of = [](const std::string& name, Kind kind, bool rigid, bool anchored) {
    MaterialDef m;
    m.name = name, m.kind = kind, m.rigid = rigid, m.anchored = anchored;
    m.color = kind == Kind::kEmpty ? 0 : static_cast<uint32_t>(name.back());
    return m;
  };
  const MaterialDef empty = def_of("empty", Kind::kEmpty, false, false),
                    wall = def_of("wall", Kind::kStatic, false, true);
  auto table = [&](std::vector<MaterialDef> defs) {
    return std::make_shared<const MaterialTable>(std::move(defs), std::vector<ReactionDef>{});
  };
  WorldDef def = Def(true);
  def.width = 100, def.height = 70;
  def.materials = table({empty, wall, def_of("wood", Kind::kStatic, true, false)});
  World w(def);
  const int wood = w.Materials().Find("wood");
  for (int x = 0; x < 100; ++x) w.Set(x, 69, 1);  // a floor of wall
  for (int y = 20; y <= 24; ++y)
    for (int x = 20; x <= 45; ++x) w.Set(x, y, wood);  // a block of static wood
  Brush dab;
  dab.body = true, dab.radius = 0;
  w.Paint(60, 30, wood, dab);
  w.Paint(61, 30, wood, dab);
  w.Step(1);
  ASSERT_EQ(w.Bodies().size(), 1u);
  w.Step(5);
  const std::vector<uint8_t> bytes = io::EncodeWorld(w);
  struct Case {
    const char* what;
    std::vector<MaterialDef> defs;
    int wood;  // the material of the body's cells after the load, or -1: empty
  };
  const Case cases[] = {
      {"dropped", {empty, wall}, -1},
      {"no longer rigid", {empty, wall, def_of("wood", Kind::kStatic, false, false)}, 2},
      {"a powder", {empty, wall, def_of("wood", Kind::kPowder, false, false)}, 2},
  };
  for (const Case& c : cases) {
    WorldDef after = def;
    after.materials = table(c.defs);
    int64_t dropped = -1, bodies = -1;
    io::LoadOptions o;
    o.drop_unknown = true, o.dropped = &dropped, o.bodies_dropped = &bodies;
    const World loaded = io::DecodeWorld(bytes, "w.sand", after, o);
    EXPECT_EQ(bodies, 1) << c.what;
    EXPECT_TRUE(loaded.Bodies().empty()) << c.what;
    const BodyCell cell = w.Bodies()[0].cells[0];
    EXPECT_EQ(loaded.At(cell.x, cell.y).material, c.wood < 0 ? 0 : c.wood) << c.what;
    EXPECT_EQ(dropped, c.wood < 0 ? 26 * 5 + 2 : 0) << c.what;
    // The same through a reload of the materials, as the window's F5 and the page do it.
    int64_t reloaded = -1;
    EXPECT_TRUE(io::WithMaterials(w, after, nullptr, &reloaded).Bodies().empty()) << c.what;
    EXPECT_EQ(reloaded, 1) << c.what;
  }
  // Without --drop-unknown, a dropped material is still an error, but the others load.
  WorldDef after = def;
  after.materials = table(cases[0].defs);
  EXPECT_THROW(io::DecodeWorld(bytes, "w.sand", after), io::Error);
  after.materials = table(cases[1].defs);
  EXPECT_TRUE(io::DecodeWorld(bytes, "w.sand", after).Bodies().empty());
}

}  // namespace sandfall::test

namespace sandfall::test {
namespace {

/// `good` with its payload unpacked, changed by `edit` (the bodies section is what follows the
/// layers, so a change of length changes it), and packed and sealed again.
std::vector<uint8_t> Repacked(const std::vector<uint8_t>& good,
                              const std::function<void(std::vector<uint8_t>&)>& edit) {
  const auto [at, size] = Payload(good);
  uint64_t layers = 0;
  for (int i = 0; i < 8; ++i) layers |= uint64_t{good[at - 24 + static_cast<size_t>(i)]} << (8 * i);
  std::vector<uint8_t> raw(ZSTD_getFrameContentSize(good.data() + at, size));
  EXPECT_EQ(ZSTD_decompress(raw.data(), raw.size(), good.data() + at, size), raw.size());
  edit(raw);
  std::vector<uint8_t> out(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(at));
  std::vector<uint8_t> frame(ZSTD_compressBound(raw.size()));
  const std::unique_ptr<ZSTD_CCtx, size_t (*)(ZSTD_CCtx*)> cctx(ZSTD_createCCtx(), ZSTD_freeCCtx);
  ZSTD_CCtx_setParameter(cctx.get(), ZSTD_c_checksumFlag, 1);
  frame.resize(ZSTD_compress2(cctx.get(), frame.data(), frame.size(), raw.data(), raw.size()));
  out.insert(out.end(), frame.begin(), frame.end());
  const uint64_t bodies = raw.size() - layers, packed = frame.size();
  for (int i = 0; i < 8; ++i) {
    out[at - 16 + static_cast<size_t>(i)] = static_cast<uint8_t>(bodies >> (8 * i));
    out[at - 8 + static_cast<size_t>(i)] = static_cast<uint8_t>(packed >> (8 * i));
  }
  out.resize(out.size() + 8);
  Reseal(out);
  return out;
}

}  // namespace

TEST(Save, AnInfiniteAirPressureIsRefusedSayingSoAndTheRange) {
  // "air cell 100 is not a number", for a value that is a number, and no word of the range.
  WorldDef def = Def();
  def.width = 40, def.height = 20;
  World w(def);
  w.Blow(20, 10, 2.0f, 0.0f, 6);
  w.Step(2);
  ASSERT_FALSE(w.AirStill());
  const std::vector<uint8_t> good = io::EncodeWorld(w);
  // The air's pressure is the layer after the cells, temperatures and charges: its byte planes
  // from there, one value per 4x4 cells.
  const size_t cells = 40 * 20, air = 10 * 5, pressure = cells * (4 + 4 + 4);
  auto with = [&](float v) {
    return Repacked(good, [&](std::vector<uint8_t>& raw) {
      uint32_t bits;
      std::memcpy(&bits, &v, 4);
      for (size_t b = 0; b < 4; ++b)
        raw[pressure + b * air + 7] = static_cast<uint8_t>(bits >> (8 * b));
    });
  };
  EXPECT_EQ(
      LoadError(with(INFINITY)),
      "w.sand: layer air_pressure: air cell 7 is infinite (a pressure is -256 to 256 air units)");
  EXPECT_EQ(LoadError(with(NAN)),
            "w.sand: layer air_pressure: air cell 7 is not a number (a "
            "pressure is -256 to 256 air units)");
  EXPECT_EQ(io::DecodeWorld(with(1e6f), "w.sand", Def()).AirAt(29, 1).pressure, 256.0f)
      << "a finite one past the limit is held at it";
}

TEST(Save, AMaterialNamedTwiceOrAnEmptyBodiesSectionIsRefused) {
  WorldDef def = Def();
  def.width = def.height = 8;
  const std::vector<uint8_t> good = io::EncodeWorld(World(def));
  std::vector<uint8_t> twice = good;
  const std::string wall = "\x04wall", sand = "\x04sand";
  const auto at = std::search(twice.begin(), twice.end(), wall.begin(), wall.end());
  ASSERT_NE(at, twice.end());
  std::copy(sand.begin(), sand.end(), at);
  Reseal(twice);
  EXPECT_EQ(LoadError(twice), "w.sand: material \"sand\" is named twice");
  // A version 6 save's bodies section is its count of bodies at least.
  const std::vector<uint8_t> none =
      Repacked(good, [](std::vector<uint8_t>& raw) { raw.erase(raw.end() - 4, raw.end()); });
  EXPECT_EQ(
      LoadError(none),
      "w.sand: the bodies section has 0 bytes: it holds its count of bodies (4 bytes) at least");
}

}  // namespace sandfall::test
