// The ImGui panels: palette, tools, HUD, help, the path prompt and messages.
#pragma once

#include <memory>
#include <string>

#include "game.h"
#include "sandfall/io.h"

namespace sandfall::io {
class GifWriter;
}

namespace sandfall::app {

enum class PathPrompt { kNone, kOpen, kSave };

/// Width of the panel on the left, and height of the HUD line at the bottom, pixels.
inline constexpr int kSidebar = 250;
inline constexpr int kHudHeight = 44;

class Panels {
 public:
  Panels();
  ~Panels();
  /// Builds this frame's panels; (cx, cy) is the cell under the mouse.
  void Draw(Game& g, int cx, int cy, bool& quit);
  void AskPath(PathPrompt kind);
  /// Selects the n-th material of the palette (number keys).
  void SelectNth(Game& g, int n);
  /// Adds a frame to the GIF clip being recorded, and starts or stops it on request.
  void FrameGif(Game& g, const io::Image& pixels);
  void StopGif(Game& g);

  bool show_help = false;
  bool screenshot = false;
  bool toggle_gif = false;

 private:
  void Palette(Game& g);
  void Hud(Game& g, int cx, int cy);
  void Help();
  void Prompt(Game& g);

  PathPrompt prompt_ = PathPrompt::kNone;
  char path_[512] = "world.png";
  char search_[64] = "";
  bool focus_path_ = false;
  std::unique_ptr<io::GifWriter> gif_;
  std::string gif_name_;
  int gif_frame_ = 0;
};

}  // namespace sandfall::app
