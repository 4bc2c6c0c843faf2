// PNGs in and out: exact round trips, one-line errors for files that are not PNGs or are too
// large, and writes that never leave a part of a file behind.
#include <dirent.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "sandfall/io.h"
#include "temp_dir.h"

namespace sandfall::io {
namespace {

using sandfall::test::TempDir;

std::vector<uint8_t> Bytes(const std::string& s) {
  return {s.begin(), s.end()};
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// An image whose every pixel differs, alpha included.
Image Pattern(int w, int h) {
  Image img(w, h);
  for (size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = static_cast<uint8_t>(i * 37 + i / 5);
  return img;
}

/// The message of the io::Error that decoding `bytes` throws, or "".
std::string DecodeError(std::span<const uint8_t> bytes, const std::string& name) {
  try {
    DecodePng(bytes, name);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind, Error::Kind::kInput) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error decoding " << name;
  return "";
}

uint32_t Crc32(const uint8_t* p, size_t n) {
  uint32_t c = 0xFFFFFFFFu;
  for (size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return c ^ 0xFFFFFFFFu;
}

void Put32(std::vector<uint8_t>& out, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<uint8_t>(v >> s));
}

void Chunk(std::vector<uint8_t>& out, const char* type, const std::vector<uint8_t>& data) {
  Put32(out, static_cast<uint32_t>(data.size()));
  size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  Put32(out, Crc32(out.data() + start, out.size() - start));
}

/// A PNG header claiming an RGBA image of w x h, with a token IDAT and IEND: enough for a
/// reader to learn the size, far too little to hold the pixels.
std::vector<uint8_t> HeaderOnlyPng(uint32_t w, uint32_t h) {
  std::vector<uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::vector<uint8_t> ihdr;
  Put32(ihdr, w);
  Put32(ihdr, h);
  ihdr.insert(ihdr.end(), {8, 6, 0, 0, 0});  // 8-bit RGBA, deflate, no filter, no interlace
  Chunk(out, "IHDR", ihdr);
  Chunk(out, "IDAT", {0x78, 0x9C, 0x03, 0x00, 0x00, 0x00, 0x00, 0x01});
  Chunk(out, "IEND", {});
  return out;
}

TEST(Png, EncodeDecodeRoundTripsEveryByte) {
  Image img = Pattern(37, 21);
  std::vector<uint8_t> png = EncodePng(img);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png[1], 'P');
  EXPECT_EQ(png[2], 'N');
  EXPECT_EQ(png[3], 'G');
  Image back = DecodePng(png, "pattern.png");
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 21);
  EXPECT_EQ(back.rgba, img.rgba);
}

TEST(Png, OnePixelRoundTrips) {
  Image img(1, 1);
  img.rgba = {1, 2, 3, 4};
  Image back = DecodePng(EncodePng(img), "one.png");
  EXPECT_EQ(back.width, 1);
  EXPECT_EQ(back.height, 1);
  EXPECT_EQ(back.rgba, img.rgba);
}

TEST(Png, WriteAndReadRoundTripThroughAFile) {
  TempDir dir;
  std::string path = dir.path() + "/out.png";
  Image img = Pattern(64, 3);
  WritePng(path, img);
  Image back = ReadPng(path);
  EXPECT_EQ(back.width, 64);
  EXPECT_EQ(back.height, 3);
  EXPECT_EQ(back.rgba, img.rgba);
  EXPECT_EQ(dir.Files(), std::set<std::string>{"out.png"}) << "no temporary file left";
}

TEST(Png, ReadsTheShippedScenes) {
  Image img = ReadPng(std::string(SANDFALL_SOURCE_DIR) + "/scenes/hourglass.png");
  EXPECT_EQ(img.width, 240);
  EXPECT_EQ(img.height, 360);
  EXPECT_EQ(img.rgba.size(), size_t{240} * 360 * 4);
}

TEST(Png, GarbageIsAnErrorNamingTheInput) {
  std::vector<uint8_t> junk = Bytes("this is not a PNG file, just some text that goes on a while");
  std::string m = DecodeError(junk, "junk.png");
  EXPECT_EQ(m.rfind("junk.png: ", 0), 0u) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
}

TEST(Png, EmptyInputIsAnErrorNamingTheInput) {
  std::string m = DecodeError({}, "empty.png");
  EXPECT_EQ(m.rfind("empty.png: ", 0), 0u) << m;
}

TEST(Png, TruncatedPngIsAnErrorNamingTheInput) {
  std::vector<uint8_t> png = EncodePng(Pattern(200, 100));
  for (size_t keep : {size_t{4}, size_t{20}, size_t{60}, png.size() / 2, png.size() - 13}) {
    std::vector<uint8_t> cut(png.begin(), png.begin() + static_cast<ptrdiff_t>(keep));
    std::string m = DecodeError(cut, "cut.png");
    EXPECT_EQ(m.rfind("cut.png: ", 0), 0u) << keep << " bytes: " << m;
  }
}

TEST(Png, TruncatedSceneFileIsAnErrorNamingThePath) {
  TempDir dir;
  std::string scene = ReadText(std::string(SANDFALL_SOURCE_DIR) + "/scenes/hourglass.png");
  ASSERT_GT(scene.size(), 100u);
  std::string path = dir.path() + "/half.png";
  std::ofstream(path, std::ios::binary) << scene.substr(0, scene.size() / 2);
  try {
    ReadPng(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
  }
}

TEST(Png, CorruptedPixelDataIsAnError) {
  std::vector<uint8_t> png = EncodePng(Pattern(50, 50));
  // Flip bytes in the middle of the compressed data: the CRC no longer matches.
  for (size_t i = png.size() / 2; i < png.size() / 2 + 16; ++i) png[i] ^= 0x5A;
  std::string m = DecodeError(png, "flipped.png");
  EXPECT_EQ(m.rfind("flipped.png: ", 0), 0u) << m;
}

TEST(Png, TheLargestSideIsAllowed) {
  Image wide(kMaxWorldSide, 1);
  wide.rgba[0] = 9;
  Image back = DecodePng(EncodePng(wide), "wide.png");
  EXPECT_EQ(back.width, kMaxWorldSide);
  EXPECT_EQ(back.rgba, wide.rgba);
}

TEST(Png, ASideOver8192IsAnError) {
  std::string m = DecodeError(EncodePng(Image(kMaxWorldSide + 1, 1)), "wide.png");
  EXPECT_EQ(m.rfind("wide.png: ", 0), 0u) << m;
  EXPECT_NE(m.find("8193x1"), std::string::npos) << m;
  EXPECT_NE(m.find("8192"), std::string::npos) << m;

  m = DecodeError(EncodePng(Image(2, kMaxWorldSide + 1)), "tall.png");
  EXPECT_NE(m.find("2x8193"), std::string::npos) << m;
}

TEST(Png, AHugeHeaderIsRejectedBeforeThePixelsAreRead) {
  // 9000 x 9000 RGBA would be 324 MB; the header alone must be enough to refuse it.
  std::string m = DecodeError(HeaderOnlyPng(9000, 9000), "huge.png");
  EXPECT_EQ(m.rfind("huge.png: ", 0), 0u) << m;
  EXPECT_NE(m.find("9000x9000"), std::string::npos) << m;
  m = DecodeError(HeaderOnlyPng(100, 20000), "tall.png");
  EXPECT_NE(m.find("100x20000"), std::string::npos) << m;
}

TEST(Png, AChunkLongerThanTheFileIsRefusedBeforeRoomIsMadeForIt) {
  std::vector<uint8_t> png = HeaderOnlyPng(4, 4);
  png.resize(8 + 25);  // the signature and IHDR, then a text chunk that claims 2 GB
  Put32(png, 0x7e00001a);
  png.insert(png.end(), {'t', 'E', 'X', 't', 'S', 'o', 'f', 't'});
  EXPECT_NE(DecodeError(png, "long.png").find("long.png: broken PNG (it has no IEND chunk"),
            std::string::npos);
}

TEST(Png, TheCraftedHeaderIsReadable) {
  // The same crafted file at a small size gets past the header: only the pixels are missing.
  std::string m = DecodeError(HeaderOnlyPng(4, 4), "small.png");
  EXPECT_EQ(m.find("at most 8192x8192"), std::string::npos) << m;
}

TEST(ReadFile, MissingFileNamesThePath) {
  TempDir dir;
  std::string path = dir.path() + "/missing.bin";
  try {
    ReadFile(path, 100);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind, Error::Kind::kInput);
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
  }
}

TEST(ReadFile, AFolderIsNotAFile) {
  TempDir dir;
  EXPECT_THROW(ReadFile(dir.path(), 100), Error);
}

TEST(ReadFile, RespectsTheLimit) {
  TempDir dir;
  std::string path = dir.path() + "/ten.bin";
  std::ofstream(path, std::ios::binary) << "0123456789";
  EXPECT_EQ(ReadFile(path, 10), Bytes("0123456789"));
  try {
    ReadFile(path, 9);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("too large"), std::string::npos) << e.what();
  }
}

TEST(WriteFileAtomic, WritesTheBytesAndNoTemporaryFile) {
  TempDir dir;
  std::string path = dir.path() + "/data.bin";
  WriteFileAtomic(path, Bytes("hello"));
  EXPECT_EQ(ReadText(path), "hello");
  EXPECT_EQ(dir.Files(), std::set<std::string>{"data.bin"});
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
}

TEST(WriteFileAtomic, ReplacesTheOldFile) {
  TempDir dir;
  std::string path = dir.path() + "/data.bin";
  std::ofstream(path, std::ios::binary) << "a much longer old content that must go away entirely";
  WriteFileAtomic(path, Bytes("new"));
  EXPECT_EQ(ReadText(path), "new");
  WriteFileAtomic(path, {});
  EXPECT_EQ(ReadText(path), "");
  EXPECT_EQ(dir.Files(), std::set<std::string>{"data.bin"});
}

TEST(WriteFileAtomic, WorksWithARelativePath) {
  TempDir dir;
  char old[4096];
  ASSERT_NE(::getcwd(old, sizeof old), nullptr);
  ASSERT_EQ(::chdir(dir.path().c_str()), 0);
  WriteFileAtomic("plain.bin", Bytes("x"));
  ASSERT_EQ(::chdir(old), 0);
  EXPECT_EQ(ReadText(dir.path() + "/plain.bin"), "x");
  EXPECT_EQ(dir.Files(), std::set<std::string>{"plain.bin"});
}

TEST(WriteFileAtomic, AMissingFolderThrowsAndLeavesNothing) {
  TempDir dir;
  std::string path = dir.path() + "/no/such/folder/data.bin";
  try {
    WriteFileAtomic(path, Bytes("hello"));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
  }
  EXPECT_TRUE(dir.Files().empty());
  EXPECT_THROW(WritePng(dir.path() + "/missing/x.png", Pattern(2, 2)), Error);
  EXPECT_TRUE(dir.Files().empty());
}

TEST(WriteFileAtomic, AFolderInTheWayThrowsAndLeavesItAlone) {
  TempDir dir;
  std::string sub = dir.path() + "/taken";
  ASSERT_EQ(::mkdir(sub.c_str(), 0755), 0);
  EXPECT_THROW(WriteFileAtomic(sub, Bytes("x")), Error);
  EXPECT_EQ(dir.Files(), std::set<std::string>{"taken"}) << "no temporary file left";
  struct stat st {};
  ASSERT_EQ(::stat(sub.c_str(), &st), 0);
  EXPECT_TRUE(S_ISDIR(st.st_mode));
  ::rmdir(sub.c_str());
}

TEST(WriteFileAtomic, ATrailingSlashIsNotAFileName) {
  TempDir dir;
  EXPECT_THROW(WriteFileAtomic(dir.path() + "/", Bytes("x")), Error);
  EXPECT_TRUE(dir.Files().empty());
}

}  // namespace
}  // namespace sandfall::io

namespace sandfall::io {

// libpng's simplified reader stops after the last pixel: a file cut short after it used to
// load. A PNG must run, chunk by chunk, to its IEND.
TEST(Png, AFileWithoutItsIendChunkIsRefused) {
  const std::vector<uint8_t> whole = EncodePng(Pattern(9, 7));
  ASSERT_EQ(std::string(whole.end() - 8, whole.end() - 4), "IEND");
  EXPECT_EQ(DecodePng(whole, "whole.png").width, 9);
  const std::vector<uint8_t> cut(whole.begin(), whole.end() - 12);
  EXPECT_NE(DecodeError(cut, "cut.png").find("cut.png: broken PNG (it has no IEND chunk"),
            std::string::npos);
  // A chunk whose length runs past the end of the file is no way to the IEND either.
  std::vector<uint8_t> lying = whole;
  lying[33] = 0x7f;  // the length of the chunk after IHDR
  EXPECT_NE(DecodeError(lying, "lying.png").find("lying.png:"), std::string::npos);
  // Bytes after the IEND are left alone, as other readers leave them.
  std::vector<uint8_t> trailing = whole;
  trailing.insert(trailing.end(), {'j', 'u', 'n', 'k'});
  EXPECT_EQ(DecodePng(trailing, "trailing.png").height, 7);
}

}  // namespace sandfall::io
