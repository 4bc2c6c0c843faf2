// GifWriter: giflib, a fixed colour-cube palette, and a temporary file renamed at the end. The
// bytes go through a buffer of ours, so that the file's size is known to the byte.
#include "sandfall/gif.h"

#include <gif_lib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "temp_file.h"

namespace sandfall::io {
namespace {

// 6 levels of red, 7 of green, 6 of blue: 252 colours, nearest by a table of 32^3 entries.
constexpr int kR = 6, kG = 7, kB = 6;

int Level(int v, int levels) {
  return (v * (levels - 1) + 127) / 255;
}

/// The most bytes one frame can take: LZW codes are at most 12 bits and each stands for at
/// least one pixel (1.5 bytes a pixel, with a clear code every few thousand codes and a length
/// byte every 255 bytes), and the frame's own blocks.
uint64_t WorstFrameBytes(int width, int height) {
  return 2 * static_cast<uint64_t>(width) * static_cast<uint64_t>(height) + 64;
}

}  // namespace

struct GifWriter::State {
  std::string path;
  int width, height, delay;
  double shown = 0;  // seconds the frames so far should last
  long written = 0;  // hundredths their delays add up to
  uint64_t max_bytes;
  std::unique_ptr<detail::TempFile> file;
  GifFileType* gif = nullptr;
  ColorMapObject* palette = nullptr;
  std::array<uint8_t, 32 * 32 * 32> nearest{};
  std::vector<GifByteType> row;
  std::vector<uint8_t> buffer;  // bytes giflib gave us, not yet in the file
  std::string error;            // what went wrong inside giflib's call to Output

  ~State() {
    int error_code = 0;
    // An unfinished clip: giflib writes its trailer through Output (which cannot throw), and
    // the temporary goes with `file`.
    if (gif) EGifCloseFile(gif, &error_code);
    if (palette) GifFreeMapObject(palette);
  }
  [[noreturn]] void Fail(const std::string& what) {
    throw Error(Error::Kind::kSystem, path + ": " + what);
  }
  uint64_t Bytes() const { return file->Size() + buffer.size(); }
  void Flush() {
    file->Write(buffer);
    buffer.clear();
  }
  /// giflib's writer: C code calls it, so it must not throw.
  static int Output(GifFileType* gif, const GifByteType* bytes, int n) {
    State& s = *static_cast<State*>(gif->UserData);
    try {
      s.buffer.insert(s.buffer.end(), bytes, bytes + n);
      if (s.buffer.size() >= (1u << 16)) s.Flush();
      return n;
    } catch (const std::exception& e) {
      if (s.error.empty()) s.error = e.what();
      return 0;
    }
  }
  /// Turns a failed giflib call into an error, with the write's own reason if it had one.
  void Check(int result, const char* what) {
    if (result != GIF_ERROR) return;
    if (!error.empty()) throw Error(Error::Kind::kSystem, error);
    Fail(what);
  }
};

GifWriter::GifWriter(const std::string& path, int width, int height, int delay, uint64_t max_bytes)
    : s_(std::make_unique<State>()) {
  State& s = *s_;
  s.path = path, s.width = width, s.height = height, s.delay = delay, s.max_bytes = max_bytes;
  s.file = std::make_unique<detail::TempFile>(path);
  int error = 0;
  s.gif = EGifOpen(&s, &State::Output, &error);
  if (!s.gif) s.Fail(std::string("cannot start the GIF: ") + GifErrorString(error));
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
  s.Check(EGifPutScreenDesc(s.gif, width, height, 8, 0, s.palette), "cannot write the GIF header");
  // Loop forever (the NETSCAPE2.0 extension).
  const unsigned char loop[3] = {1, 0, 0};
  s.Check(EGifPutExtensionLeader(s.gif, APPLICATION_EXT_FUNC_CODE), "cannot write the GIF header");
  s.Check(EGifPutExtensionBlock(s.gif, 11, "NETSCAPE2.0"), "cannot write the GIF header");
  s.Check(EGifPutExtensionBlock(s.gif, 3, loop), "cannot write the GIF header");
  s.Check(EGifPutExtensionTrailer(s.gif), "cannot write the GIF header");
  s.row.resize(static_cast<size_t>(width));
}

GifWriter::~GifWriter() = default;

bool GifWriter::Add(const Image& frame) {
  return Add(frame, s_->delay / 100.0);
}

bool GifWriter::Add(const Image& frame, double seconds) {
  State& s = *s_;
  if (!s.gif) s.Fail("the GIF is finished");
  if (frame.width != s.width || frame.height != s.height) s.Fail("a frame of the wrong size");
  // Room for the frame at its largest and for the trailer, or the clip is full.
  if (full_ || s.Bytes() + WorstFrameBytes(s.width, s.height) + 1 > s.max_bytes) {
    full_ = true;
    return false;
  }
  s.shown += std::max(seconds, 0.0);
  const long due = std::lround(s.shown * 100) - s.written;
  const int delay = static_cast<int>(std::clamp(due, 2L, 65535L));
  s.written += delay;
  GraphicsControlBlock gcb{};
  gcb.DelayTime = delay;
  gcb.TransparentColor = NO_TRANSPARENT_COLOR;
  GifByteType ext[4];
  const size_t n = EGifGCBToExtension(&gcb, ext);
  s.Check(EGifPutExtension(s.gif, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(n), ext),
          "write failed");
  s.Check(EGifPutImageDesc(s.gif, 0, 0, s.width, s.height, false, nullptr), "write failed");
  for (int y = 0; y < s.height; ++y) {
    const uint8_t* p = &frame.rgba[static_cast<size_t>(y) * s.width * 4];
    for (int x = 0; x < s.width; ++x, p += 4)
      s.row[static_cast<size_t>(x)] =
          s.nearest[static_cast<size_t>(((p[0] >> 3) << 10) | ((p[1] >> 3) << 5) | (p[2] >> 3))];
    s.Check(EGifPutLine(s.gif, s.row.data(), s.width), "write failed");
  }
  ++frames_;
  return true;
}

void GifWriter::Finish() {
  State& s = *s_;
  if (!s.gif) return;
  int error = 0;
  const int closed = EGifCloseFile(s.gif, &error);
  s.gif = nullptr;
  if (closed == GIF_ERROR) {
    if (!s.error.empty()) throw Error(Error::Kind::kSystem, s.error);
    s.Fail(std::string("cannot finish the GIF: ") + GifErrorString(error));
  }
  s.Flush();
  s.file->Commit();
}

}  // namespace sandfall::io
