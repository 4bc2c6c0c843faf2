// GIF clips last as long as their frames were shown: each frame's delay is rounded to GIF's
// hundredths of a second with the rounding carried on, so a clip does not drift slow or fast.
#include "sandfall/gif.h"

#include <gif_lib.h>
#include <gtest/gtest.h>

#include <vector>

#include "temp_dir.h"

namespace sandfall::io {
namespace {

/// Each frame's delay in hundredths of a second, read back with giflib.
std::vector<int> Delays(const std::string& path) {
  int error = 0;
  GifFileType* gif = DGifOpenFileName(path.c_str(), &error);
  EXPECT_NE(gif, nullptr);
  std::vector<int> delays;
  if (!gif) return delays;
  EXPECT_EQ(DGifSlurp(gif), GIF_OK);
  for (int i = 0; i < gif->ImageCount; ++i) {
    GraphicsControlBlock gcb;
    EXPECT_EQ(DGifSavedExtensionToGCB(gif, i, &gcb), GIF_OK);
    delays.push_back(gcb.DelayTime);
  }
  DGifCloseFile(gif, &error);
  return delays;
}

int Sum(const std::vector<int>& v) {
  int s = 0;
  for (int d : v) s += d;
  return s;
}

TEST(Gif, AClipOfThirtyFramesASecondLastsAsLongAsItWasRecorded) {
  test::TempDir dir;
  Image frame(8, 8);
  GifWriter gif(dir / "clip.gif", 8, 8, 3);
  for (int i = 0; i < 90; ++i) gif.Add(frame, 1.0 / 30);
  gif.Finish();
  const std::vector<int> delays = Delays(dir / "clip.gif");
  ASSERT_EQ(delays.size(), 90u);
  EXPECT_EQ(Sum(delays), 300) << "three seconds, not 2.7 (3 each) or 3.6 (4 each)";
  for (int d : delays) EXPECT_TRUE(d == 3 || d == 4) << d;
}

TEST(Gif, FramesOfUnevenLengthAddUpToTheirTotal) {
  test::TempDir dir;
  Image frame(4, 4);
  GifWriter gif(dir / "uneven.gif", 4, 4, 3);
  const double shown[] = {0.033, 0.050, 0.017, 0.120, 0.0666, 0.0333, 0.041};
  double total = 0;
  for (double s : shown) gif.Add(frame, s), total += s;
  gif.Finish();
  EXPECT_NEAR(Sum(Delays(dir / "uneven.gif")), total * 100, 1.0);
}

TEST(Gif, EveryFourStepsIsAFifteenthOfASecond) {
  test::TempDir dir;
  Image frame(4, 4);
  GifWriter gif(dir / "run.gif", 4, 4, 6);
  for (int i = 0; i < 30; ++i) gif.Add(frame, 4 / 60.0);
  gif.Finish();
  EXPECT_EQ(Sum(Delays(dir / "run.gif")), 200);
}

TEST(Gif, NoFrameIsShorterThanViewersPlay) {
  test::TempDir dir;
  Image frame(4, 4);
  GifWriter gif(dir / "fast.gif", 4, 4, 2);
  for (int i = 0; i < 10; ++i) gif.Add(frame, 0.005);
  gif.Finish();
  for (int d : Delays(dir / "fast.gif")) EXPECT_GE(d, 2);
}

TEST(Gif, FramesWithoutATimeShowForTheWritersDelay) {
  test::TempDir dir;
  Image frame(4, 4);
  GifWriter gif(dir / "fixed.gif", 4, 4, 7);
  for (int i = 0; i < 5; ++i) gif.Add(frame);
  gif.Finish();
  EXPECT_EQ(Delays(dir / "fixed.gif"), std::vector<int>(5, 7));
}

}  // namespace
}  // namespace sandfall::io
