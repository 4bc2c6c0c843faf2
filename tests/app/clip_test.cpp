// GIF clips of the window: F9 starts one named by the time in the shots folder, frames are added
// about 30 times a second whatever the window's frame rate, and F9 again, or a world of another
// size, saves it.
#include "clip.h"

#include <gif_lib.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "temp_dir.h"

namespace sandfall::app {
namespace {

/// Runs the test in a folder of its own (the clip is written in the working folder).
class InTempDir {
 public:
  InTempDir() {
    char here[4096];
    was_ = ::getcwd(here, sizeof here) ? here : ".";
    EXPECT_EQ(::chdir(dir_.path().c_str()), 0);
  }
  ~InTempDir() { EXPECT_EQ(::chdir(was_.c_str()), 0); }
  const test::TempDir& dir() const { return dir_; }

 private:
  test::TempDir dir_;
  std::string was_;
};

PlayOptions Small() {
  PlayOptions o;
  o.width = 16, o.height = 12;
  o.threads = 1;
  return o;
}

/// The one GIF in `folder` and its frames read back with giflib, or -1 if there is none.
int FramesOfTheClip(const std::string& folder, std::string* name = nullptr) {
  std::error_code error_code;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error_code)) {
    const std::string f = entry.path().string();
    if (f.size() < 4 || f.substr(f.size() - 4) != ".gif") continue;
    if (name) *name = f;
    int error = 0;
    GifFileType* gif = DGifOpenFileName(f.c_str(), &error);
    if (!gif) return -1;
    const int frames = DGifSlurp(gif) == GIF_OK ? gif->ImageCount : -1;
    DGifCloseFile(gif, &error);
    return frames;
  }
  return -1;
}

TEST(GifClip, F9RecordsAboutThirtyFramesASecondAndF9AgainSavesThem) {
  InTempDir here;
  Game g(Small());
  GifClip clip;
  clip.folder = here.dir().path();
  const io::Image pixels(16, 12);
  clip.toggle = true;
  clip.Frame(g, pixels, 10.0);
  ASSERT_TRUE(clip.Recording());
  EXPECT_NE(g.message.find("recording " + (here.dir() / "shots/sandfall-")), std::string::npos)
      << g.message;
  clip.Frame(g, pixels, 10.01);  // a frame of a fast window: too soon for the clip
  clip.Frame(g, pixels, 10.04);
  clip.Frame(g, pixels, 10.05);
  clip.Frame(g, pixels, 10.08);
  clip.toggle = true;
  clip.Frame(g, pixels, 10.09);
  EXPECT_FALSE(clip.Recording());
  std::string name;
  EXPECT_EQ(FramesOfTheClip(here.dir() / "shots", &name), 3);
  EXPECT_EQ(g.message, "saved " + name);
}

TEST(GifClip, AWorldOfAnotherSizeSavesTheClip) {
  InTempDir here;
  Game g(Small());
  GifClip clip;
  clip.folder = here.dir().path();
  clip.toggle = true;
  clip.Frame(g, io::Image(16, 12), 1.0);
  ASSERT_TRUE(clip.Recording());
  clip.Frame(g, io::Image(30, 20), 1.1);
  EXPECT_FALSE(clip.Recording());
  EXPECT_EQ(FramesOfTheClip(here.dir() / "shots"), 1);
}

TEST(GifClip, StoppingWhenNothingIsRecordedSaysNothing) {
  InTempDir here;
  Game g(Small());
  GifClip clip;
  clip.Stop(g);
  EXPECT_FALSE(clip.Recording());
  EXPECT_EQ(g.message, "");
  EXPECT_TRUE(here.dir().Files().empty());
}

}  // namespace
}  // namespace sandfall::app
