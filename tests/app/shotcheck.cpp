// shotcheck: what the end-to-end tests measure in the window's output.
//   shotcheck IMAGE.png RRGGBB TOLERANCE [LEFT TOP RIGHT BOTTOM]  ->  "count x0 y0 x1 y1" of the
//     pixels within TOLERANCE (per channel) of the colour, in the region if one is given.
//   shotcheck --gif CLIP.gif  ->  "frames hundredths": the clip's frames and how long it plays.
//   shotcheck --rms SOUND.raw SECONDS [RATE]  ->  "rms peak samples" of the last SECONDS of a
//     file of mono 32-bit float samples (SDL's disk audio driver), at RATE (48000) a second.
#include <gif_lib.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "sandfall/io.h"

namespace {

int Colour(int argc, char** argv) {
  const sandfall::io::Image img = sandfall::io::ReadPng(argv[1]);
  const unsigned long rgb = std::strtoul(argv[2], nullptr, 16);
  const int want[3] = {static_cast<int>(rgb >> 16) & 255, static_cast<int>(rgb >> 8) & 255,
                       static_cast<int>(rgb) & 255};
  const int tol = std::atoi(argv[3]);
  long count = 0;
  int x0 = img.width, y0 = img.height, x1 = -1, y1 = -1;
  int left = 0, top = 0, right = img.width - 1, bottom = img.height - 1;
  if (argc == 8)
    left = std::atoi(argv[4]), top = std::atoi(argv[5]), right = std::atoi(argv[6]),
    bottom = std::atoi(argv[7]);
  for (int y = std::max(top, 0); y <= std::min(bottom, img.height - 1); ++y)
    for (int x = std::max(left, 0); x <= std::min(right, img.width - 1); ++x) {
      const uint8_t* p = &img.rgba[(static_cast<size_t>(y) * img.width + x) * 4];
      if (std::abs(p[0] - want[0]) > tol || std::abs(p[1] - want[1]) > tol ||
          std::abs(p[2] - want[2]) > tol)
        continue;
      ++count;
      x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
    }
  std::printf("%ld %d %d %d %d\n", count, x0, y0, x1, y1);
  return 0;
}

int Gif(const char* path) {
  int error = 0;
  GifFileType* gif = DGifOpenFileName(path, &error);
  if (!gif || DGifSlurp(gif) != GIF_OK) {
    std::fprintf(stderr, "shotcheck: %s: %s\n", path, GifErrorString(gif ? gif->Error : error));
    if (gif) DGifCloseFile(gif, &error);
    return 1;
  }
  long total = 0;
  for (int i = 0; i < gif->ImageCount; ++i) {
    GraphicsControlBlock gcb;
    if (DGifSavedExtensionToGCB(gif, i, &gcb) == GIF_OK) total += gcb.DelayTime;
  }
  std::printf("%d %ld\n", gif->ImageCount, total);
  DGifCloseFile(gif, &error);
  return 0;
}

int Rms(const char* path, double seconds, int rate) {
  FILE* f = std::fopen(path, "rb");
  if (!f) {
    std::fprintf(stderr, "shotcheck: %s: %s\n", path, std::strerror(errno));
    return 1;
  }
  std::vector<float> samples;
  float buf[4096];
  for (size_t n; (n = std::fread(buf, sizeof(float), 4096, f)) > 0;)
    samples.insert(samples.end(), buf, buf + n);
  std::fclose(f);
  const size_t want = static_cast<size_t>(seconds * rate);
  const size_t from = samples.size() > want ? samples.size() - want : 0;
  double sum = 0, peak = 0;
  for (size_t i = from; i < samples.size(); ++i) {
    sum += static_cast<double>(samples[i]) * samples[i];
    peak = std::max(peak, std::fabs(static_cast<double>(samples[i])));
  }
  const size_t n = samples.size() - from;
  std::printf("%.6f %.6f %zu\n", n ? std::sqrt(sum / static_cast<double>(n)) : 0.0, peak, n);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc == 3 && std::string(argv[1]) == "--gif") return Gif(argv[2]);
    if ((argc == 4 || argc == 5) && std::string(argv[1]) == "--rms")
      return Rms(argv[2], std::atof(argv[3]), argc == 5 ? std::atoi(argv[4]) : 48000);
    if (argc == 4 || argc == 8) return Colour(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shotcheck: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr,
               "usage: shotcheck IMAGE.png RRGGBB TOLERANCE [LEFT TOP RIGHT BOTTOM]\n"
               "       shotcheck --gif CLIP.gif\n"
               "       shotcheck --rms SOUND.raw SECONDS [RATE]\n");
  return 2;
}
