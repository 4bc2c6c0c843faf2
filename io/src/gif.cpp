// GifWriter: giflib, a fixed colour-cube palette, and a temporary file renamed at the end.
#include "sandfall/gif.h"

#include <fcntl.h>
#include <gif_lib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

namespace sandfall::io {
namespace {

// 6 levels of red, 7 of green, 6 of blue: 252 colours, nearest by a table of 32^3 entries.
constexpr int kR = 6, kG = 7, kB = 6;

int Level(int v, int levels) {
  return (v * (levels - 1) + 127) / 255;
}

}  // namespace

struct GifWriter::State {
  std::string path, tmp;
  int width, height, delay;
  double shown = 0;  // seconds the frames so far should last
  long written = 0;  // hundredths their delays add up to
  int fd = -1;
  GifFileType* gif = nullptr;
  ColorMapObject* palette = nullptr;
  std::array<uint8_t, 32 * 32 * 32> nearest{};
  std::vector<GifByteType> row;

  [[noreturn]] void Fail(const std::string& what) {
    throw Error(Error::Kind::kSystem, path + ": " + what);
  }
};

GifWriter::GifWriter(const std::string& path, int width, int height, int delay)
    : s_(std::make_unique<State>()) {
  State& s = *s_;
  s.path = path, s.width = width, s.height = height, s.delay = delay;
  const size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  std::string templ = (slash == std::string::npos ? "./." : dir + ".") + base + ".tmp.XXXXXX";
  std::vector<char> buf(templ.begin(), templ.end());
  buf.push_back('\0');
  s.fd = ::mkstemp(buf.data());
  if (s.fd < 0) s.Fail(std::string("cannot write: ") + std::strerror(errno));
  s.tmp = buf.data();
  int error = 0;
  s.gif = EGifOpenFileHandle(s.fd, &error);
  if (!s.gif) {
    ::close(s.fd);
    ::unlink(s.tmp.c_str());
    s.Fail(std::string("cannot start the GIF: ") + GifErrorString(error));
  }
  s.palette = GifMakeMapObject(256, nullptr);
  for (int r = 0; r < kR; ++r)
    for (int g = 0; g < kG; ++g)
      for (int b = 0; b < kB; ++b) {
        GifColorType& c = s.palette->Colors[(r * kG + g) * kB + b];
        c.Red = static_cast<GifByteType>(r * 255 / (kR - 1));
        c.Green = static_cast<GifByteType>(g * 255 / (kG - 1));
        c.Blue = static_cast<GifByteType>(b * 255 / (kB - 1));
      }
  for (int i = 0; i < 32 * 32 * 32; ++i) {
    const int r = (i >> 10) * 255 / 31, g = ((i >> 5) & 31) * 255 / 31, b = (i & 31) * 255 / 31;
    s.nearest[static_cast<size_t>(i)] =
        static_cast<uint8_t>((Level(r, kR) * kG + Level(g, kG)) * kB + Level(b, kB));
  }
  EGifSetGifVersion(s.gif, true);
  if (EGifPutScreenDesc(s.gif, width, height, 8, 0, s.palette) == GIF_ERROR)
    s.Fail("cannot write the GIF header");
  // Loop forever (the NETSCAPE2.0 extension).
  const unsigned char loop[3] = {1, 0, 0};
  if (EGifPutExtensionLeader(s.gif, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
      EGifPutExtensionBlock(s.gif, 11, "NETSCAPE2.0") == GIF_ERROR ||
      EGifPutExtensionBlock(s.gif, 3, loop) == GIF_ERROR ||
      EGifPutExtensionTrailer(s.gif) == GIF_ERROR)
    s.Fail("cannot write the GIF header");
  s.row.resize(static_cast<size_t>(width));
}

GifWriter::~GifWriter() {
  if (!s_) return;
  if (s_->gif) {
    int error = 0;
    EGifCloseFile(s_->gif, &error);  // closes the file handle too
    ::unlink(s_->tmp.c_str());
  }
  if (s_->palette) GifFreeMapObject(s_->palette);
}

void GifWriter::Add(const Image& frame) {
  Add(frame, s_->delay / 100.0);
}

void GifWriter::Add(const Image& frame, double seconds) {
  State& s = *s_;
  if (!s.gif) s.Fail("the GIF is finished");
  if (frame.width != s.width || frame.height != s.height) s.Fail("a frame of the wrong size");
  s.shown += std::max(seconds, 0.0);
  const long due = std::lround(s.shown * 100) - s.written;
  const int delay = static_cast<int>(std::clamp(due, 2L, 65535L));
  s.written += delay;
  GraphicsControlBlock gcb{};
  gcb.DelayTime = delay;
  gcb.TransparentColor = NO_TRANSPARENT_COLOR;
  GifByteType ext[4];
  const size_t n = EGifGCBToExtension(&gcb, ext);
  if (EGifPutExtension(s.gif, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(n), ext) == GIF_ERROR ||
      EGifPutImageDesc(s.gif, 0, 0, s.width, s.height, false, nullptr) == GIF_ERROR)
    s.Fail("write failed");
  for (int y = 0; y < s.height; ++y) {
    const uint8_t* p = &frame.rgba[static_cast<size_t>(y) * s.width * 4];
    for (int x = 0; x < s.width; ++x, p += 4)
      s.row[static_cast<size_t>(x)] =
          s.nearest[static_cast<size_t>(((p[0] >> 3) << 10) | ((p[1] >> 3) << 5) | (p[2] >> 3))];
    if (EGifPutLine(s.gif, s.row.data(), s.width) == GIF_ERROR) s.Fail("write failed");
  }
  ++frames_;
}

void GifWriter::Finish() {
  State& s = *s_;
  if (!s.gif) return;
  ::fsync(s.fd);
  int error = 0;
  const int closed = EGifCloseFile(s.gif, &error);
  s.gif = nullptr;
  if (closed == GIF_ERROR) {
    ::unlink(s.tmp.c_str());
    s.Fail(std::string("cannot finish the GIF: ") + GifErrorString(error));
  }
  if (::rename(s.tmp.c_str(), s.path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(s.tmp.c_str());
    s.Fail("cannot replace: " + why);
  }
  ::chmod(s.path.c_str(), 0644);
}

}  // namespace sandfall::io
