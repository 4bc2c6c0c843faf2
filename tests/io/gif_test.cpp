// GIF clips: they last as long as their frames were shown (each frame's delay is rounded to
// GIF's hundredths of a second with the rounding carried on, so a clip does not drift slow or
// fast); a clip stops growing at its bound and can still be finished, and an unfinished clip
// leaves nothing behind.
#include "sandfall/gif.h"

#include <gif_lib.h>
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "temp_dir.h"

namespace sandfall::io {
namespace {

using sandfall::test::TempDir;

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
  TempDir dir;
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
  TempDir dir;
  Image frame(4, 4);
  GifWriter gif(dir / "uneven.gif", 4, 4, 3);
  const double shown[] = {0.033, 0.050, 0.017, 0.120, 0.0666, 0.0333, 0.041};
  double total = 0;
  for (double s : shown) gif.Add(frame, s), total += s;
  gif.Finish();
  EXPECT_NEAR(Sum(Delays(dir / "uneven.gif")), total * 100, 1.0);
}

TEST(Gif, EveryFourStepsIsAFifteenthOfASecond) {
  TempDir dir;
  Image frame(4, 4);
  GifWriter gif(dir / "run.gif", 4, 4, 6);
  for (int i = 0; i < 30; ++i) gif.Add(frame, 4 / 60.0);
  gif.Finish();
  EXPECT_EQ(Sum(Delays(dir / "run.gif")), 200);
}

TEST(Gif, NoFrameIsShorterThanViewersPlay) {
  TempDir dir;
  Image frame(4, 4);
  GifWriter gif(dir / "fast.gif", 4, 4, 2);
  for (int i = 0; i < 10; ++i) gif.Add(frame, 0.005);
  gif.Finish();
  for (int d : Delays(dir / "fast.gif")) EXPECT_GE(d, 2);
}

TEST(Gif, FramesWithoutATimeShowForTheWritersDelay) {
  TempDir dir;
  Image frame(4, 4);
  GifWriter gif(dir / "fixed.gif", 4, 4, 7);
  for (int i = 0; i < 5; ++i) gif.Add(frame);
  gif.Finish();
  EXPECT_EQ(Delays(dir / "fixed.gif"), std::vector<int>(5, 7));
}

Image Noise(int w, int h, uint32_t seed) {
  Image img(w, h);
  std::mt19937 rng(seed);
  for (uint8_t& b : img.rgba) b = static_cast<uint8_t>(rng());
  return img;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Gif, AClipStopsAtItsBoundAndStillFinishes) {
  TempDir dir;
  const std::string path = dir / "clip.gif";
  const uint64_t bound = 100000;
  GifWriter gif(path, 64, 64, 4, bound);
  int added = 0;
  for (int i = 0; i < 100 && gif.Add(Noise(64, 64, static_cast<uint32_t>(i))); ++i) ++added;
  EXPECT_TRUE(gif.Full());
  EXPECT_GT(added, 3);
  EXPECT_LT(added, 100);
  EXPECT_EQ(gif.Frames(), added);
  EXPECT_FALSE(gif.Add(Noise(64, 64, 1))) << "a full clip stays full";
  gif.Finish();
  const std::string bytes = ReadText(path);
  EXPECT_LE(bytes.size(), bound);
  EXPECT_EQ(bytes.substr(0, 6), "GIF89a");
  EXPECT_EQ(bytes.back(), ';') << "the trailer: a whole GIF";
  size_t frames = 0;
  for (size_t i = 0; (i = bytes.find("\x21\xf9\x04", i)) != std::string::npos; ++i) ++frames;
  EXPECT_EQ(frames, static_cast<size_t>(added));
  EXPECT_EQ(dir.Files(), std::set<std::string>{"clip.gif"});
}

TEST(Gif, AnUnfinishedClipLeavesNothing) {
  TempDir dir;
  {
    GifWriter gif(dir / "clip.gif", 300, 200, 4);
    for (int i = 0; i < 5; ++i) ASSERT_TRUE(gif.Add(Noise(300, 200, static_cast<uint32_t>(i))));
    EXPECT_EQ(dir.Files().size(), 1u) << "the temporary, being written";
  }
  EXPECT_TRUE(dir.Files().empty());
}

}  // namespace
}  // namespace sandfall::io
