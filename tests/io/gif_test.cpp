// GIF clips: a clip stops growing at its bound and can still be finished, and an unfinished
// clip leaves nothing behind.
#include "sandfall/gif.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <set>
#include <string>

#include "temp_dir.h"

namespace sandfall::io {
namespace {

using sandfall::test::TempDir;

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
