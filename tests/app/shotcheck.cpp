// shotcheck: finds where a colour lies in a screenshot, for the end-to-end test.
// Usage: shotcheck IMAGE.png RRGGBB TOLERANCE [LEFT TOP RIGHT BOTTOM]  ->  prints
// "count x0 y0 x1 y1" of the pixels within TOLERANCE (per channel) of the colour, in the
// region if one is given.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "sandfall/io.h"

int main(int argc, char** argv) {
  if (argc != 4 && argc != 8) {
    std::fprintf(stderr, "usage: shotcheck IMAGE.png RRGGBB TOLERANCE [LEFT TOP RIGHT BOTTOM]\n");
    return 2;
  }
  try {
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
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shotcheck: %s\n", e.what());
    return 1;
  }
}
