// Where the world is drawn in the window: the canvas beside the panels, the zoom (fitted to the
// canvas unless the player zoomed), the pan, and window pixels to cells. No SDL.
#pragma once

namespace sandfall::app {

/// A rectangle in window pixels.
struct Box {
  float x = 0, y = 0, w = 0, h = 0;
  float Right() const { return x + w; }
  float Bottom() const { return y + h; }
  bool Contains(float px, float py) const { return px >= x && py >= y && px < x + w && py < y + h; }
};

/// The scale at which a world of `world_w` x `world_h` cells fits `avail` as large as it can:
/// the largest whole number of pixels a cell that fits (every cell a sharp square of one size),
/// and, for a world larger than the space, the fraction of a pixel that shows all of it.
float FitScale(float avail_w, float avail_h, int world_w, int world_h);

/// What the world is drawn as: as it looks, or one of the views of its heat, air or charge.
enum class Look { kMaterials, kHeat, kAir, kElectric };
/// The view's name for the HUD and messages ("heat view"; "" for the materials).
const char* LookName(Look l);

struct View {
  float scale = 1.0f;  // window pixels a cell
  bool fit = true;     // the scale follows the canvas (on opening and resizing) until zoomed
  float pan_x = 0, pan_y = 0;    // window pixels the world is moved from the centre of the canvas
  Look look = Look::kMaterials;  // what the world is drawn as (h, v, e)
  /// A view's key: that view, or back to the materials if it is the one shown.
  void Toggle(Look l) { look = look == l ? Look::kMaterials : l; }
  Box canvas;  // where the world may be drawn
  Box world;   // where it is drawn (may reach past the canvas when zoomed in)

  /// Places the world in `canvas`: fitted when `fit`, centred, then panned.
  void Layout(const Box& canvas_box, int world_w, int world_h);
  /// One zoom level in or out about the canvas's centre; the level below 1:1 goes down to a
  /// sixteenth of a pixel a cell (or the fit, if that is smaller).
  void ZoomIn();
  void ZoomOut();
  /// Zooms by `levels` (positive: in) keeping the point under the window position (mx, my).
  void ZoomAt(int levels, float mx, float my);
  /// Back to fitting the canvas, centred (key 0).
  void FitToCanvas();
  /// The cell under a window position (may be outside the world).
  void CellAt(float mx, float my, int& x, int& y) const;
  /// The scale that fits the canvas, as of the last layout.
  float Fitted() const { return fitted_; }
  /// The window position of a cell's top-left corner.
  float ScreenX(float cell_x) const { return world.x + cell_x * scale; }
  float ScreenY(float cell_y) const { return world.y + cell_y * scale; }

 private:
  float fitted_ = 1.0f;  // the fit scale of the last layout
  int world_w_ = 1, world_h_ = 1;
};

}  // namespace sandfall::app
