// The open dialog's file list: scenes and saves only, newest first, each with its world's size.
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

TEST(Files, ListScenesAndSavesNewestFirstWithTheirSizes) {
  test::TempDir dir;
  World small = test::Empty(40, 30);
  io::SaveWorld(dir / "old.sand", small);
  io::WritePng(dir / "scene.png", io::SceneImage(test::Empty(200, 150)));
  io::SaveWorld(dir / "new.sand", test::Empty(640, 360));
  dir.Write("notes.txt", "not a world");
  dir.Write("fake.png", "not a png either, but named like one");
  dir.Write(".hidden.sand", "");
  Age(dir / "old.sand", 300);
  Age(dir / "scene.png", 200);
  Age(dir / "new.sand", 100);
  Age(dir / "fake.png", 400);
  const std::vector<WorldFile> files = ListWorlds(dir.path());
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(files[0].name, "new.sand");
  EXPECT_EQ(files[0].width, 640);
  EXPECT_EQ(files[0].height, 360);
  EXPECT_EQ(files[1].name, "scene.png");
  EXPECT_EQ(files[1].width, 200);
  EXPECT_EQ(files[1].height, 150);
  EXPECT_EQ(files[2].name, "old.sand");
  EXPECT_EQ(files[2].width, 40);
  EXPECT_EQ(files[3].name, "fake.png");
  EXPECT_EQ(files[3].width, 0) << "listed, with no size: opening it says what is wrong";
  EXPECT_EQ(files[0].path, dir / "new.sand");
}

TEST(Files, AFolderThatCannotBeReadListsNothing) {
  EXPECT_TRUE(ListWorlds("/nonexistent/folder").empty());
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
