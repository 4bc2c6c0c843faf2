// The window: SDL2 with its accelerated renderer, Dear ImGui panels, the sound, and the frame
// loop (App: PollEvents, Advance, Draw, Present).
//
// [SECTION] Window and settings
// [SECTION] Input
// [SECTION] Handles
// [SECTION] The app
// [SECTION] Events
// [SECTION] Steps
// [SECTION] Drawing
// [SECTION] Play
#include <SDL.h>
#include <limits.h>
#include <stdlib.h>

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "clip.h"
#include "files.h"
#include "game.h"
#include "imgui.h"
#include "imgui_impl_sdl.h"
#include "imgui_impl_sdlrenderer.h"
#include "listen.h"
#include "panels.h"
#include "sandfall/io.h"
#include "sandfall/render.h"
#include "settings.h"
#include "sound.h"
#include "view.h"

namespace sandfall::app {
namespace {

//-----------------------------------------------------------------------------
// [SECTION] Window and settings
//-----------------------------------------------------------------------------

/// Room the HUD takes under the world, pixels (until the first frame measures it).
constexpr int kHudGuess = 84;

/// The window's first size: the player's last one, or the world at a whole scale beside the
/// panels; never larger than the part of the screen windows may use.
void FirstWindowSize(const Settings& s, int world_w, int world_h, int& w, int& h) {
  SDL_Rect usable{0, 0, 1280, 800};
  if (SDL_GetDisplayUsableBounds(0, &usable) != 0) SDL_GetDisplayBounds(0, &usable);
  if (s.window_w > 0) {
    w = s.window_w, h = s.window_h;
  } else {
    float scale = FitScale(static_cast<float>(usable.w - kSidebar - 40),
                           static_cast<float>(usable.h - kHudGuess - 60), world_w, world_h);
    if (scale > 1) scale = std::min(std::floor(scale), 4.0f);
    w = std::max(kSidebar + static_cast<int>(std::ceil(world_w * scale)) + 40, 960);
    h = std::max(static_cast<int>(std::ceil(world_h * scale)) + kHudGuess + 40, 720);
  }
  w = std::clamp(w, std::min(640, usable.w), usable.w);
  h = std::clamp(h, std::min(480, usable.h), usable.h);
}

/// Keeps the window and its frame on the screen (a window manager adds borders to the size
/// asked for).
void KeepOnScreen(SDL_Window* window) {
  const int display = std::max(0, SDL_GetWindowDisplayIndex(window));
  SDL_Rect usable;
  if (SDL_GetDisplayUsableBounds(display, &usable) != 0) return;
  int top = 0, left = 0, bottom = 0, right = 0;
  SDL_GetWindowBordersSize(window, &top, &left, &bottom, &right);
  int w, h;
  SDL_GetWindowSize(window, &w, &h);
  const int fit_w = std::min(w, usable.w - left - right),
            fit_h = std::min(h, usable.h - top - bottom);
  if (fit_w != w || fit_h != h) {
    SDL_SetWindowSize(window, std::max(fit_w, 320), std::max(fit_h, 240));
    SDL_SetWindowPosition(window, SDL_WINDOWPOS_CENTERED_DISPLAY(display),
                          SDL_WINDOWPOS_CENTERED_DISPLAY(display));
  }
}

std::string TimestampedName(const char* prefix, const char* ext) {
  char buf[64];
  const std::time_t t = std::time(nullptr);
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", std::localtime(&t));
  return std::string(prefix) + buf + ext;
}

std::string Absolute(const std::string& path) {
  char buf[PATH_MAX];
  return ::realpath(path.c_str(), buf) ? std::string(buf) : path;
}

/// Writes `text` to `path` through a temporary file, so a reader never sees half of it.
void WriteLog(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  if (FILE* f = std::fopen(tmp.c_str(), "w")) {
    std::fwrite(text.data(), 1, text.size(), f);
    if (std::fclose(f) == 0) std::rename(tmp.c_str(), path.c_str());
  }
}

//-----------------------------------------------------------------------------
// [SECTION] Input
//-----------------------------------------------------------------------------

/// The middle button's pan of the view (the game has the drag of the other buttons).
struct Pan {
  bool on = false;
  int mx = 0, my = 0;
};

/// A key as the keymap names it (sandfall/keymap.h): the character a printable key types
/// unshifted, or "space", "tab", "escape", "f1".."f12"; the keypad's +, - and 0 as the others.
std::string KeyName(SDL_Keycode sym) {
  switch (sym) {
    case SDLK_SPACE:
      return "space";
    case SDLK_TAB:
      return "tab";
    case SDLK_ESCAPE:
      return "escape";
    case SDLK_KP_PLUS:
      return "+";
    case SDLK_KP_MINUS:
      return "-";
    case SDLK_KP_0:
      return "0";
    default:
      break;
  }
  if (sym >= SDLK_F1 && sym <= SDLK_F12) return "f" + std::to_string(sym - SDLK_F1 + 1);
  if (sym > ' ' && sym < 127) return std::string(1, static_cast<char>(sym));
  return "";
}

/// A view's key: that view, or back to the materials if it is the one shown, and what it shows.
void ToggleLook(Game& g, View& v, Look look) {
  v.Toggle(look);
  if (v.look == Look::kMaterials) return g.Say("materials view");
  switch (look) {
    case Look::kElectric:
      return g.Say(
          "electric view: pulses yellow, cells resting after one blue, what conducts at "
          "half its colour");
    case Look::kAir:
      return g.Say(
          "air view: pressure red above the open air's, blue below (full at 20 air "
          "units); the wind as white lines",
          8.0);
    case Look::kHeat:
      return g.Say("heat view: " + render::HeatLegendText(), 8.0);
    case Look::kMaterials:
      break;
  }
}

/// The keys: the game does its own (the keymap's tools, time, undo, hotbar, ...), and the
/// window what is left: views, zoom, files, help.
void HandleKey(Game& g, View& v, Panels& panels, GifClip& clip, const SDL_KeyboardEvent& k,
               bool& quit) {
  const bool ctrl = (k.keysym.mod & KMOD_CTRL) != 0;
  const bool shift = (k.keysym.mod & KMOD_SHIFT) != 0;
  const std::string name = k.keysym.sym == SDLK_QUESTION ? "?" : KeyName(k.keysym.sym);
  const std::string a = g.Key(name, ctrl, shift);
  if (a == "save") panels.Ask(Dialog::kSave, g);
  if (a == "open") panels.Ask(Dialog::kOpen, g);
  if (a == "new") panels.Ask(Dialog::kNew, g);
  if (a == "share") g.Share(panels.folder);
  if (a == "quit") quit = true;
  if (a == "heat") ToggleLook(g, v, Look::kHeat);
  if (a == "air") ToggleLook(g, v, Look::kAir);
  if (a == "electric") ToggleLook(g, v, Look::kElectric);
  if (a == "help") panels.show_help = !panels.show_help;
  if (a == "search") panels.FocusSearch();
  if (a == "screenshot") panels.screenshot = true;
  if (a == "clip") clip.toggle = true;
  if (a == "reload") g.ReloadMaterials();
  if (a == "zoom-in") v.ZoomIn();
  if (a == "zoom-out") v.ZoomOut();
  if (a == "fit") v.FitToCanvas();
  // The dialogs and the paint-over list close themselves on Esc; the keys window here.
  if (k.keysym.sym == SDLK_ESCAPE) panels.show_help = false;
}

//-----------------------------------------------------------------------------
// [SECTION] Handles
//-----------------------------------------------------------------------------

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point t) {
  return std::chrono::duration<double>(t.time_since_epoch()).count();
}

const char* const kNoDisplay =
    "no display to open a window on (is DISPLAY set?); `sandfall run` works without one";

/// SDL's video, from the first window to the last call into SDL.
class SdlVideo {
 public:
  SdlVideo() {
    if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY") &&
        !std::getenv("SDL_VIDEODRIVER"))
      throw std::runtime_error(kNoDisplay);
    if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_TIMER) != 0)
      throw std::runtime_error(std::string("cannot open a window: ") + SDL_GetError());
    // Without a display SDL may fall back to a driver that shows nothing; a player would see a
    // program that hangs. Only use one of those if asked to (SDL_VIDEODRIVER).
    const std::string driver = SDL_GetCurrentVideoDriver() ? SDL_GetCurrentVideoDriver() : "";
    if ((driver == "offscreen" || driver == "dummy" || driver == "evdev") &&
        !SDL_getenv("SDL_VIDEODRIVER")) {
      SDL_Quit();
      throw std::runtime_error(kNoDisplay);
    }
  }
  ~SdlVideo() { SDL_Quit(); }
  SdlVideo(const SdlVideo&) = delete;
  SdlVideo& operator=(const SdlVideo&) = delete;
};

struct SdlFree {
  void operator()(SDL_Window* w) const { SDL_DestroyWindow(w); }
  void operator()(SDL_Renderer* r) const { SDL_DestroyRenderer(r); }
  void operator()(SDL_Texture* t) const { SDL_DestroyTexture(t); }
};
using WindowHandle = std::unique_ptr<SDL_Window, SdlFree>;
using RendererHandle = std::unique_ptr<SDL_Renderer, SdlFree>;
using TextureHandle = std::unique_ptr<SDL_Texture, SdlFree>;

/// A texture the world's pixels are uploaded to at each frame.
TextureHandle WorldTexture(SDL_Renderer* renderer, const World& world) {
  return TextureHandle(SDL_CreateTexture(renderer, SDL_PIXELFORMAT_RGBA32,
                                         SDL_TEXTUREACCESS_STREAMING, world.Width(),
                                         world.Height()));
}

/// The game's window, at its first size (FirstWindowSize), kept on the screen.
WindowHandle OpenWindow(const Settings& settings, const World& world) {
  SDL_SetHint(SDL_HINT_RENDER_SCALE_QUALITY, "0");  // nearest: sharp cells
  int ww, wh;
  FirstWindowSize(settings, world.Width(), world.Height(), ww, wh);
  WindowHandle window(SDL_CreateWindow("sandfall", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED,
                                       ww, wh, SDL_WINDOW_RESIZABLE));
  if (!window) throw std::runtime_error(std::string("cannot open a window: ") + SDL_GetError());
  SDL_Rect usable{0, 0, 640, 480};
  SDL_GetDisplayUsableBounds(0, &usable);
  SDL_SetWindowMinimumSize(window.get(), std::min(640, usable.w), std::min(480, usable.h));
  KeepOnScreen(window.get());
  return window;
}

/// The window's renderer: accelerated, in step with the display, if there is one.
RendererHandle OpenRenderer(SDL_Window* window) {
  RendererHandle renderer(
      SDL_CreateRenderer(window, -1, SDL_RENDERER_ACCELERATED | SDL_RENDERER_PRESENTVSYNC));
  if (!renderer) renderer.reset(SDL_CreateRenderer(window, -1, SDL_RENDERER_SOFTWARE));
  if (!renderer)
    throw std::runtime_error(std::string("cannot draw in the window: ") + SDL_GetError());
  return renderer;
}

/// Dear ImGui's context with its SDL and SDL_Renderer backends, for one window.
class ImGuiHandle {
 public:
  ImGuiHandle(SDL_Window* window, SDL_Renderer* renderer) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the player's files
    ImGui::StyleColorsDark();
    ImGui_ImplSDL2_InitForSDLRenderer(window);
    ImGui_ImplSDLRenderer_Init(renderer);
  }
  ~ImGuiHandle() {
    ImGui_ImplSDLRenderer_Shutdown();
    ImGui_ImplSDL2_Shutdown();
    ImGui::DestroyContext();
  }
  ImGuiHandle(const ImGuiHandle&) = delete;
  ImGuiHandle& operator=(const ImGuiHandle&) = delete;
};

/// The player's settings (with `options.settings`), given to the game before any window opens;
/// a line that cannot be read is said on stderr and left as it was.
Settings LoadPlayerSettings(const std::string& path, const PlayOptions& options, Game& game) {
  Settings settings;
  if (path.empty()) return settings;
  std::vector<std::string> warnings;
  settings = LoadSettings(path, &warnings);
  for (const std::string& w : warnings)
    std::fprintf(stderr, "sandfall: %s (left as it was)\n", w.c_str());
  game.brush.radius = settings.brush_radius;
  game.brush.square = settings.brush_square;
  game.density = settings.density;
  if (options.rate < 0) game.rate = settings.rate;
  if (!options.mute) game.muted = !settings.sound;
  if (!settings.hotbar.empty()) {
    game.SetHotbar(settings.hotbar);
    game.material = game.hotbar[0];
  }
  return settings;
}

//-----------------------------------------------------------------------------
// [SECTION] The app
//-----------------------------------------------------------------------------

/// The game in its window: the handles of SDL, the window, its renderer, ImGui and the sound,
/// freed in that order's reverse however the game ends, and a frame loop of four parts.
class App {
 public:
  App(const PlayOptions& options, Game& game);
  /// Saves the recording and the settings if Finish has not: an exception out of Run loses
  /// neither.
  ~App();
  App(const App&) = delete;
  App& operator=(const App&) = delete;

  /// Runs frames until the player closes the window (or the replay or --measure ends it).
  void Run();
  /// Saves the recording, the GIF clip and the settings, once; returns the exit code (1 if the
  /// recording could not be saved).
  int Finish();

 private:
  void PollEvents();
  void Advance();
  void Draw();
  void Present();

  void Layout();
  void HandleEvent(const SDL_Event& ev);
  void PressMouse(const SDL_MouseButtonEvent& b);
  void MoveMouse(const SDL_MouseMotionEvent& m);
  void ReplayEnded();
  void RenderWorld();
  void ShowLegend(render::View view);
  void Hear();
  void TrackCursor();
  /// Whether ImGui's last frame saw the mouse where this press is.
  bool ImGuiSawMouseAt(const SDL_MouseButtonEvent& b) const;
  void FeedMouse();
  void BuildPanels();
  void WriteHudLog();
  void ReportMeasure();
  void KeepSettings();
  void MakeTexture();
  /// The cells in view (inclusive; the listener clips them to the world).
  void CellsInView(int& x0, int& y0, int& x1, int& y1) const;
  /// Adds the time since the last lap to `into`, milliseconds.
  void Lap(double& into);

  const PlayOptions& options_;
  Game& game_;
  const std::string settings_path_;
  Settings settings_;
  SdlVideo video_;
  WindowHandle window_;
  RendererHandle renderer_;
  TextureHandle texture_;
  float texture_scale_ = 0;  // the view scale the texture's filter was chosen for
  TextureHandle legend_;     // the heat or air view's legend, for the HUD
  // The panels' pictures (the open dialog's thumbnails), and those given up, freed once the
  // frame that may still draw them is done.
  std::vector<TextureHandle> pictures_, retired_;
  render::View legend_view_ = render::View::kMaterials;
  ImGuiHandle imgui_;
  Sound sound_;
  GifClip clip_;
  Panels panels_{clip_};
  View view_;
  Pan pan_;
  Cursor cursor_;
  io::Image pixels_;
  const World* shown_world_;
  std::vector<SDL_Event> held_back_;     // events for the next frame
  ImVec2 press_at_{-FLT_MAX, -FLT_MAX};  // a press held back, for ImGui to see the mouse at
  bool quit_ = false, finished_ = false;
  bool held_ = false;  // a dialog holds the world still in this frame
  // What the sound heard last, and from which of the player's changes to the world on.
  Listener listener_;
  uint64_t changes_heard_ = 0;
  int blasts_ = 0;
  audio::Scene heard_;
  // SANDFALL_HUD_LOG: where the HUD is written for the end-to-end tests, and what was last.
  std::string log_path_;
  std::string logged_;
  int64_t frame_number_ = 0;
  // When this frame's and the last frame's steps began, when the fps' half second began (and its
  // frames and steps so far), and the last lap of the frame's parts.
  Clock::time_point now_, last_, fps_mark_, lap_;
  int frames_ = 0, steps_ = 0;
  // --measure: the time of each part of a frame, summed over the frames measured.
  struct Parts {
    double events = 0, step = 0, render = 0, upload = 0, ui = 0, present = 0;
    int frames = 0, steps = 0;
  } parts_;
  Clock::time_point measure_start_;
};

App::App(const PlayOptions& options, Game& game)
    : options_(options),
      game_(game),
      settings_path_(options.settings ? SettingsPath() : ""),
      settings_(LoadPlayerSettings(settings_path_, options, game)),
      window_(OpenWindow(settings_, *game.world)),
      renderer_(OpenRenderer(window_.get())),
      texture_(WorldTexture(renderer_.get(), *game.world)),
      imgui_(window_.get(), renderer_.get()),
      pixels_(game.world->Width(), game.world->Height()),
      shown_world_(game.world.get()) {
  if (!settings_.folder.empty() && IsFolder(settings_.folder)) panels_.folder = settings_.folder;
  panels_.make_texture = [this](const io::Image& image) -> void* {
    TextureHandle t(SDL_CreateTexture(renderer_.get(), SDL_PIXELFORMAT_RGBA32,
                                      SDL_TEXTUREACCESS_STATIC, image.width, image.height));
    if (!t) return nullptr;
    SDL_UpdateTexture(t.get(), nullptr, image.rgba.data(), image.width * 4);
    pictures_.push_back(std::move(t));
    return pictures_.back().get();
  };
  panels_.free_textures = [this] {
    for (TextureHandle& t : pictures_) retired_.push_back(std::move(t));
    pictures_.clear();
  };
  // Sound: silent (and saying why once) if there is no audio device.
  if (options.measure_frames == 0) {
    std::string why;
    if (!sound_.Open(why)) game.Say("no sound: " + why, 6.0);
  }
  const char* log_env = std::getenv("SANDFALL_HUD_LOG");
  log_path_ = log_env ? log_env : "";
  last_ = fps_mark_ = Clock::now();
  measure_start_ = lap_ = Clock::now();
}

App::~App() {
  if (finished_) return;
  try {
    Finish();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sandfall: %s\n", e.what());
  }
}

void App::Run() {
  while (!quit_) {
    lap_ = Clock::now();
    PollEvents();
    Lap(parts_.events);
    Advance();
    Lap(parts_.step);
    Draw();
    Present();
    Lap(parts_.present);
    if (options_.measure_frames > 0 && ++parts_.frames >= options_.measure_frames) {
      ReportMeasure();
      quit_ = true;
    }
  }
}

int App::Finish() {
  finished_ = true;
  int exit_code = 0;
  try {
    game_.SaveRecording();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sandfall: %s\n", e.what());
    exit_code = 1;
  }
  clip_.Stop(game_);
  if (!settings_path_.empty()) KeepSettings();
  return exit_code;
}

void App::KeepSettings() {
  Settings& s = settings_;
  SDL_GetWindowSize(window_.get(), &s.window_w, &s.window_h);
  s.brush_radius = game_.brush.radius;
  s.brush_square = game_.brush.square;
  s.density = game_.density;
  if (options_.rate < 0) s.rate = game_.rate;
  if (!options_.mute || !game_.muted) s.sound = !game_.muted;
  s.folder = Absolute(panels_.folder);
  s.hotbar = game_.HotbarNames();
  try {
    SaveSettings(settings_path_, s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sandfall: %s\n", e.what());  // the game itself went well
  }
}

void App::MakeTexture() {
  texture_ = WorldTexture(renderer_.get(), *game_.world);
  texture_scale_ = 0;
}

void App::CellsInView(int& x0, int& y0, int& x1, int& y1) const {
  const Box& c = view_.canvas;
  x0 = static_cast<int>(std::floor((c.x - view_.world.x) / view_.scale));
  y0 = static_cast<int>(std::floor((c.y - view_.world.y) / view_.scale));
  x1 = static_cast<int>(std::ceil((c.Right() - view_.world.x) / view_.scale));
  y1 = static_cast<int>(std::ceil((c.Bottom() - view_.world.y) / view_.scale));
}

void App::Lap(double& into) {
  const auto t = Clock::now();
  into += std::chrono::duration<double, std::milli>(t - lap_).count();
  lap_ = t;
}

//-----------------------------------------------------------------------------
// [SECTION] Events
//-----------------------------------------------------------------------------

/// The layout, the player's input, and what the window must follow of the world before it
/// steps (a new size, a change the sound must not take for a blast).
void App::PollEvents() {
  Layout();
  // This ImGui sees a key only as up or down at each frame, so a key pressed and released in
  // one frame (a quick tap, or a script's keys) would never reach a dialog's field: a second
  // change of one key in a frame, and every event after it, waits for the next frame. Keys and
  // clicks are handled in the order they came.
  // A click is the panels' or the world's by where ImGui last saw the mouse, so a press where it
  // has not seen the mouse yet (moved and pressed in one frame) waits a frame too, and ImGui
  // sees the mouse at the press first.
  std::vector<SDL_Event> events;
  events.swap(held_back_);
  const size_t waited = events.size();
  for (SDL_Event e; SDL_PollEvent(&e);) events.push_back(e);
  std::vector<SDL_Scancode> changed;
  for (size_t i = 0; i < events.size(); ++i) {
    const SDL_Event& ev = events[i];
    const bool key = ev.type == SDL_KEYDOWN || ev.type == SDL_KEYUP;
    const bool again =
        key && std::find(changed.begin(), changed.end(), ev.key.keysym.scancode) != changed.end();
    const bool unseen =
        i >= waited && ev.type == SDL_MOUSEBUTTONDOWN && !ImGuiSawMouseAt(ev.button);
    if ((again || unseen || !held_back_.empty()) && ev.type != SDL_QUIT) {
      if (unseen && held_back_.empty()) press_at_ = ImVec2(ev.button.x, ev.button.y);
      held_back_.push_back(ev);
      continue;
    }
    if (key) changed.push_back(ev.key.keysym.scancode);
    HandleEvent(ev);
  }
  // The wind brush blows once a frame, the way the mouse went since the last.
  game_.PointerFrame(Seconds(Clock::now()));
  if (pixels_.width != game_.world->Width() || pixels_.height != game_.world->Height()) {
    pixels_ = io::Image(game_.world->Width(), game_.world->Height());
    MakeTexture();
  }
  if (game_.changes != changes_heard_) {
    // The player changed the world: what was there is no blast, what goes off from here is.
    int x0, y0, x1, y1;
    CellsInView(x0, y0, x1, y1);
    listener_.Rebase(*game_.world, x0, y0, x1, y1, game_.changes);
    changes_heard_ = game_.changes;
  }
}

/// Layout first, so that the mouse maps to cells as the player sees them.
void App::Layout() {
  int win_w, win_h;
  SDL_GetWindowSize(window_.get(), &win_w, &win_h);
  if (game_.world.get() != shown_world_) {
    view_.fit = true;  // a world opened or made: fit it
    shown_world_ = game_.world.get();
  }
  view_.Layout(panels_.Canvas(win_w, win_h), game_.world->Width(), game_.world->Height());
}

void App::HandleEvent(const SDL_Event& ev) {
  ImGui_ImplSDL2_ProcessEvent(&ev);
  ImGuiIO& io = ImGui::GetIO();
  if (ev.type == SDL_KEYDOWN || ev.type == SDL_KEYUP) {
    // The modifiers as they were with this key, not as they are when it is handled.
    const Uint16 mod = ev.key.keysym.mod;
    io.KeyCtrl = (mod & KMOD_CTRL) != 0, io.KeyShift = (mod & KMOD_SHIFT) != 0;
    io.KeyAlt = (mod & KMOD_ALT) != 0, io.KeySuper = (mod & KMOD_GUI) != 0;
  }
  switch (ev.type) {
    case SDL_QUIT:
      quit_ = true;
      break;
    case SDL_KEYDOWN:
      // ctrl+q quits whatever has the keyboard; other keys go to the panels first.
      if (ev.key.keysym.sym == SDLK_q && (ev.key.keysym.mod & KMOD_CTRL))
        quit_ = true;
      else if (!io.WantCaptureKeyboard && !panels_.Modal())
        HandleKey(game_, view_, panels_, clip_, ev.key, quit_);
      break;
    case SDL_MOUSEBUTTONDOWN:
      if (io.WantCaptureMouse || panels_.Modal()) break;  // the mouse belongs to the panels
      PressMouse(ev.button);
      break;
    case SDL_MOUSEBUTTONUP: {
      if (ev.button.button == SDL_BUTTON_MIDDLE) {
        pan_.on = false;
        break;
      }
      int x, y;
      view_.CellAt(static_cast<float>(ev.button.x), static_cast<float>(ev.button.y), x, y);
      game_.PointerUp(x, y, Seconds(Clock::now()));
      break;
    }
    case SDL_MOUSEMOTION:
      MoveMouse(ev.motion);
      break;
    case SDL_MOUSEWHEEL:
      if (io.WantCaptureMouse || panels_.Modal()) break;
      if (SDL_GetModState() & KMOD_CTRL) {
        int mx, my;
        SDL_GetMouseState(&mx, &my);
        view_.ZoomAt(ev.wheel.y, static_cast<float>(mx), static_cast<float>(my));
      } else {
        game_.brush.radius = std::clamp(game_.brush.radius + ev.wheel.y, 0, 64);
      }
      break;
    case SDL_DROPFILE:
      if (ev.drop.file) {
        if (game_.Open(ev.drop.file)) panels_.folder = FolderOf(ev.drop.file);
        SDL_free(ev.drop.file);
      }
      break;
    default:
      break;
  }
}

void App::PressMouse(const SDL_MouseButtonEvent& b) {
  if (b.button == SDL_BUTTON_MIDDLE) {
    pan_.on = true;
    pan_.mx = b.x, pan_.my = b.y;
    return;
  }
  int x, y;
  view_.CellAt(static_cast<float>(b.x), static_cast<float>(b.y), x, y);
  const bool shift = (SDL_GetModState() & KMOD_SHIFT) != 0;
  game_.PointerDown(x, y, b.button == SDL_BUTTON_RIGHT, shift, Seconds(Clock::now()));
}

void App::MoveMouse(const SDL_MouseMotionEvent& m) {
  if (pan_.on) {
    view_.pan_x += static_cast<float>(m.x - pan_.mx);
    view_.pan_y += static_cast<float>(m.y - pan_.my);
    view_.fit = false;
    pan_.mx = m.x, pan_.my = m.y;
    view_.Layout(view_.canvas, game_.world->Width(), game_.world->Height());
    return;
  }
  // Every motion event extends the stroke: a fast drag is a continuous line.
  int x, y;
  view_.CellAt(static_cast<float>(m.x), static_cast<float>(m.y), x, y);
  game_.PointerMove(x, y, Seconds(Clock::now()));
}

//-----------------------------------------------------------------------------
// [SECTION] Steps
//-----------------------------------------------------------------------------

/// The simulation at its own rate, decoupled from the display. A dialog holds it still.
void App::Advance() {
  const int steps_before = steps_;
  now_ = Clock::now();
  const double dt = std::chrono::duration<double>(now_ - last_).count();
  last_ = now_;
  int due = 0;
  held_ = panels_.Modal();
  if (!game_.paused && !held_) {
    if (game_.rate <= 0) {
      due = 1;
      for (auto t0 = Clock::now(); Clock::now() - t0 < std::chrono::milliseconds(14);) {
        if (game_.ReplayDone()) break;
        game_.Step();
        ++steps_;
      }
    } else {
      game_.owed = std::min(game_.owed + dt * game_.rate, 8.0);  // never spiral behind
      due = static_cast<int>(game_.owed);
      game_.owed -= due;
    }
  }
  if (!held_) {
    due += game_.single_steps;
    game_.single_steps = 0;
  }
  for (int i = 0; i < due && game_.rate > 0; ++i) {
    if (game_.ReplayDone()) break;
    game_.Step();
    ++steps_;
  }
  if (game_.ReplayDone() && !game_.replay_reported) ReplayEnded();
  parts_.steps += steps_ - steps_before;
}

void App::ReplayEnded() {
  game_.ApplyDueReplay();
  game_.replay_reported = true;
  if (options_.stats) std::printf("%s\n", game_.StatsJson().c_str());
  std::fflush(stdout);
  if (options_.quit_at_end) quit_ = true;
  game_.Say("replay finished");
}

//-----------------------------------------------------------------------------
// [SECTION] Drawing
//-----------------------------------------------------------------------------

/// The world through the shared renderer into the window's texture, the HUD's figures, the
/// sound, and the panels.
void App::Draw() {
  RenderWorld();
  ++frames_;
  if (now_ - fps_mark_ > std::chrono::milliseconds(500)) {
    const double s = std::chrono::duration<double>(now_ - fps_mark_).count();
    game_.fps = frames_ / s, game_.steps_per_s = steps_ / s;
    game_.census = CountCells(*game_.world);
    frames_ = steps_ = 0;
    fps_mark_ = now_;
  }
  Hear();
  TrackCursor();
  BuildPanels();
  Lap(parts_.ui);
}

void App::RenderWorld() {
  const auto r0 = Clock::now();
  render::RenderOptions look;
  switch (view_.look) {
    case Look::kHeat:
      look.view = render::View::kHeat;
      break;
    case Look::kAir:
      look.view = render::View::kAir;
      break;
    case Look::kElectric:
      look.view = render::View::kElectric;
      break;
    case Look::kMaterials:
      break;
  }
  render::Render(*game_.world, pixels_.rgba, look);
  ShowLegend(look.view);
  Lap(parts_.render);
  SDL_UpdateTexture(texture_.get(), nullptr, pixels_.rgba.data(), pixels_.width * 4);
  Lap(parts_.upload);
  const auto r1 = Clock::now();
  game_.render_ms.Add(std::chrono::duration<double, std::milli>(r1 - r0).count(), Seconds(r1));
}

/// The view's legend, drawn once into a texture of its own for the HUD.
void App::ShowLegend(render::View view) {
  constexpr int kWidth = static_cast<int>(kLegendWidth);
  if (!render::HasLegend(view)) {
    panels_.SetLegend(nullptr);
    return;
  }
  if (!legend_ || legend_view_ != view) {
    std::vector<uint8_t> strip(kWidth * render::kLegendRows * 4);
    render::RenderLegend(view, kWidth, strip);
    legend_.reset(SDL_CreateTexture(renderer_.get(), SDL_PIXELFORMAT_RGBA32,
                                    SDL_TEXTUREACCESS_STATIC, kWidth, render::kLegendRows));
    if (legend_) SDL_UpdateTexture(legend_.get(), nullptr, strip.data(), kWidth * 4);
    legend_view_ = view;
  }
  panels_.SetLegend(legend_.get());
}

/// The sound hears what is in view, and nothing while the world holds still.
void App::Hear() {
  int x0, y0, x1, y1;
  CellsInView(x0, y0, x1, y1);
  heard_ = listener_.Listen(*game_.world, x0, y0, x1, y1, game_.changes);
  if (listener_.blast() > 0) ++blasts_;
  if (game_.paused || held_) heard_ = audio::Scene{};
  sound_.Update(heard_, game_.paused || held_ ? 0.0 : listener_.blast(), game_.muted);
}

bool App::ImGuiSawMouseAt(const SDL_MouseButtonEvent& b) const {
  const ImVec2 seen = ImGui::GetIO().MousePos;
  return seen.x == static_cast<float>(b.x) && seen.y == static_cast<float>(b.y);
}

/// The mouse for ImGui where SDL's events put it. The SDL backend asks X for the pointer's
/// place on the screen (SDL_GetGlobalMouseState), and SDL on X11 (2.26, XInput2) answers from a
/// cache that only a button press or release refreshes: ImGui would go on seeing the mouse
/// where it was last clicked (over the button just clicked, so the next press on the world
/// went to the panels, the button's tooltip stayed, and a slider did not follow a drag).
/// A press held back for ImGui to see first is seen where it was pressed.
void App::FeedMouse() {
  ImGuiIO& io = ImGui::GetIO();
  if (io.MousePos.x == -FLT_MAX) return;  // the mouse is in no window of the game
  if (press_at_.x != -FLT_MAX) {
    io.MousePos = press_at_;
    press_at_ = ImVec2(-FLT_MAX, -FLT_MAX);
    return;
  }
  int mx, my;
  SDL_GetMouseState(&mx, &my);
  io.MousePos = ImVec2(static_cast<float>(mx), static_cast<float>(my));
}

void App::TrackCursor() {
  int mx, my;
  SDL_GetMouseState(&mx, &my);
  cursor_.mx = static_cast<float>(mx), cursor_.my = static_cast<float>(my);
  view_.CellAt(cursor_.mx, cursor_.my, cursor_.cx, cursor_.cy);
  game_.hover_x = cursor_.cx, game_.hover_y = cursor_.cy;  // for the eyedropper
  cursor_.on_canvas = view_.canvas.Contains(cursor_.mx, cursor_.my) &&
                      !ImGui::GetIO().WantCaptureMouse && !panels_.Modal() &&
                      (SDL_GetMouseFocus() == window_.get());
  const Drag& d = game_.drag;
  cursor_.dragging = d.down && (d.tool == Tool::kLine || d.tool == Tool::kRect);
  cursor_.drag_tool = d.tool;
  cursor_.start_x = d.start_x, cursor_.start_y = d.start_y;
}

void App::BuildPanels() {
  retired_.clear();
  clip_.folder = panels_.folder;
  ImGui_ImplSDLRenderer_NewFrame();
  ImGui_ImplSDL2_NewFrame();
  FeedMouse();
  ImGui::NewFrame();
  panels_.Draw(game_, view_, cursor_);
  panels_.DrawBrush(game_, view_, cursor_);
  if (panels_.screenshot) {
    panels_.screenshot = false;
    const std::string name =
        ShotsFolder(panels_.folder) + "/" + TimestampedName("sandfall-", ".png");
    try {
      io::WritePng(name, pixels_);
      game_.Say("screenshot: " + name);
    } catch (const std::exception& e) {
      game_.Say(e.what(), 8.0);
    }
  }
  clip_.Frame(game_, pixels_, Seconds(Clock::now()));
  ImGui::Render();
}

/// The frame on screen, the HUD's log, and the wait that keeps the frames to about 60 a second.
void App::Present() {
  // Below 1:1 the cells are blended rather than dropped, so thin lines stay in view.
  if (view_.scale != texture_scale_) {
    SDL_SetTextureScaleMode(texture_.get(),
                            view_.scale < 1 ? SDL_ScaleModeLinear : SDL_ScaleModeNearest);
    texture_scale_ = view_.scale;
  }
  SDL_Renderer* r = renderer_.get();
  SDL_SetRenderDrawColor(r, 12, 12, 16, 255);
  SDL_RenderClear(r);
  const SDL_FRect dest{view_.world.x, view_.world.y, view_.world.w, view_.world.h};
  SDL_RenderCopyF(r, texture_.get(), nullptr, &dest);
  ImGui_ImplSDLRenderer_RenderDrawData(ImGui::GetDrawData());
  SDL_RenderPresent(r);
  if (!log_path_.empty()) WriteHudLog();
  // At most about 60 frames a second, whatever the display does: the simulation keeps its
  // own rate, and an idle window does not spin a core.
  if (game_.rate > 0) {
    const double spent = std::chrono::duration<double, std::milli>(Clock::now() - now_).count();
    if (spent < 15.5) SDL_Delay(static_cast<Uint32>(15.5 - spent));
  }
}

void App::WriteHudLog() {
  char audio[160];
  std::snprintf(audio, sizeof audio, "sound=%s\nheard=%.0f %.0f %.0f %.0f\nblasts=%d\nframe=%lld\n",
                sound_.open() ? "open" : "none", heard_.burning, heard_.flowing, heard_.splashing,
                heard_.sizzling, blasts_, static_cast<long long>(++frame_number_));
  std::string text = panels_.Log(game_, view_, cursor_) + audio;
  if (text != logged_) WriteLog(log_path_, text), logged_ = std::move(text);
}

void App::ReportMeasure() {
  const double secs = std::chrono::duration<double>(Clock::now() - measure_start_).count();
  const double n = parts_.frames;
  std::printf(
      "{\"frames\":%d,\"seconds\":%.3f,\"fps\":%.1f,\"steps_per_s\":%.1f,\"width\":%d,"
      "\"height\":%d,\"threads\":%d,\"ms_per_frame\":{\"events\":%.3f,\"step\":%.3f,"
      "\"render\":%.3f,\"upload\":%.3f,\"ui\":%.3f,\"present\":%.3f,\"total\":%.3f}}\n",
      parts_.frames, secs, n / secs, parts_.steps / secs, game_.world->Width(),
      game_.world->Height(), options_.threads, parts_.events / n, parts_.step / n,
      parts_.render / n, parts_.upload / n, parts_.ui / n, parts_.present / n, 1000.0 * secs / n);
  std::fflush(stdout);
}

}  // namespace

//-----------------------------------------------------------------------------
// [SECTION] Play
//-----------------------------------------------------------------------------

int Play(const PlayOptions& options) {
  return Play(options, nullptr);
}

int Play(const PlayOptions& options, std::unique_ptr<World> start) {
  Game game(options, std::move(start));  // reads the files first: a bad file is an error
                                         // before any window
  App app(options, game);
  app.Run();
  return app.Finish();
}

}  // namespace sandfall::app
