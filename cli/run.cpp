// `sandfall run`: loads a scene, steps it, and writes a render, the scene, and figures.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "sandfall/io.h"
#include "sandfall/render.h"

namespace sandfall::cli {

void AddRun(CLI::App& app, RunOptions& o) {
  // `--out ""` must be an error, not a run that silently writes nothing.
  const CLI::Validator file_name(
      [](std::string& s) { return s.empty() ? "the file name is empty" : std::string(); }, "");
  CLI::App* cmd = app.add_subcommand("run", "Run a scene headless and write what came of it");
  cmd->add_option("SCENE", o.scene, "scene PNG: each pixel a material's exact colour")->required();
  cmd->add_option("--steps", o.steps, "steps to run (60 steps = 1 s of game time)")
      ->required()
      ->check(CLI::Range(0, 100000000));
  cmd->add_option("--seed", o.seed, "random seed; the same seed gives the same world");
  cmd->add_option("--threads", o.threads, "threads, 0 = one per core; never changes the result")
      ->check(CLI::Range(0, 64));
  cmd->add_option("--materials", o.materials, "materials file to use instead of the built-in one");
  cmd->add_option("--out", o.out, "write the world as drawn to this PNG")->check(file_name);
  cmd->add_option("--out-scene", o.out_scene, "write the world in scene colours to this PNG")
      ->check(file_name);
  cmd->add_flag("--stats", o.stats,
                "print one JSON object on stdout: size, steps, seed, hash, counts");
  cmd->add_flag("--no-sleep", o.no_sleep, "update every chunk every step (a check: same result)");
}

std::string HexHash(uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

int Run(const RunOptions& o) {
  if (!o.out.empty()) CheckWritable(o.out);
  if (!o.out_scene.empty()) CheckWritable(o.out_scene);
  WorldDef def = DefaultWorldDef();
  def.seed = o.seed;
  def.threads = o.threads;
  def.sleep = !o.no_sleep;
  def.materials = o.materials.empty() ? io::DefaultMaterials() : io::LoadMaterials(o.materials);
  World world = io::LoadScene(o.scene, def);

  // Progress on a terminal, once the run has taken more than a second.
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  bool shown = false;
  for (int i = 0; i < o.steps; ++i) {
    world.Step();
    if (tty && (i & 15) == 15) {
      auto now = std::chrono::steady_clock::now();
      if (now - start > std::chrono::seconds(1) && now - last > std::chrono::milliseconds(250)) {
        std::fprintf(stderr, "\rstep %d of %d (%d%%)", i + 1, o.steps,
                     static_cast<int>(100.0 * (i + 1) / o.steps));
        last = now;
        shown = true;
      }
    }
  }
  if (shown) std::fprintf(stderr, "\r%*s\r", 40, "");

  if (!o.out.empty()) {
    io::Image image(world.Width(), world.Height());
    render::Render(world, image.rgba);
    io::WritePng(o.out, image);
  }
  if (!o.out_scene.empty()) io::WritePng(o.out_scene, io::SceneImage(world));
  if (o.stats) {
    nlohmann::ordered_json j;
    j["width"] = world.Width();
    j["height"] = world.Height();
    j["steps"] = world.StepCount();
    j["seed"] = world.Seed();
    j["hash"] = HexHash(world.Hash());
    nlohmann::ordered_json counts = nlohmann::ordered_json::object();
    std::vector<int64_t> n = world.Counts();
    for (int id = 0; id < world.Materials().Size(); ++id)
      counts[world.Materials().Def(id).name] = n[static_cast<size_t>(id)];
    j["counts"] = counts;
    std::cout << j.dump() << "\n";
  }
  return 0;
}

}  // namespace sandfall::cli
