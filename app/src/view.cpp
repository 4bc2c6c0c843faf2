// View: the fit, the zoom levels and the mapping between window pixels and cells.
#include "view.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <vector>

namespace sandfall::app {
namespace {

// Zoom levels, window pixels a cell: the steps of + and -, besides the fit itself.
// From 1:1 up they are whole numbers of pixels a cell, as the fit is, so every cell is a sharp
// square of one size.
constexpr float kLevels[] = {1.0f / 16, 1.0f / 12, 1.0f / 8, 1.0f / 6, 1.0f / 4, 1.0f / 3,
                             1.0f / 2,  2.0f / 3,  1,        2,        3,        4,
                             6,         8,         12,       16,       24,       32};

}  // namespace

const char* LookName(Look l) {
  switch (l) {
    case Look::kHeat:
      return "heat view";
    case Look::kAir:
      return "air view";
    case Look::kElectric:
      return "electric view";
    case Look::kMaterials:
      break;
  }
  return "";
}

float FitScale(float avail_w, float avail_h, int world_w, int world_h) {
  if (world_w <= 0 || world_h <= 0 || avail_w <= 1 || avail_h <= 1) return 1.0f;
  const float fit =
      std::min(avail_w / static_cast<float>(world_w), avail_h / static_cast<float>(world_h));
  return fit < 1.0f ? fit : std::floor(fit);
}

void View::Layout(const Box& c, int world_w, int world_h) {
  canvas = c;
  world_w_ = std::max(world_w, 1), world_h_ = std::max(world_h, 1);
  // A little margin, so the world's edge is seen as an edge.
  fitted_ = FitScale(c.w - 8, c.h - 8, world_w_, world_h_);
  if (fit) scale = fitted_, pan_x = pan_y = 0;
  world.w = static_cast<float>(world_w_) * scale;
  world.h = static_cast<float>(world_h_) * scale;
  world.x = std::round(c.x + (c.w - world.w) / 2 + pan_x);
  world.y = std::round(c.y + (c.h - world.h) / 2 + pan_y);
}

void View::ZoomAt(int levels, float mx, float my) {
  if (levels == 0) return;
  // The steps are the levels and the fit itself, so that - from above the fit stops at it.
  std::vector<float> steps(std::begin(kLevels), std::end(kLevels));
  steps.push_back(fitted_);
  std::sort(steps.begin(), steps.end());
  const float lowest = std::min(kLevels[0], fitted_);
  float next = scale;
  for (int i = 0; i < std::abs(levels); ++i) {
    if (levels > 0) {
      auto up = std::upper_bound(steps.begin(), steps.end(), next * 1.001f);
      if (up != steps.end()) next = *up;
    } else {
      auto below = std::lower_bound(steps.begin(), steps.end(), next / 1.001f);
      if (below != steps.begin()) next = *(below - 1);
    }
  }
  next = std::max(next, lowest);
  if (next == scale) return;
  // Keep the point under (mx, my) where it is: the world's offset from it scales with the zoom.
  const float k = next / scale;
  const float wx = world.x + world.w / 2, wy = world.y + world.h / 2;  // the world's centre
  pan_x = mx + (wx - mx) * k - (canvas.x + canvas.w / 2);
  pan_y = my + (wy - my) * k - (canvas.y + canvas.h / 2);
  scale = next;
  fit = false;
  Layout(canvas, world_w_, world_h_);
}

void View::ZoomIn() {
  ZoomAt(1, canvas.x + canvas.w / 2, canvas.y + canvas.h / 2);
}

void View::ZoomOut() {
  ZoomAt(-1, canvas.x + canvas.w / 2, canvas.y + canvas.h / 2);
}

void View::FitToCanvas() {
  fit = true;
  Layout(canvas, world_w_, world_h_);
}

void View::CellAt(float mx, float my, int& x, int& y) const {
  x = static_cast<int>(std::floor((mx - world.x) / scale));
  y = static_cast<int>(std::floor((my - world.y) / scale));
}

}  // namespace sandfall::app
