// The window: SDL2 with its accelerated renderer, Dear ImGui panels, the sound, and the frame
// loop.
//
// [SECTION] Window and settings
// [SECTION] Input
// [SECTION] Frame loop
#include <SDL.h>
#include <limits.h>
#include <stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <stdexcept>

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

/// What the mouse is doing on the canvas.
struct Pointer {
  bool down = false, erase = false;
  int last_x = 0, last_y = 0;    // cell of the previous frame's stroke point
  int start_x = 0, start_y = 0;  // where a line or rectangle began
  Tool tool = Tool::kBrush;      // the tool of the current drag
  double blown_at = 0;           // when the wind brush last blew, seconds (for the drag's speed)
  bool panning = false;
  int pan_mx = 0, pan_my = 0;
};

void PressCanvas(Game& g, Pointer& p, int x, int y, bool erase, bool shift, double now) {
  p.down = true;
  p.erase = erase;
  p.start_x = p.last_x = x, p.start_y = p.last_y = y;
  p.tool = shift ? Tool::kLine : g.tool;
  // The right button erases with the brush whatever blows, sparks or drops a body.
  if (erase && (p.tool == Tool::kWind || p.tool == Tool::kSpark || p.tool == Tool::kBody))
    p.tool = Tool::kBrush;
  switch (p.tool) {
    case Tool::kBrush:
      g.BeginStroke();
      g.StrokeTo(x, y, x, y, erase);
      break;
    case Tool::kWind:
      g.BeginStroke();  // it blows once the mouse moves: a wind needs a way to blow
      p.blown_at = now;
      break;
    case Tool::kSpark:
      g.BeginStroke();
      g.SparkAlong(x, y, x, y);
      break;
    case Tool::kBody:
      g.body_stroke.clear();  // drawn as dragged, painted as one piece on release
      g.BodyStrokeTo(x, y, x, y);
      break;
    case Tool::kFill:
      g.FloodFill(x, y, erase);
      p.down = false;
      break;
    default:
      break;  // lines and rectangles are painted on release
  }
}

/// The wind brush's drag from where it last blew to cell (x, y) at `now` (seconds): a wind the
/// way it went, as fast as it went.
void BlowTo(Game& g, Pointer& p, int x, int y, double now) {
  if (x == p.last_x && y == p.last_y) return;
  float wind_x, wind_y;
  WindOfDrag(static_cast<float>(x - p.last_x), static_cast<float>(y - p.last_y), now - p.blown_at,
             wind_x, wind_y);
  g.Blow(p.last_x, p.last_y, x, y, wind_x, wind_y);
  p.last_x = x, p.last_y = y, p.blown_at = now;
}

void ReleaseCanvas(Game& g, Pointer& p, int x, int y, double now) {
  if (!p.down) return;
  if (p.tool == Tool::kWind) {
    BlowTo(g, p, x, y, now);  // the last of the drag, since the frame before
  } else if (p.tool == Tool::kLine) {
    g.BeginStroke();
    g.StrokeTo(p.start_x, p.start_y, x, y, p.erase);
  } else if (p.tool == Tool::kRect) {
    g.Rect(p.start_x, p.start_y, x, y, p.erase);
  } else if (p.tool == Tool::kBody) {
    if (x != p.last_x || y != p.last_y) g.BodyStrokeTo(p.last_x, p.last_y, x, y);
    g.DropBody();
  }
  p.down = false;
}

void HandleKey(Game& g, View& v, Panels& panels, const SDL_KeyboardEvent& k, const Cursor& cursor,
               bool& quit) {
  const bool ctrl = (k.keysym.mod & KMOD_CTRL) != 0;
  const bool shift = (k.keysym.mod & KMOD_SHIFT) != 0;
  switch (k.keysym.sym) {
    case SDLK_SPACE:
      g.paused = !g.paused;
      break;
    case SDLK_PERIOD:
      g.single_steps++;
      break;
    case SDLK_c:
      if (!ctrl) g.Clear();
      break;
    case SDLK_z:
      if (ctrl) shift ? g.Redo() : g.Undo();
      break;
    case SDLK_y:
      if (ctrl) g.Redo();
      break;
    case SDLK_s:
      if (ctrl)
        panels.Ask(Dialog::kSave, g);
      else
        g.tool = Tool::kSpark;
      break;
    case SDLK_o:
      if (ctrl) panels.Ask(Dialog::kOpen, g);
      break;
    case SDLK_n:
      if (ctrl) panels.Ask(Dialog::kNew, g);
      break;
    case SDLK_q:
      if (ctrl) quit = true;
      break;
    case SDLK_i:
      if (!ctrl) g.Pick(cursor.cx, cursor.cy);
      break;
    case SDLK_e:
      if (!ctrl) {
        v.Toggle(Look::kElectric);
        g.Say(v.look == Look::kElectric ? "electric view: pulses yellow, cells resting after one "
                                          "blue, what conducts at half its colour"
                                        : "materials view");
      }
      break;
    case SDLK_v:
      if (!ctrl) {
        v.Toggle(Look::kAir);
        g.Say(v.look == Look::kAir ? "air view: pressure red above the open air's, blue below "
                                     "(full at 20 air units); the wind as white lines"
                                   : "materials view",
              8.0);
      }
      break;
    case SDLK_w:
      if (!ctrl) g.tool = Tool::kWind;
      break;
    case SDLK_d:
      if (!ctrl) g.tool = Tool::kBody;
      break;
    case SDLK_m:
      if (!ctrl) {
        g.muted = !g.muted;
        g.Say(g.muted ? "sound off (m turns it on)" : "sound on");
      }
      break;
    case SDLK_F1:
      panels.show_help = !panels.show_help;
      break;
    case SDLK_SLASH:
      if (shift)
        panels.show_help = !panels.show_help;
      else
        panels.FocusSearch();
      break;
    case SDLK_QUESTION:
      panels.show_help = !panels.show_help;
      break;
    case SDLK_F12:
      panels.screenshot = true;
      break;
    case SDLK_F9:
      panels.toggle_gif = true;
      break;
    case SDLK_F5:
      g.ReloadMaterials();
      break;
    case SDLK_h:
      if (!ctrl) {
        v.Toggle(Look::kHeat);
        g.Say(v.look == Look::kHeat ? "heat view: " + render::HeatLegendText() : "materials view",
              8.0);
      }
      break;
    case SDLK_LEFTBRACKET:
      g.brush.radius = std::max(0, g.brush.radius - 1);
      break;
    case SDLK_RIGHTBRACKET:
      g.brush.radius = std::min(64, g.brush.radius + 1);
      break;
    case SDLK_PLUS:
    case SDLK_EQUALS:
    case SDLK_KP_PLUS:
      v.ZoomIn();
      break;
    case SDLK_MINUS:
    case SDLK_KP_MINUS:
      v.ZoomOut();
      break;
    case SDLK_0:
    case SDLK_KP_0:
      v.FitToCanvas();
      break;
    case SDLK_b:
      g.tool = Tool::kBrush;
      break;
    case SDLK_l:
      g.tool = Tool::kLine;
      break;
    case SDLK_r:
      g.tool = Tool::kRect;
      break;
    case SDLK_f:
      g.tool = Tool::kFill;
      break;
    case SDLK_TAB:
      g.brush.square = !g.brush.square;
      break;
    default:
      if (k.keysym.sym >= SDLK_1 && k.keysym.sym <= SDLK_9)
        g.SelectSlot(static_cast<int>(k.keysym.sym - SDLK_1));
      break;
  }
}

}  // namespace

//-----------------------------------------------------------------------------
// [SECTION] Frame loop
//-----------------------------------------------------------------------------

int Play(const PlayOptions& options) {
  return Play(options, nullptr);
}

int Play(const PlayOptions& options, std::unique_ptr<World> start) {
  Game game(options, std::move(start));  // reads the files first: a bad file is an error
                                         // before any window
  Settings settings;
  const std::string settings_path = options.settings ? SettingsPath() : "";
  if (!settings_path.empty()) {
    std::vector<std::string> warnings;
    settings = LoadSettings(settings_path, &warnings);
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
  }

  const char* no_display =
      "no display to open a window on (is DISPLAY set?); `sandfall run` works without one";
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY") && !std::getenv("SDL_VIDEODRIVER"))
    throw std::runtime_error(no_display);
  if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_TIMER) != 0)
    throw std::runtime_error(std::string("cannot open a window: ") + SDL_GetError());
  // Without a display SDL may fall back to a driver that shows nothing; a player would see a
  // program that hangs. Only use one of those if asked to (SDL_VIDEODRIVER).
  const std::string driver = SDL_GetCurrentVideoDriver() ? SDL_GetCurrentVideoDriver() : "";
  if ((driver == "offscreen" || driver == "dummy" || driver == "evdev") &&
      !SDL_getenv("SDL_VIDEODRIVER")) {
    SDL_Quit();
    throw std::runtime_error(no_display);
  }
  SDL_SetHint(SDL_HINT_RENDER_SCALE_QUALITY, "0");  // nearest: sharp cells
  int ww, wh;
  FirstWindowSize(settings, game.world->Width(), game.world->Height(), ww, wh);
  SDL_Window* window = SDL_CreateWindow("sandfall", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED,
                                        ww, wh, SDL_WINDOW_RESIZABLE);
  if (!window) {
    const std::string why = SDL_GetError();
    SDL_Quit();
    throw std::runtime_error("cannot open a window: " + why);
  }
  {
    SDL_Rect usable{0, 0, 640, 480};
    SDL_GetDisplayUsableBounds(0, &usable);
    SDL_SetWindowMinimumSize(window, std::min(640, usable.w), std::min(480, usable.h));
  }
  KeepOnScreen(window);
  SDL_Renderer* renderer =
      SDL_CreateRenderer(window, -1, SDL_RENDERER_ACCELERATED | SDL_RENDERER_PRESENTVSYNC);
  if (!renderer) renderer = SDL_CreateRenderer(window, -1, SDL_RENDERER_SOFTWARE);
  if (!renderer) {
    const std::string why = SDL_GetError();
    SDL_DestroyWindow(window);
    SDL_Quit();
    throw std::runtime_error("cannot draw in the window: " + why);
  }
  SDL_Texture* texture = nullptr;
  float texture_scale = 0;  // the view scale the texture's filter was chosen for
  auto make_texture = [&] {
    if (texture) SDL_DestroyTexture(texture);
    texture = SDL_CreateTexture(renderer, SDL_PIXELFORMAT_RGBA32, SDL_TEXTUREACCESS_STREAMING,
                                game.world->Width(), game.world->Height());
    texture_scale = 0;
  };
  make_texture();

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the player's files
  ImGui::StyleColorsDark();
  ImGui_ImplSDL2_InitForSDLRenderer(window);
  ImGui_ImplSDLRenderer_Init(renderer);
  Panels panels;
  if (!settings.folder.empty() && IsFolder(settings.folder)) panels.folder = settings.folder;

  // Sound: silent (and saying why once) if there is no audio device.
  Sound sound;
  if (options.measure_frames == 0) {
    std::string why;
    if (!sound.Open(why)) game.Say("no sound: " + why, 6.0);
  }
  Listener listener;
  uint64_t changes_heard = 0;
  int blasts = 0;
  audio::Scene heard;

  const char* log_env = std::getenv("SANDFALL_HUD_LOG");
  const std::string log_path = log_env ? log_env : "";
  std::string logged;

  View view;
  // The cells in view (inclusive; the listener clips them to the world).
  auto in_view = [&](int& x0, int& y0, int& x1, int& y1) {
    const Box& c = view.canvas;
    x0 = static_cast<int>(std::floor((c.x - view.world.x) / view.scale));
    y0 = static_cast<int>(std::floor((c.y - view.world.y) / view.scale));
    x1 = static_cast<int>(std::ceil((c.Right() - view.world.x) / view.scale));
    y1 = static_cast<int>(std::ceil((c.Bottom() - view.world.y) / view.scale));
  };
  const World* shown_world = game.world.get();
  io::Image pixels(game.world->Width(), game.world->Height());
  Pointer pointer;
  Cursor cursor;
  std::vector<SDL_Event> held_back;  // key events for the next frame
  int64_t frame_number = 0;
  bool quit = false;
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point t) {
    return std::chrono::duration<double>(t.time_since_epoch()).count();
  };
  auto last = Clock::now();
  auto fps_mark = last;
  int frames = 0, steps = 0;
  int exit_code = 0;
  // --measure: the time of each part of a frame, summed over the frames measured.
  struct Parts {
    double events = 0, step = 0, render = 0, upload = 0, ui = 0, present = 0;
    int frames = 0, steps = 0;
  } parts;
  const auto measure_start = Clock::now();
  auto lap = Clock::now();
  auto take = [&](double& into) {
    const auto t = Clock::now();
    into += std::chrono::duration<double, std::milli>(t - lap).count();
    lap = t;
  };

  while (!quit) {
    lap = Clock::now();
    // Layout first, so that the mouse maps to cells as the player sees them.
    int win_w, win_h;
    SDL_GetWindowSize(window, &win_w, &win_h);
    if (game.world.get() != shown_world) {
      view.fit = true;  // a world opened or made: fit it
      shown_world = game.world.get();
    }
    view.Layout(panels.Canvas(win_w, win_h), game.world->Width(), game.world->Height());

    // Events. This ImGui sees a key only as up or down at each frame, so a key pressed and
    // released in one frame (a quick tap, or a script's keys) would never reach a dialog's
    // field: a second change of one key in a frame, and every event after it, waits for the
    // next frame. Keys and clicks are handled in the order they came.
    std::vector<SDL_Event> events;
    events.swap(held_back);
    for (SDL_Event e; SDL_PollEvent(&e);) events.push_back(e);
    std::vector<SDL_Scancode> changed;
    for (const SDL_Event& ev : events) {
      const bool key = ev.type == SDL_KEYDOWN || ev.type == SDL_KEYUP;
      const bool again =
          key && std::find(changed.begin(), changed.end(), ev.key.keysym.scancode) != changed.end();
      if ((again || !held_back.empty()) && ev.type != SDL_QUIT) {
        held_back.push_back(ev);
        continue;
      }
      if (key) changed.push_back(ev.key.keysym.scancode);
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
          quit = true;
          break;
        case SDL_KEYDOWN:
          // ctrl+q quits whatever has the keyboard; other keys go to the panels first.
          if (ev.key.keysym.sym == SDLK_q && (ev.key.keysym.mod & KMOD_CTRL))
            quit = true;
          else if (!io.WantCaptureKeyboard && !panels.Modal())
            HandleKey(game, view, panels, ev.key, cursor, quit);
          break;
        case SDL_MOUSEBUTTONDOWN: {
          if (io.WantCaptureMouse || panels.Modal()) break;  // the mouse belongs to the panels
          if (ev.button.button == SDL_BUTTON_MIDDLE) {
            pointer.panning = true;
            pointer.pan_mx = ev.button.x, pointer.pan_my = ev.button.y;
            break;
          }
          int x, y;
          view.CellAt(static_cast<float>(ev.button.x), static_cast<float>(ev.button.y), x, y);
          const bool shift = (SDL_GetModState() & KMOD_SHIFT) != 0;
          PressCanvas(game, pointer, x, y, ev.button.button == SDL_BUTTON_RIGHT, shift,
                      seconds(Clock::now()));
          break;
        }
        case SDL_MOUSEBUTTONUP: {
          if (ev.button.button == SDL_BUTTON_MIDDLE) {
            pointer.panning = false;
            break;
          }
          int x, y;
          view.CellAt(static_cast<float>(ev.button.x), static_cast<float>(ev.button.y), x, y);
          ReleaseCanvas(game, pointer, x, y, seconds(Clock::now()));
          break;
        }
        case SDL_MOUSEMOTION: {
          if (pointer.panning) {
            view.pan_x += static_cast<float>(ev.motion.x - pointer.pan_mx);
            view.pan_y += static_cast<float>(ev.motion.y - pointer.pan_my);
            view.fit = false;
            pointer.pan_mx = ev.motion.x, pointer.pan_my = ev.motion.y;
            view.Layout(view.canvas, game.world->Width(), game.world->Height());
          } else if (pointer.down &&
                     (pointer.tool == Tool::kBrush || pointer.tool == Tool::kSpark ||
                      pointer.tool == Tool::kBody)) {
            // Every motion event extends the stroke: a fast drag is a continuous line.
            int x, y;
            view.CellAt(static_cast<float>(ev.motion.x), static_cast<float>(ev.motion.y), x, y);
            if (x != pointer.last_x || y != pointer.last_y) {
              if (pointer.tool == Tool::kSpark)
                game.SparkAlong(pointer.last_x, pointer.last_y, x, y);
              else if (pointer.tool == Tool::kBody)
                game.BodyStrokeTo(pointer.last_x, pointer.last_y, x, y);
              else
                game.StrokeTo(pointer.last_x, pointer.last_y, x, y, pointer.erase);
              pointer.last_x = x, pointer.last_y = y;
            }
          }
          break;
        }
        case SDL_MOUSEWHEEL:
          if (io.WantCaptureMouse || panels.Modal()) break;
          if (SDL_GetModState() & KMOD_CTRL) {
            int mx, my;
            SDL_GetMouseState(&mx, &my);
            view.ZoomAt(ev.wheel.y, static_cast<float>(mx), static_cast<float>(my));
          } else {
            game.brush.radius = std::clamp(game.brush.radius + ev.wheel.y, 0, 64);
          }
          break;
        case SDL_DROPFILE:
          if (ev.drop.file) {
            if (game.Open(ev.drop.file)) panels.folder = FolderOf(ev.drop.file);
            SDL_free(ev.drop.file);
          }
          break;
        default:
          break;
      }
    }
    // The wind brush blows once a frame along the way the mouse went since the last, as fast
    // as it went: the events of one frame would each be too short a move to time.
    if (pointer.down && pointer.tool == Tool::kWind) {
      int mx, my, x, y;
      SDL_GetMouseState(&mx, &my);
      view.CellAt(static_cast<float>(mx), static_cast<float>(my), x, y);
      BlowTo(game, pointer, x, y, seconds(Clock::now()));
    }
    if (pixels.width != game.world->Width() || pixels.height != game.world->Height()) {
      pixels = io::Image(game.world->Width(), game.world->Height());
      make_texture();
    }
    if (game.changes != changes_heard) {
      // The player changed the world: what was there is no blast, what goes off from here is.
      int x0, y0, x1, y1;
      in_view(x0, y0, x1, y1);
      listener.Rebase(*game.world, x0, y0, x1, y1, game.changes);
      changes_heard = game.changes;
    }
    take(parts.events);
    const int steps_before = steps;

    // Simulation at its own rate, decoupled from the display. A dialog holds it still.
    const auto now = Clock::now();
    const double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    int due = 0;
    const bool held = panels.Modal();
    if (!game.paused && !held) {
      if (game.rate <= 0) {
        due = 1;
        for (auto t0 = Clock::now(); Clock::now() - t0 < std::chrono::milliseconds(14);) {
          if (game.ReplayDone()) break;
          game.Step();
          ++steps;
        }
      } else {
        game.owed = std::min(game.owed + dt * game.rate, 8.0);  // never spiral behind
        due = static_cast<int>(game.owed);
        game.owed -= due;
      }
    }
    if (!held) {
      due += game.single_steps;
      game.single_steps = 0;
    }
    for (int i = 0; i < due && game.rate > 0; ++i) {
      if (game.ReplayDone()) break;
      game.Step();
      ++steps;
    }
    if (game.ReplayDone() && !game.replay_reported) {
      game.ApplyDueReplay();
      game.replay_reported = true;
      if (options.stats) std::printf("%s\n", game.StatsJson().c_str());
      std::fflush(stdout);
      if (options.quit_at_end) quit = true;
      game.Say("replay finished");
    }

    parts.steps += steps - steps_before;
    take(parts.step);

    // Draw the world through the shared renderer.
    const auto r0 = Clock::now();
    render::RenderOptions look;
    switch (view.look) {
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
    render::Render(*game.world, pixels.rgba, look);
    take(parts.render);
    SDL_UpdateTexture(texture, nullptr, pixels.rgba.data(), pixels.width * 4);
    take(parts.upload);
    const auto r1 = Clock::now();
    game.render_ms.Add(std::chrono::duration<double, std::milli>(r1 - r0).count(), seconds(r1));

    ++frames;
    if (now - fps_mark > std::chrono::milliseconds(500)) {
      const double s = std::chrono::duration<double>(now - fps_mark).count();
      game.fps = frames / s, game.steps_per_s = steps / s;
      game.census = CountCells(*game.world);
      frames = steps = 0;
      fps_mark = now;
    }

    // The sound hears what is in view, and nothing while the world holds still.
    {
      int x0, y0, x1, y1;
      in_view(x0, y0, x1, y1);
      heard = listener.Listen(*game.world, x0, y0, x1, y1, game.changes);
      if (listener.blast() > 0) ++blasts;
      if (game.paused || held) heard = audio::Scene{};
      sound.Update(heard, game.paused || held ? 0.0 : listener.blast(), game.muted);
    }

    int mx, my;
    SDL_GetMouseState(&mx, &my);
    cursor.mx = static_cast<float>(mx), cursor.my = static_cast<float>(my);
    view.CellAt(cursor.mx, cursor.my, cursor.cx, cursor.cy);
    cursor.on_canvas = view.canvas.Contains(cursor.mx, cursor.my) &&
                       !ImGui::GetIO().WantCaptureMouse && !panels.Modal() &&
                       (SDL_GetMouseFocus() == window);
    cursor.dragging = pointer.down && (pointer.tool == Tool::kLine || pointer.tool == Tool::kRect);
    cursor.drag_tool = pointer.tool;
    cursor.start_x = pointer.start_x, cursor.start_y = pointer.start_y;

    ImGui_ImplSDLRenderer_NewFrame();
    ImGui_ImplSDL2_NewFrame();
    ImGui::NewFrame();
    panels.Draw(game, view, cursor);
    panels.DrawBrush(game, view, cursor);
    if (panels.screenshot) {
      panels.screenshot = false;
      const std::string name = TimestampedName("sandfall-", ".png");
      try {
        io::WritePng(name, pixels);
        game.Say("screenshot: " + name);
      } catch (const std::exception& e) {
        game.Say(e.what(), 8.0);
      }
    }
    panels.FrameGif(game, pixels, seconds(Clock::now()));
    ImGui::Render();
    take(parts.ui);

    // Below 1:1 the cells are blended rather than dropped, so thin lines stay in view.
    if (view.scale != texture_scale) {
      SDL_SetTextureScaleMode(texture, view.scale < 1 ? SDL_ScaleModeLinear : SDL_ScaleModeNearest);
      texture_scale = view.scale;
    }
    SDL_SetRenderDrawColor(renderer, 12, 12, 16, 255);
    SDL_RenderClear(renderer);
    const SDL_FRect dest{view.world.x, view.world.y, view.world.w, view.world.h};
    SDL_RenderCopyF(renderer, texture, nullptr, &dest);
    ImGui_ImplSDLRenderer_RenderDrawData(ImGui::GetDrawData());
    SDL_RenderPresent(renderer);

    if (!log_path.empty()) {
      char audio[160];
      std::snprintf(audio, sizeof audio,
                    "sound=%s\nheard=%.0f %.0f %.0f %.0f\nblasts=%d\nframe=%lld\n",
                    sound.open() ? "open" : "none", heard.burning, heard.flowing, heard.splashing,
                    heard.sizzling, blasts, static_cast<long long>(++frame_number));
      std::string text = panels.Log(game, view, cursor) + audio;
      if (text != logged) WriteLog(log_path, text), logged = std::move(text);
    }
    // At most about 60 frames a second, whatever the display does: the simulation keeps its
    // own rate, and an idle window does not spin a core.
    if (game.rate > 0) {
      const double spent = std::chrono::duration<double, std::milli>(Clock::now() - now).count();
      if (spent < 15.5) SDL_Delay(static_cast<Uint32>(15.5 - spent));
    }
    take(parts.present);
    if (options.measure_frames > 0 && ++parts.frames >= options.measure_frames) {
      const double secs = std::chrono::duration<double>(Clock::now() - measure_start).count();
      const double n = parts.frames;
      std::printf(
          "{\"frames\":%d,\"seconds\":%.3f,\"fps\":%.1f,\"steps_per_s\":%.1f,\"width\":%d,"
          "\"height\":%d,\"threads\":%d,\"ms_per_frame\":{\"events\":%.3f,\"step\":%.3f,"
          "\"render\":%.3f,\"upload\":%.3f,\"ui\":%.3f,\"present\":%.3f,\"total\":%.3f}}\n",
          parts.frames, secs, n / secs, parts.steps / secs, game.world->Width(),
          game.world->Height(), options.threads, parts.events / n, parts.step / n, parts.render / n,
          parts.upload / n, parts.ui / n, parts.present / n, 1000.0 * secs / n);
      std::fflush(stdout);
      quit = true;
    }
  }

  try {
    game.SaveRecording();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sandfall: %s\n", e.what());
    exit_code = 1;
  }
  panels.StopGif(game);
  if (!settings_path.empty()) {
    SDL_GetWindowSize(window, &settings.window_w, &settings.window_h);
    settings.brush_radius = game.brush.radius;
    settings.brush_square = game.brush.square;
    settings.density = game.density;
    if (options.rate < 0) settings.rate = game.rate;
    if (!options.mute || !game.muted) settings.sound = !game.muted;
    settings.folder = Absolute(panels.folder);
    settings.hotbar = game.HotbarNames();
    try {
      SaveSettings(settings_path, settings);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "sandfall: %s\n", e.what());  // the game itself went well
    }
  }
  sound.Close();
  ImGui_ImplSDLRenderer_Shutdown();
  ImGui_ImplSDL2_Shutdown();
  ImGui::DestroyContext();
  SDL_DestroyTexture(texture);
  SDL_DestroyRenderer(renderer);
  SDL_DestroyWindow(window);
  SDL_Quit();
  return exit_code;
}

}  // namespace sandfall::app
