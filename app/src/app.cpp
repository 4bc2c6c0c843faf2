// The window: SDL2 with its accelerated renderer, Dear ImGui panels, and the frame loop.
//
// [SECTION] Window and view
// [SECTION] Input
// [SECTION] Frame loop
#include <SDL.h>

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
#include "panels.h"
#include "sandfall/io.h"
#include "sandfall/render.h"

namespace sandfall::app {
namespace {

//-----------------------------------------------------------------------------
// [SECTION] Window and view
//-----------------------------------------------------------------------------

/// Where the world is drawn: integer scale (base fit times zoom), centred, panned.
struct View {
  int base = 1, zoom = 1;
  float pan_x = 0, pan_y = 0;
  bool heat = false;  // the heat view instead of the materials
  SDL_Rect rect{};

  /// Centres the world in the window right of the sidebar.
  void Layout(int window_w, int window_h, int world_w, int world_h) {
    const int s = base * zoom;
    rect.w = world_w * s, rect.h = world_h * s;
    rect.x = kSidebar + (window_w - kSidebar - rect.w) / 2 + static_cast<int>(pan_x);
    rect.y = (window_h - kHudHeight - rect.h) / 2 + static_cast<int>(pan_y);
  }
  /// The cell under a window position (may be outside the world).
  void CellAt(int mx, int my, int& x, int& y) const {
    const int s = base * zoom;
    x = static_cast<int>(std::floor(static_cast<double>(mx - rect.x) / s));
    y = static_cast<int>(std::floor(static_cast<double>(my - rect.y) / s));
  }
};

/// The largest integer scale at which the world fits the display beside the sidebar.
int FitScale(int world_w, int world_h) {
  SDL_Rect usable{0, 0, 1280, 800};
  SDL_GetDisplayUsableBounds(0, &usable);
  const int s =
      std::min((usable.w - kSidebar - 40) / world_w, (usable.h - kHudHeight - 60) / world_h);
  return std::clamp(s, 1, 16);
}

std::string TimestampedName(const char* prefix, const char* ext) {
  char buf[64];
  const std::time_t t = std::time(nullptr);
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", std::localtime(&t));
  return std::string(prefix) + buf + ext;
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
  bool panning = false;
  int pan_mx = 0, pan_my = 0;
};

void PressCanvas(Game& g, Pointer& p, int x, int y, bool erase, bool shift) {
  p.down = true;
  p.erase = erase;
  p.start_x = p.last_x = x, p.start_y = p.last_y = y;
  p.tool = shift ? Tool::kLine : g.tool;
  switch (p.tool) {
    case Tool::kBrush:
      g.BeginStroke();
      g.StrokeTo(x, y, x, y, erase);
      break;
    case Tool::kFill:
      g.FloodFill(x, y, erase);
      p.down = false;
      break;
    default:
      break;  // lines and rectangles are painted on release
  }
}

void ReleaseCanvas(Game& g, Pointer& p, int x, int y) {
  if (!p.down) return;
  if (p.tool == Tool::kLine) {
    g.BeginStroke();
    g.StrokeTo(p.start_x, p.start_y, x, y, p.erase);
  } else if (p.tool == Tool::kRect) {
    g.Rect(p.start_x, p.start_y, x, y, p.erase);
  }
  p.down = false;
}

void HandleKey(Game& g, View& v, Panels& panels, const SDL_KeyboardEvent& k, bool& quit) {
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
      if (ctrl) panels.AskPath(PathPrompt::kSave);
      break;
    case SDLK_o:
      if (ctrl) panels.AskPath(PathPrompt::kOpen);
      break;
    case SDLK_q:
      if (ctrl) quit = true;
      break;
    case SDLK_F1:
      panels.show_help = !panels.show_help;
      break;
    case SDLK_SLASH:
      if (shift) panels.show_help = !panels.show_help;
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
        v.heat = !v.heat;
        g.Say(v.heat ? "heat view: " + render::HeatLegendText() : "materials view");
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
      v.zoom = std::min(8, v.zoom + 1);
      break;
    case SDLK_MINUS:
    case SDLK_KP_MINUS:
      v.zoom = std::max(1, v.zoom - 1);
      break;
    case SDLK_0:
      v.zoom = 1, v.pan_x = v.pan_y = 0;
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
      if (k.keysym.sym >= SDLK_1 && k.keysym.sym <= SDLK_9) {
        panels.SelectNth(g, static_cast<int>(k.keysym.sym - SDLK_1));
      }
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
  View view;
  view.base = FitScale(game.world->Width(), game.world->Height());
  const int ww = std::max(kSidebar + game.world->Width() * view.base + 40, 960);
  const int wh = std::max(game.world->Height() * view.base + kHudHeight + 40, 720);
  SDL_Window* window = SDL_CreateWindow("sandfall", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED,
                                        ww, wh, SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI);
  if (!window) {
    const std::string why = SDL_GetError();
    SDL_Quit();
    throw std::runtime_error("cannot open a window: " + why);
  }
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
  auto make_texture = [&] {
    if (texture) SDL_DestroyTexture(texture);
    texture = SDL_CreateTexture(renderer, SDL_PIXELFORMAT_RGBA32, SDL_TEXTUREACCESS_STREAMING,
                                game.world->Width(), game.world->Height());
  };
  make_texture();

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the player's files
  ImGui::StyleColorsDark();
  ImGui_ImplSDL2_InitForSDLRenderer(window);
  ImGui_ImplSDLRenderer_Init(renderer);
  Panels panels;

  io::Image pixels(game.world->Width(), game.world->Height());
  Pointer pointer;
  bool quit = false;
  using Clock = std::chrono::steady_clock;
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
    // Events.
    SDL_Event ev;
    while (SDL_PollEvent(&ev)) {
      ImGui_ImplSDL2_ProcessEvent(&ev);
      const ImGuiIO& io = ImGui::GetIO();
      switch (ev.type) {
        case SDL_QUIT:
          quit = true;
          break;
        case SDL_KEYDOWN:
          // ctrl+q quits whatever has the keyboard; other keys go to the panels first.
          if (ev.key.keysym.sym == SDLK_q && (ev.key.keysym.mod & KMOD_CTRL))
            quit = true;
          else if (!io.WantCaptureKeyboard)
            HandleKey(game, view, panels, ev.key, quit);
          break;
        case SDL_MOUSEBUTTONDOWN: {
          if (io.WantCaptureMouse) break;  // the mouse belongs to the panels
          if (ev.button.button == SDL_BUTTON_MIDDLE) {
            pointer.panning = true;
            pointer.pan_mx = ev.button.x, pointer.pan_my = ev.button.y;
            break;
          }
          int x, y;
          view.CellAt(ev.button.x, ev.button.y, x, y);
          const bool shift = (SDL_GetModState() & KMOD_SHIFT) != 0;
          PressCanvas(game, pointer, x, y, ev.button.button == SDL_BUTTON_RIGHT, shift);
          break;
        }
        case SDL_MOUSEBUTTONUP: {
          if (ev.button.button == SDL_BUTTON_MIDDLE) {
            pointer.panning = false;
            break;
          }
          int x, y;
          view.CellAt(ev.button.x, ev.button.y, x, y);
          ReleaseCanvas(game, pointer, x, y);
          break;
        }
        case SDL_MOUSEMOTION: {
          if (pointer.panning) {
            view.pan_x += static_cast<float>(ev.motion.x - pointer.pan_mx);
            view.pan_y += static_cast<float>(ev.motion.y - pointer.pan_my);
            pointer.pan_mx = ev.motion.x, pointer.pan_my = ev.motion.y;
          } else if (pointer.down && pointer.tool == Tool::kBrush) {
            // Every motion event extends the stroke: a fast drag is a continuous line.
            int x, y;
            view.CellAt(ev.motion.x, ev.motion.y, x, y);
            if (x != pointer.last_x || y != pointer.last_y) {
              game.StrokeTo(pointer.last_x, pointer.last_y, x, y, pointer.erase);
              pointer.last_x = x, pointer.last_y = y;
            }
          }
          break;
        }
        case SDL_MOUSEWHEEL:
          if (!io.WantCaptureMouse)
            game.brush.radius = std::clamp(game.brush.radius + ev.wheel.y, 0, 64);
          break;
        case SDL_DROPFILE:
          if (ev.drop.file) {
            game.Open(ev.drop.file);
            SDL_free(ev.drop.file);
          }
          break;
        default:
          break;
      }
    }
    if (pixels.width != game.world->Width() || pixels.height != game.world->Height()) {
      pixels = io::Image(game.world->Width(), game.world->Height());
      make_texture();
    }
    take(parts.events);
    const int steps_before = steps;

    // Simulation at its own rate, decoupled from the display.
    const auto now = Clock::now();
    const double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    int due = 0;
    if (!game.paused) {
      if (game.rate <= 0) {
        due = 1;
        for (auto t0 = Clock::now(); Clock::now() - t0 < std::chrono::milliseconds(14);) {
          if (game.player && game.player->Done(*game.world)) break;
          game.Step();
          ++steps;
        }
      } else {
        game.owed = std::min(game.owed + dt * game.rate, 8.0);  // never spiral behind
        due = static_cast<int>(game.owed);
        game.owed -= due;
      }
    }
    due += game.single_steps;
    game.single_steps = 0;
    for (int i = 0; i < due && game.rate > 0; ++i) {
      if (game.player && game.player->Done(*game.world)) break;
      game.Step();
      ++steps;
    }
    if (game.player && game.player->Done(*game.world) && !game.replay_reported) {
      game.player->ApplyDue(*game.world, game.history);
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
    if (view.heat) look.view = render::View::kHeat;
    render::Render(*game.world, pixels.rgba, look);
    take(parts.render);
    SDL_UpdateTexture(texture, nullptr, pixels.rgba.data(), pixels.width * 4);
    take(parts.upload);
    game.render_ms = std::chrono::duration<double, std::milli>(Clock::now() - r0).count();

    ++frames;
    if (now - fps_mark > std::chrono::milliseconds(500)) {
      const double s = std::chrono::duration<double>(now - fps_mark).count();
      game.fps = frames / s, game.steps_per_s = steps / s;
      game.particles = game.world->Particles();
      frames = steps = 0;
      fps_mark = now;
    }

    int win_w, win_h;
    SDL_GetRendererOutputSize(renderer, &win_w, &win_h);
    view.Layout(win_w, win_h, game.world->Width(), game.world->Height());
    int mx, my;
    SDL_GetMouseState(&mx, &my);
    int cx, cy;
    view.CellAt(mx, my, cx, cy);

    ImGui_ImplSDLRenderer_NewFrame();
    ImGui_ImplSDL2_NewFrame();
    ImGui::NewFrame();
    panels.Draw(game, cx, cy, quit);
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
    panels.FrameGif(game, pixels);
    ImGui::Render();
    take(parts.ui);

    SDL_SetRenderDrawColor(renderer, 12, 12, 16, 255);
    SDL_RenderClear(renderer);
    SDL_RenderCopy(renderer, texture, nullptr, &view.rect);
    ImGui_ImplSDLRenderer_RenderDrawData(ImGui::GetDrawData());
    SDL_RenderPresent(renderer);
    // At most about 60 frames a second, whatever the display does: the simulation keeps its
    // own rate, and an idle window does not spin a core.
    if (game.rate > 0) {
      const double spent = std::chrono::duration<double, std::milli>(Clock::now() - now).count();
      if (spent < 15.5) SDL_Delay(static_cast<Uint32>(15.5 - spent));
    }
    take(parts.present);
    if (options.measure_frames > 0 && ++parts.frames >= options.measure_frames) {
      const double seconds = std::chrono::duration<double>(Clock::now() - measure_start).count();
      const double n = parts.frames;
      std::printf(
          "{\"frames\":%d,\"seconds\":%.3f,\"fps\":%.1f,\"steps_per_s\":%.1f,\"width\":%d,"
          "\"height\":%d,\"threads\":%d,\"ms_per_frame\":{\"events\":%.3f,\"step\":%.3f,"
          "\"render\":%.3f,\"upload\":%.3f,\"ui\":%.3f,\"present\":%.3f,\"total\":%.3f}}\n",
          parts.frames, seconds, n / seconds, parts.steps / seconds, game.world->Width(),
          game.world->Height(), options.threads, parts.events / n, parts.step / n, parts.render / n,
          parts.upload / n, parts.ui / n, parts.present / n, 1000.0 * seconds / n);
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
