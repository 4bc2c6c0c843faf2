// The open dialog's file list: worlds only (saves, creations, scenes of materials' colours), newest
// first, each with its world's size and a thumbnail; shots kept in a folder of their own.
#include "files.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <utime.h>

#include "grid.h"
#include "sandfall/io.h"
#include "sandfall/save.h"
#include "temp_dir.h"

namespace sandfall::app {
namespace {

void Age(const std::string& path, int64_t seconds_ago) {
  struct utimbuf t;
  t.actime = t.modtime = static_cast<time_t>(1700000000 - seconds_ago);
  ASSERT_EQ(::utime(path.c_str(), &t), 0);
}

TEST(Files, OnlyWorldsAreListedNewestFirstWithTheirSizesAndThumbnails) {
  test::TempDir dir;
  World small = test::Empty(40, 30);
  io::SaveWorld(dir / "old.sand", small);
  World scene = test::Empty(200, 150);
  test::Fill(scene, 0, 100, 199, 149, "sand");
  io::WritePng(dir / "scene.png", io::SceneImage(scene));
  io::SaveWorld(dir / "new.sand", test::Empty(640, 360));
  // A screenshot: a PNG whose colours are no material's scene colours (a GIF's frame is alike).
  io::Image shot(64, 48);
  for (size_t i = 0; i < shot.rgba.size(); i += 4)
    shot.rgba[i] = 12, shot.rgba[i + 1] = 200, shot.rgba[i + 2] = 77, shot.rgba[i + 3] = 255;
  io::WritePng(dir / "sandfall-20261225-120000.png", shot);
  dir.Write("notes.txt", "not a world");
  dir.Write("fake.png", "not a png either, but named like one");
  dir.Write(".hidden.sand", "");
  Age(dir / "old.sand", 300);
  Age(dir / "scene.png", 200);
  Age(dir / "new.sand", 100);
  Age(dir / "fake.png", 400);
  const std::vector<WorldFile> files = ListWorlds(dir.path(), io::DefaultMaterials());
  ASSERT_EQ(files.size(), 3u) << "the screenshot and the fake are no worlds";
  EXPECT_EQ(files[0].name, "new.sand");
  EXPECT_EQ(files[0].width, 640);
  EXPECT_EQ(files[0].height, 360);
  EXPECT_EQ(files[1].name, "scene.png");
  EXPECT_EQ(files[1].width, 200);
  EXPECT_EQ(files[1].height, 150);
  EXPECT_EQ(files[2].name, "old.sand");
  EXPECT_EQ(files[2].width, 40);
  EXPECT_EQ(files[0].path, dir / "new.sand");
  // The scene's thumbnail: at most 48 px a side, as wide as tall as the world (4:3), its top
  // empty (dark) and its bottom half sand.
  const io::Image& t = files[1].thumbnail;
  ASSERT_LE(t.width, kThumbnailSide);
  ASSERT_GE(t.width, kThumbnailSide * 3 / 4);
  ASSERT_EQ(t.height * 4, t.width * 3);
  auto brightness = [&](int x, int y) {
    const uint8_t* p = &t.rgba[(static_cast<size_t>(y) * t.width + x) * 4];
    return p[0] + p[1] + p[2];
  };
  EXPECT_LT(brightness(t.width / 2, t.height / 8) * 4, brightness(t.width / 2, t.height * 7 / 8));
  EXPECT_GT(brightness(t.width / 2, t.height * 7 / 8), 300);
}

TEST(Files, ShotsGoToAFolderOfTheirOwn) {
  test::TempDir dir;
  const std::string shots = ShotsFolder(dir.path());
  EXPECT_EQ(shots, dir / "shots");
  EXPECT_TRUE(IsFolder(shots));
  EXPECT_EQ(ShotsFolder(dir.path()), shots) << "again: the same folder";
}

TEST(Files, AFolderThatCannotBeReadListsNothing) {
  EXPECT_TRUE(ListWorlds("/nonexistent/folder", io::DefaultMaterials()).empty());
  int w = 0, h = 0;
  EXPECT_FALSE(PeekWorldSize("/nonexistent/x.png", w, h));
  EXPECT_FALSE(PeekWorldSize("/tmp", w, h)) << "a folder is no world";
}

TEST(Files, FolderOfAPath) {
  EXPECT_EQ(FolderOf("a.sand"), ".");
  EXPECT_EQ(FolderOf("/x/y/a.sand"), "/x/y");
  EXPECT_EQ(FolderOf("/a.sand"), "/");
  EXPECT_TRUE(IsFolder("/tmp"));
  EXPECT_FALSE(IsFolder(""));
}

}  // namespace
}  // namespace sandfall::app
