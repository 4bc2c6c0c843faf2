// `sandfall play` (and `sandfall` alone): opens the game window.
#include "commands.h"
#include "sandfall/app.h"

namespace sandfall::cli {

void AddPlay(CLI::App& app, PlayCliOptions& o) {
  CLI::App* cmd = app.add_subcommand("play", "Open the game window (what `sandfall` alone does)");
  cmd->add_option("SCENE", o.scene, "a scene PNG to open");
  cmd->add_option("--size", o.size, "size of an empty world, WxH (default 600x600)");
  cmd->add_option("--seed", o.seed, "random seed")->transform(Decimal(0, UINT64_MAX));
  cmd->add_option("--threads", o.threads, "threads, 0 = one per core")->transform(Decimal(0, 64));
  cmd->add_option("--materials", o.materials, "materials file instead of the built-in one");
  cmd->add_option("--replay", o.replay, "play a recording of input (from --record) in the window");
  cmd->add_option("--record", o.record, "write a recording of the input to this file on exit");
  cmd->add_option("--rate", o.rate, "steps per second, 1..240, or 0 for as fast as it goes")
      ->transform(Decimal(0, 240));
  cmd->add_flag("--stats", o.stats, "when a replay ends, print the world's figures as JSON");
  cmd->add_flag("--quit-at-end", o.quit_at_end, "close the window when the replay ends");
  cmd->add_flag("--mute", o.mute, "no sound this time (m turns it on)");
  // The window's worlds have bodies as the engine's WorldDef does by default, so that a world
  // played here and one run headless are the same kind of world.
  const std::string otherwise = DefaultWorldDef().bodies ? "on" : "off";
  cmd->add_flag("--bodies", o.bodies,
                "rigid bodies on (the body brush, d, needs them; default " + otherwise +
                    "): solids cut loose fall (docs/bodies.md)");
  cmd->add_flag("--no-bodies", o.no_bodies, "rigid bodies off (default " + otherwise + ")");
}

int Play(const PlayCliOptions& o) {
  app::PlayOptions p;
  p.scene = o.scene;
  if (!o.size.empty()) {
    if (!o.scene.empty()) throw UsageError("play: --size goes with an empty world, not a SCENE");
    ParseSize(o.size, p.width, p.height);
  }
  if (!o.replay.empty() && !o.scene.empty())
    throw UsageError("play: give a SCENE or --replay, not both (a replay names its scene)");
  if (!o.record.empty()) CheckWritable(o.record);
  // Before the window opens: a file that is not there is bad input (exit 2), with or without
  // a display.
  for (const std::string* file : {&o.scene, &o.materials, &o.replay})
    if (!file->empty()) CheckReadable(*file);
  p.seed = o.seed;
  p.threads = o.threads;
  p.materials = o.materials;
  p.replay = o.replay;
  p.record = o.record;
  p.rate = o.rate;
  p.stats = o.stats;
  p.quit_at_end = o.quit_at_end;
  p.mute = o.mute;
  p.bodies = BodiesFlag("play", o.bodies, o.no_bodies, DefaultWorldDef().bodies);
  // A replay plays as it was recorded, whatever the player's settings, and leaves them alone.
  p.settings = o.replay.empty();
  return app::Play(p);
}

}  // namespace sandfall::cli
