// `sandfall run`: loads a scene, steps it, and writes a render, the scene, and figures.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <span>

#include "commands.h"
#include "sandfall/creation.h"
#include "sandfall/gif.h"
#include "sandfall/io.h"
#include "sandfall/link.h"
#include "sandfall/render.h"
#include "sandfall/replay.h"
#include "sandfall/save.h"

namespace sandfall::cli {

void AddRun(CLI::App& app, RunOptions& o) {
  // `--out ""` must be an error, not a run that silently writes nothing.
  const CLI::Validator file_name(
      [](std::string& s) { return s.empty() ? "the file name is empty" : std::string(); }, "");
  CLI::App* cmd = app.add_subcommand("run", "Run a scene headless and write what came of it");
  cmd->add_option("SCENE", o.scene,
                  "scene PNG (each pixel a material's exact colour) or a FILE.sand save");
  cmd->add_option("--steps", o.steps,
                  "steps to run (60 steps = 1 s of game time); with --replay, its end by default")
      ->transform(Decimal(0, io::kMaxSteps));
  cmd->add_option("--replay", o.replay,
                  "play a recording of the window's input (sandfall play --record) into its world");
  cmd->add_option("--seed", o.seed, "random seed; the same seed gives the same world")
      ->transform(Decimal(0, UINT64_MAX));
  cmd->add_option("--threads", o.threads, "threads, 0 = one per core; never changes the result")
      ->transform(Decimal(0, 64));
  cmd->add_option("--materials", o.materials, "materials file to use instead of the built-in one");
  CLI::Option* out =
      cmd->add_option("--out", o.out, "write the world as drawn to this PNG")->check(file_name);
  cmd->add_option("--view", o.view,
                  "what --out shows: materials, heat (temperature: " + render::HeatLegendText() +
                      "; its legend in a strip under the world), air (pressure red above the open "
                      "air's, blue "
                      "below, full at +-20, its legend under the world; wind as short lines, "
                      "brightest at their "
                      "far end), or "
                      "electric (pulses yellow, conductors resting after one blue)")
      ->check(CLI::IsMember({"materials", "heat", "air", "electric"}))
      ->needs(out);
  cmd->add_option("--out-scene", o.out_scene, "write the world in scene colours to this PNG")
      ->check(file_name);
  CLI::Option* creation =
      cmd->add_option("--out-creation", o.out_creation,
                      "write a creation to share: a PNG of the world as drawn with the whole "
                      "world inside it, which sandfall opens as the world")
          ->check(file_name);
  cmd->add_option("--title", o.title,
                  "the creation's title (default: its scene's, or the scene file's name)")
      ->needs(creation);
  cmd->add_option("--out-link", o.out_link,
                  "write the world's link text to this file: the page opens PAGE#w=TEXT as the "
                  "world (a world too large for a URL is refused: share a creation)")
      ->check(file_name);
  cmd->add_flag("--stats", o.stats,
                "print one JSON object on stdout: size, steps, seed, hash, counts");
  cmd->add_flag("--no-sleep", o.no_sleep, "update every chunk every step (a check: same result)");
  cmd->add_flag("--no-fast-paths", o.no_fast_paths,
                "update every particle through its rule (a check: same result)");
  cmd->add_flag("--no-bodies", o.no_bodies,
                "no rigid bodies: rigid solids cut loose stay where they are");
  cmd->add_flag("--bodies", o.bodies)->group("");  // the default; kept for older scripts
  cmd->add_option("--save", o.save, "save the world at the end to this FILE.sand")
      ->check(file_name);
  cmd->add_flag("--drop-unknown", o.drop_unknown,
                "loading a save: empty the cells of materials the table lacks, and say how many");
  CLI::Option* gif =
      cmd->add_option("--gif", o.gif, "write a GIF clip of the run to this file")->check(file_name);
  cmd->add_option("--every", o.every, "with --gif: one frame every K steps (default 4)")
      ->transform(Decimal(1, 1000000))
      ->needs(gif);
}

namespace {

/// The most bytes a clip may hold; SANDFALL_TEST_CLIP_LIMIT=N lowers it, for the tests only.
uint64_t ClipLimit() {
  uint64_t limit = io::kMaxGifBytes;
  if (const char* v = std::getenv("SANDFALL_TEST_CLIP_LIMIT")) io::ParseDecimal(v, limit, limit);
  return limit;
}

std::string ToText(const std::vector<uint8_t>& bytes) {
  return std::string(bytes.begin(), bytes.end());
}

/// The file's name without its folder and extension: "demo" for scenes/demo.png.
std::string Stem(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = name.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

void WriteCreation(const RunOptions& o, const World& world, io::CreationInfo info) {
  if (!o.title.empty())
    info.title = o.title;
  else if (info.title.empty())
    info.title = Stem(o.replay.empty() ? o.scene : o.replay).substr(0, io::kMaxTitleBytes);
  io::Image picture(world.Width(), world.Height());
  render::Render(world, picture.rgba);
  io::WriteFileAtomic(o.out_creation, io::EncodeCreation(io::EncodePng(picture), world, info));
}

/// --out: the world as drawn in the view asked for; a view with a legend has it in a strip of
/// its own under the world, so that no cell is hidden by it.
void WriteView(const RunOptions& o, const World& world) {
  render::RenderOptions view;
  if (o.view == "heat") view.view = render::View::kHeat;
  if (o.view == "air") view.view = render::View::kAir;
  if (o.view == "electric") view.view = render::View::kElectric;
  const int w = world.Width(), h = world.Height();
  const int legend = render::HasLegend(view.view) ? render::kLegendRows + 2 : 0;
  io::Image image(w, h + legend);
  const size_t world_bytes = static_cast<size_t>(w) * h * 4;
  render::Render(world, std::span(image.rgba).first(world_bytes), view);
  if (legend > 0) {
    // Two black rows between the world and its legend.
    std::span<uint8_t> under = std::span(image.rgba).subspan(world_bytes);
    for (size_t i = 0; i < under.size(); i += 4) under[i + 3] = 255;
    render::RenderLegend(view.view, w, under.subspan(static_cast<size_t>(w) * 2 * 4));
  }
  io::WritePng(o.out, image);
}

/// The link text, if it fits the page's URL.
void WriteLink(const std::string& path, const World& world) {
  const std::string text = io::EncodeLink(world) + "\n";
  if (text.size() - 1 > io::kLinkTextChars)
    throw io::Error(io::Error::Kind::kInput,
                    path + ": the world's link would be " + std::to_string(text.size() - 1) +
                        " characters, more than a URL of " + std::to_string(io::kLinkUrlChars) +
                        " holds with the page's address (" + std::to_string(io::kLinkTextChars) +
                        "): share it as a creation (--out-creation)");
  io::WriteFileAtomic(path, std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

}  // namespace

int Run(const RunOptions& o) {
  if (!o.out.empty()) CheckWritable(o.out);
  if (!o.out_scene.empty()) CheckWritable(o.out_scene);
  if (!o.gif.empty()) CheckWritable(o.gif);
  if (!o.save.empty()) CheckWritable(o.save);
  if (!o.out_creation.empty()) CheckWritable(o.out_creation);
  if (!o.out_link.empty()) CheckWritable(o.out_link);
  if (o.title.size() > io::kMaxTitleBytes)
    throw UsageError("run: --title is at most " + std::to_string(io::kMaxTitleBytes) + " bytes");
  WorldDef def = DefaultWorldDef();
  def.seed = o.seed;
  def.threads = o.threads;
  def.sleep = !o.no_sleep;
  def.fast_paths = !o.no_fast_paths;
  def.bodies = BodiesFlag("run", o.bodies, o.no_bodies, true);
  def.materials = o.materials.empty() ? io::DefaultMaterials() : io::LoadMaterials(o.materials);
  if (o.replay.empty() && o.scene.empty()) throw UsageError("run: a SCENE or --replay is needed");
  if (!o.replay.empty() && !o.scene.empty())
    throw UsageError("run: give a SCENE or --replay, not both (a replay names its scene)");
  std::unique_ptr<io::ReplayPlayer> player;
  io::History history;
  std::unique_ptr<World> made;
  io::CreationInfo carried;  // what a creation opened as the scene says of itself
  if (!o.materials.empty())
    carried.materials_text = ToText(io::ReadFile(o.materials, io::kMaxCreationMaterialsBytes));
  if (!o.replay.empty()) {
    player = std::make_unique<io::ReplayPlayer>(io::LoadReplay(o.replay, *def.materials));
    made = std::make_unique<World>(io::ReplayWorld(player->replay(), o.replay, def));
  } else {
    if (o.steps < 0) throw UsageError("run: --steps is required");
    int64_t dropped = 0, bodies_dropped = 0;
    io::LoadOptions load;
    load.drop_unknown = o.drop_unknown;
    load.dropped = &dropped;
    load.bodies_dropped = &bodies_dropped;
    load.creation_materials = o.materials.empty();
    load.creation = &carried;
    made = std::make_unique<World>(io::LoadAny(o.scene, def, load));
    if (dropped > 0)
      std::fprintf(stderr, "sandfall: %s: emptied %lld cells of materials the table lacks\n",
                   io::Printable(o.scene).c_str(), static_cast<long long>(dropped));
    if (bodies_dropped > 0)
      std::fprintf(stderr, "sandfall: %s: %s\n", io::Printable(o.scene).c_str(),
                   io::BodiesDropped(bodies_dropped).c_str());
  }
  World& world = *made;
  // A replay ends at its step count, counted from the world's own: a save it began from may
  // already have taken steps.
  const int steps = o.steps >= 0
                        ? o.steps
                        : static_cast<int>(player->replay().end -
                                           std::min(player->replay().end, world.StepCount()));
  // A clip: a frame every K steps, shown for K/60 s (GIF delays are in 1/100 s).
  std::unique_ptr<io::GifWriter> gif;
  io::Image frame;
  const int frames = steps / o.every + 1;
  auto add_frame = [&] {
    render::Render(world, frame.rgba);
    if (!gif->Add(frame, o.every / 60.0))
      throw io::Error(io::Error::Kind::kInput,
                      o.gif + ": the clip is full at frame " + std::to_string(gif->Frames() + 1) +
                          " of " + std::to_string(frames) + " (a clip holds at most " +
                          std::to_string(ClipLimit() >> 20) +
                          " MiB; a larger --every, fewer --steps or a smaller world make it fit)");
  };
  if (!o.gif.empty()) {
    frame = io::Image(world.Width(), world.Height());
    gif = std::make_unique<io::GifWriter>(o.gif, world.Width(), world.Height(),
                                          std::max(2, o.every * 100 / 60), ClipLimit());
    add_frame();
  }

  // Progress on a terminal, once the run has taken more than a second.
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  bool shown = false;
  for (int i = 0; i < steps; ++i) {
    if (player) player->ApplyDue(world, history);
    world.Step();
    if (gif && (i + 1) % o.every == 0) add_frame();
    if (tty && (i & 15) == 15) {
      auto now = std::chrono::steady_clock::now();
      if (now - start > std::chrono::seconds(1) && now - last > std::chrono::milliseconds(250)) {
        std::fprintf(stderr, "\rstep %d of %d (%d%%)", i + 1, steps,
                     static_cast<int>(100.0 * (i + 1) / steps));
        last = now;
        shown = true;
      }
    }
  }
  if (shown) std::fprintf(stderr, "\r%*s\r", 40, "");
  if (player) player->ApplyDue(world, history);
  if (gif) gif->Finish();

  if (!o.out.empty()) WriteView(o, world);
  if (!o.out_scene.empty()) io::WritePng(o.out_scene, io::SceneImage(world));
  if (!o.save.empty()) io::SaveWorld(o.save, world);
  if (!o.out_creation.empty()) WriteCreation(o, world, carried);
  if (!o.out_link.empty()) WriteLink(o.out_link, world);
  if (o.stats) std::cout << io::StatsJson(world) << "\n";
  return 0;
}

}  // namespace sandfall::cli
