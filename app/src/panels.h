// The ImGui panels: tools, hotbar and palette on the left, the HUD under the world, the
// brush's outline over it, help, the open/save/new-world dialogs and messages.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "clip.h"
#include "files.h"
#include "game.h"
#include "sandfall/io.h"
#include "view.h"

struct ImGuiInputTextCallbackData;

namespace sandfall::app {

enum class Dialog { kNone, kOpen, kSave, kNew };

/// Width of the panels on the left, pixels.
inline constexpr int kSidebar = 250;
/// Width of the heat and air views' legend strip, pixels (drawn at up to twice that).
inline constexpr float kLegendWidth = 400;

/// Where the mouse is and what it is dragging, for the brush's outline and the HUD.
struct Cursor {
  float mx = 0, my = 0;    // window pixels
  int cx = 0, cy = 0;      // the cell under it
  bool on_canvas = false;  // over the world's part of the window, not a panel
  bool dragging = false;   // a line or rectangle is being dragged
  Tool drag_tool = Tool::kBrush;
  int start_x = 0, start_y = 0;  // where it began, cells
};

class Panels {
 public:
  /// Panels that show whether `clip` is recording.
  explicit Panels(const GifClip& clip);
  ~Panels();
  /// The part of a window of this size the world is drawn in: right of the panels, above the
  /// HUD.
  Box Canvas(int window_w, int window_h) const;
  /// Builds this frame's panels.
  void Draw(Game& g, View& view, const Cursor& cursor);
  /// The brush's outline at the cursor, or the line or rectangle being dragged.
  void DrawBrush(const Game& g, const View& view, const Cursor& cursor);
  void Ask(Dialog kind, const Game& g);
  /// A dialog is open: the simulation holds still, so a save holds the world as it was asked.
  bool Modal() const { return dialog_ != Dialog::kNone; }
  void FocusSearch() { focus_search_ = true; }
  /// The view's legend (an SDL texture kLegendWidth x render::kLegendRows), shown in the HUD
  /// under the world; nullptr: none.
  void SetLegend(void* texture) { legend_ = texture; }
  /// What the panels show, as "key=value" lines (SANDFALL_HUD_LOG, for the end-to-end tests).
  std::string Log(const Game& g, const View& view, const Cursor& cursor) const;

  /// The window's textures of pictures the panels draw: made from an image, and all freed
  /// (once the frame that may still draw them is done).
  std::function<void*(const io::Image&)> make_texture;
  std::function<void()> free_textures;

  bool show_help = false;
  bool screenshot = false;
  std::string folder = ".";  // where the open dialog lists files and saves go

 private:
  void Tools(Game& g);
  void Palette(Game& g);
  void Hud(Game& g, const View& view, const Cursor& cursor);
  void Help();
  void Dialogs(Game& g);
  void OpenDialog(Game& g);
  void NewDialog(Game& g);
  void Message(Game& g);
  void ListFolder(const Game& g);
  void FileRow(size_t i, bool enter, bool& go);
  /// What picking the i-th file puts in the path field: a name in the folder listed, or the
  /// whole path of one of sandfall's scenes.
  std::string PathOfFile(size_t i) const;
  std::vector<std::string> HudLines(const Game& g, const View& view, const Cursor& c) const;
  bool Choice(const char* label, bool selected, float width);
  static int PathCallback(ImGuiInputTextCallbackData* data);
  void Typed();  // after a text field: whether it has the keyboard, and since when
  /// A path typed in the open dialog: relative to the folder listed.
  std::string InFolder(const std::string& path) const;

  Dialog dialog_ = Dialog::kNone;
  char path_[1024] = "";
  char size_[32] = "";
  char search_[64] = "";
  bool focus_path_ = false, focus_search_ = false;
  std::vector<WorldFile> files_;
  size_t in_folder_ = 0;           // files_ of the folder listed; then sandfall's scenes
  std::vector<void*> thumbnails_;  // a texture of each file's thumbnail, or nullptr
  int file_choice_ = -1;
  std::string listed_;  // the folder files_ came from
  const GifClip& clip_;
  // The last frame's layout, for Canvas() and the log.
  Box window_, tools_, materials_, hud_, message_, help_, rate_slider_, bodies_button_, fan_slider_,
      legend_box_;
  void* legend_ = nullptr;
  float hud_reserve_ = 84, tools_scroll_ = 0, help_content_ = 0;
  bool clipped_ = false;  // a label did not fit its button
  bool typing_ = false;   // a text field has the keyboard
  int focused_ = 0;       // times a text field took the keyboard (for the log)
  int field_serial_ = 0;  // the dialog's fields' ID: new for each dialog
  std::string message_last_;
  int message_frames_ = 0;  // frames the message has been shown
  std::string message_shown_;
};

}  // namespace sandfall::app
