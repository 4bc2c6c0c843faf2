// Replays: their text format, playing them into a world, and the bounds on what they ask.
#include "sandfall/replay.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <set>
#include <sstream>

#include "replay_events.h"
#include "sandfall/io.h"
#include "sandfall/save.h"

namespace sandfall::io {

// [SECTION] The text format

bool ReplayEvent::operator==(const ReplayEvent& o) const {
  return step == o.step && type == o.type && material == o.material && x0 == o.x0 && y0 == o.y0 &&
         x1 == o.x1 && y1 == o.y1 && brush.radius == o.brush.radius &&
         brush.square == o.brush.square && brush.density == o.brush.density &&
         brush.only_over == o.brush.only_over && brush.direction == o.brush.direction &&
         wind_x == o.wind_x && wind_y == o.wind_y;
}

namespace {

using detail::LineReader;

/// The first line: `sandfall-replay 1`.
void ReadHeader(const LineReader& in) {
  if (in.Word(0) != "sandfall-replay")
    in.Fail("not a sandfall replay (it must begin \"sandfall-replay 1\")");
  if (in.Int(1, 0, 1000, "version") != 1) in.Fail("unknown replay version " + in.Word(1));
  in.End(2);
}

/// Reads a line that says what the world is (its scene or size, seed or bodies), at line
/// `number`; false if the line is not one. `said` holds what earlier lines said.
bool ReadWorldLine(const LineReader& in, int number, Replay& r, std::set<std::string>& said) {
  const std::string& head = in.Word(0);
  if (head != "scene" && head != "size" && head != "seed" && head != "bodies") return false;
  // Said once, before what is done to the world: a second line, or one among the events, would
  // change it under them.
  if (!r.events.empty())
    in.Fail("\"" + head + "\" must come before the events (line " +
            std::to_string(r.events.front().line) + " is the first)");
  const bool size = head == "size" || head == "scene";  // the same question
  if (!said.insert(size ? "scene" : head).second)
    in.Fail(size ? "the world's scene or size is said twice" : "\"" + head + "\" is said twice");
  if (head == "scene") {
    r.scene = in.Word(1);
    r.scene_line = number;
    in.End(2);
  } else if (head == "size") {
    r.width = static_cast<int>(in.Int(1, 1, kMaxWorldSide, "width"));
    r.height = static_cast<int>(in.Int(2, 1, kMaxWorldSide, "height"));
    in.End(3);
  } else if (head == "seed") {
    r.seed = in.Seed(1);
    r.seed_line = number;
    in.End(2);
  } else {
    if (in.Word(1) != "on" && in.Word(1) != "off")
      in.Fail("bodies must be on or off, not \"" + in.Word(1) + "\"");
    r.bodies = in.Word(1) == "on";
    in.End(2);
  }
  return true;
}

/// The `end` line: the step count at the end of the recording.
void ReadEnd(const LineReader& in, Replay& r) {
  r.end = in.Steps(1, "end");
  if (!r.events.empty() && r.end < r.events.back().step)
    in.Fail("end " + in.Word(1) + " comes before the last event");
  in.End(2);
}

/// An event's line, `STEP WORD FIELD...`, at line `number`, after the events of `r`.
ReplayEvent ReadEvent(const LineReader& in, int number, const Replay& r) {
  ReplayEvent e;
  e.line = number;
  e.step = in.Steps(0, "step");
  if (!r.events.empty() && e.step < r.events.back().step)
    in.Fail("events must come in the order of their steps");
  const detail::ReplayEventForm* form = detail::FindReplayEventForm(in.Word(1));
  if (form == nullptr) in.Fail("unknown event \"" + in.Word(1) + "\"");
  e.type = form->type;
  detail::ReadReplayFields(in, 2, e);
  return e;
}

}  // namespace

Replay ParseReplay(std::string_view text, const std::string& name, const MaterialTable& table) {
  if (text.size() > kMaxReplayBytes)
    throw Error(Error::Kind::kInput, name + ": replay is larger than 64 MiB");
  Replay r;
  bool header = false, ended = false;
  std::set<std::string> said;  // the lines of the world's description given
  int number = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) eol = text.size();
    std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++number;
    if (const size_t hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    const LineReader in(name, number, line, table);
    if (in.Size() == 0) continue;
    if (!header) {
      ReadHeader(in);
      header = true;
    } else if (ended) {
      in.Fail("nothing may follow \"end\"");
    } else if (in.Word(0) == "end") {
      ReadEnd(in, r);
      ended = true;
    } else if (!ReadWorldLine(in, number, r, said)) {
      r.events.push_back(ReadEvent(in, number, r));
    }
  }
  if (!header) throw Error(Error::Kind::kInput, name + ": empty replay");
  if (!ended)
    throw Error(Error::Kind::kInput, name + ": the replay has no \"end\" line (cut short?)");
  return r;
}

std::string FormatReplay(const Replay& r, const MaterialTable& table) {
  std::ostringstream out;
  out << "sandfall-replay 1\n";
  if (!r.scene.empty())
    out << "scene " << r.scene << "\n";
  else
    out << "size " << r.width << " " << r.height << "\n";
  out << "seed " << r.seed << "\n";
  if (r.bodies) out << "bodies " << (*r.bodies ? "on" : "off") << "\n";
  for (const ReplayEvent& e : r.events) {
    out << e.step << " " << detail::ReplayEventFormOf(e.type).word;
    detail::WriteReplayFields(out, e, table);
    out << "\n";
  }
  out << "end " << r.end << "\n";
  return out.str();
}

Replay LoadReplay(const std::string& path, const MaterialTable& table) {
  std::vector<uint8_t> bytes = ReadFile(path, kMaxReplayBytes);
  return ParseReplay(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                     path, table);
}

void SaveReplay(const std::string& path, const Replay& replay, const MaterialTable& table) {
  const std::string text = FormatReplay(replay, table);
  WriteFileAtomic(path, std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

// [SECTION] Playing

namespace {

/// Sparks along a stroke: dabs of the brush from (x0, y0) to (x1, y1), half a radius apart,
/// so that the band the brush sweeps is covered.
void SparkAlong(World& world, const ReplayEvent& e) {
  const int64_t dx = int64_t{e.x1} - e.x0, dy = int64_t{e.y1} - e.y0;
  const int64_t gap = std::max(1, e.brush.radius / 2);
  const int64_t dabs = (std::max(std::abs(dx), std::abs(dy)) + gap - 1) / gap;
  for (int64_t i = 0; i <= dabs; ++i) {
    const int64_t x = dabs == 0 ? e.x0 : e.x0 + (dx * i + (dx >= 0 ? dabs : -dabs) / 2) / dabs;
    const int64_t y = dabs == 0 ? e.y0 : e.y0 + (dy * i + (dy >= 0 ? dabs : -dabs) / 2) / dabs;
    world.Spark(static_cast<int>(x), static_cast<int>(y), e.brush);
  }
}

/// Blows the event's wind into each air cell whose middle lies within its radius (and half an
/// air cell) of the stroke, once: a long fast drag gives no more wind to a place than a short one.
void BlowAlong(World& world, const ReplayEvent& e) {
  const int64_t r = e.brush.radius;
  const int64_t x0 = std::max<int64_t>(0, std::min(e.x0, e.x1) - r);
  const int64_t x1 = std::min<int64_t>(world.Width() - 1, std::max(e.x0, e.x1) + r);
  const int64_t y0 = std::max<int64_t>(0, std::min(e.y0, e.y1) - r);
  const int64_t y1 = std::min<int64_t>(world.Height() - 1, std::max(e.y0, e.y1) + r);
  if (x1 < x0 || y1 < y0) return;
  const double ax = e.x0 + 0.5, ay = e.y0 + 0.5;  // cells' middles
  const double sx = static_cast<double>(e.x1) - e.x0, sy = static_cast<double>(e.y1) - e.y0;
  const double length2 = sx * sx + sy * sy;
  const double reach = static_cast<double>(r) + kAirCell / 2.0;
  for (int64_t cy = y0 / kAirCell * kAirCell; cy <= y1; cy += kAirCell)
    for (int64_t cx = x0 / kAirCell * kAirCell; cx <= x1; cx += kAirCell) {
      const double px = static_cast<double>(cx) + kAirCell / 2.0 - ax;
      const double py = static_cast<double>(cy) + kAirCell / 2.0 - ay;
      const double t = length2 > 0 ? std::clamp((px * sx + py * sy) / length2, 0.0, 1.0) : 0.0;
      const double ex = px - t * sx, ey = py - t * sy;
      if (ex * ex + ey * ey > reach * reach) continue;
      world.Blow(static_cast<int>(cx), static_cast<int>(cy), e.wind_x, e.wind_y, 0);
    }
}

}  // namespace

void Apply(World& world, History& history, const ReplayEvent& e) {
  switch (e.type) {
    case ReplayEvent::Type::kBegin:
      history.Push(world);
      break;
    case ReplayEvent::Type::kLine:
      world.PaintLine(e.x0, e.y0, e.x1, e.y1, e.material, e.brush);
      break;
    case ReplayEvent::Type::kRect:
      history.Push(world);
      world.PaintRect(e.x0, e.y0, e.x1, e.y1, e.material, e.brush);
      break;
    case ReplayEvent::Type::kFill:
      history.Push(world);
      world.Fill(e.x0, e.y0, e.material);
      break;
    case ReplayEvent::Type::kClear:
      history.Push(world);
      world.Clear();
      break;
    case ReplayEvent::Type::kUndo:
      history.Undo(world);
      break;
    case ReplayEvent::Type::kRedo:
      history.Redo(world);
      break;
    case ReplayEvent::Type::kBlow:
      BlowAlong(world, e);
      break;
    case ReplayEvent::Type::kSpark:
      SparkAlong(world, e);
      break;
    case ReplayEvent::Type::kBody: {
      Brush loose = e.brush;
      loose.body = true;
      world.PaintLine(e.x0, e.y0, e.x1, e.y1, e.material, loose);
      break;
    }
  }
}

void ReplayPlayer::ApplyDue(World& world, History& history) {
  while (next_ < replay_.events.size() && replay_.events[next_].step <= world.StepCount())
    Apply(world, history, replay_.events[next_++]);
}

void ReplayPlayer::PlayToEnd(World& world, History& history) {
  while (!Done(world)) {
    ApplyDue(world, history);
    world.Step();
  }
  ApplyDue(world, history);
}

// [SECTION] Bounds

/// What making a rigid body costs a cell of it, in cells painted: 64 bodies of 3969 cells took
/// 0.05 s to paint and 0.6 s to make (their outlines traced, and each one's shapes in Box2D).
constexpr uint64_t kBodyCellWork = 16;

uint64_t ReplayWork(const ReplayEvent& e, int width, int height) {
  const uint64_t cells = static_cast<uint64_t>(width) * static_cast<uint64_t>(height);
  // The part of a box that lies in the world, in cells.
  auto clipped = [&](int64_t x0, int64_t y0, int64_t x1, int64_t y1) -> uint64_t {
    x0 = std::max<int64_t>(x0, 0), y0 = std::max<int64_t>(y0, 0);
    x1 = std::min<int64_t>(x1, width - 1), y1 = std::min<int64_t>(y1, height - 1);
    return x1 < x0 || y1 < y0 ? 0 : static_cast<uint64_t>((x1 - x0 + 1) * (y1 - y0 + 1));
  };
  switch (e.type) {
    case ReplayEvent::Type::kBegin:
      return cells;  // a snapshot
    case ReplayEvent::Type::kLine:
    case ReplayEvent::Type::kBody: {
      // The brush swept along the line covers at most its own square at one end and a band of
      // its width along the rest; each row also costs a little to find.
      const int64_t r = e.brush.radius, side = 2 * r + 1;
      const int64_t dx = std::abs(int64_t{e.x1} - e.x0), dy = std::abs(int64_t{e.y1} - e.y0);
      const uint64_t swept = static_cast<uint64_t>(side * side + (dx + dy) * side);
      const int64_t x0 = std::min(e.x0, e.x1) - r, x1 = std::max(e.x0, e.x1) + r;
      const int64_t y0 = std::min(e.y0, e.y1) - r, y1 = std::max(e.y0, e.y1) + r;
      const uint64_t painted = std::min(swept, clipped(x0, y0, x1, y1));
      if (e.type == ReplayEvent::Type::kLine) return painted + static_cast<uint64_t>(height);
      // The bodies made of them at the next step: no more cells than a stroke's bodies can
      // hold, each costing as much as painting kBodyCellWork cells.
      const uint64_t most = uint64_t{kMaxBodies} * kMaxBodyCells;
      return painted + std::min(painted, most) * kBodyCellWork + static_cast<uint64_t>(height);
    }
    case ReplayEvent::Type::kBlow: {
      // One look at each air cell of the box around the stroke.
      const int64_t r = e.brush.radius;
      const uint64_t box = clipped(std::min(e.x0, e.x1) - r, std::min(e.y0, e.y1) - r,
                                   std::max(e.x0, e.x1) + r, std::max(e.y0, e.y1) + r);
      return box / (kAirCell * kAirCell) + 1;
    }
    case ReplayEvent::Type::kSpark: {
      // Dabs half a radius apart, each at most its square (or the part of the world near it).
      const int64_t r = e.brush.radius, side = 2 * r + 1, gap = std::max<int64_t>(1, r / 2);
      const int64_t dx = std::abs(int64_t{e.x1} - e.x0), dy = std::abs(int64_t{e.y1} - e.y0);
      const uint64_t dabs = static_cast<uint64_t>((std::max(dx, dy) + gap - 1) / gap + 1);
      const uint64_t box = clipped(std::min(e.x0, e.x1) - r, std::min(e.y0, e.y1) - r,
                                   std::max(e.x0, e.x1) + r, std::max(e.y0, e.y1) + r);
      return dabs * std::min(static_cast<uint64_t>(side * side), box) + dabs;
    }
    case ReplayEvent::Type::kRect:
      return cells + clipped(std::min(e.x0, e.x1), std::min(e.y0, e.y1), std::max(e.x0, e.x1),
                             std::max(e.y0, e.y1));
    case ReplayEvent::Type::kFill:
    case ReplayEvent::Type::kClear:
    case ReplayEvent::Type::kUndo:
    case ReplayEvent::Type::kRedo:
      return 2 * cells;  // a snapshot, and the world gone over or put back
  }
  return cells;
}

void CheckReplayWork(const Replay& replay, int width, int height, const std::string& name) {
  uint64_t work = 0;
  for (const ReplayEvent& e : replay.events) {
    work += ReplayWork(e, width, height);
    if (work > kMaxReplayWork)
      throw Error(Error::Kind::kInput,
                  name + ":" + std::to_string(e.line) + ": the replay asks for too much work: by " +
                      "this line, more than " + std::to_string(kMaxReplayWork) +
                      " cells painted, filled or kept for undo in its " + std::to_string(width) +
                      "x" + std::to_string(height) + " world");
  }
}

void CheckReplaySeed(const Replay& replay, const World& scene, const std::string& name) {
  if (replay.seed_line == 0 || scene.Seed() == replay.seed) return;
  throw Error(Error::Kind::kInput, name + ":" + std::to_string(replay.seed_line) + ": seed " +
                                       std::to_string(replay.seed) +
                                       " is not the seed of its scene " + replay.scene + " (" +
                                       std::to_string(scene.Seed()) +
                                       "): a replay of a save goes on with the save's seed");
}

World ReplayWorld(const Replay& replay, const std::string& replay_path, WorldDef def) {
  def.seed = replay.seed;
  if (replay.bodies) def.bodies = *replay.bodies;
  if (replay.scene.empty()) {
    def.width = replay.width;
    def.height = replay.height;
    CheckReplayWork(replay, def.width, def.height, replay_path);
    return World(def);
  }
  std::string path = replay.scene;
  if (path[0] != '/' && ::access(path.c_str(), R_OK) != 0) {
    const size_t slash = replay_path.find_last_of('/');
    if (slash != std::string::npos) path = replay_path.substr(0, slash + 1) + path;
  }
  World world = [&] {
    try {
      return LoadAny(path, def);  // a scene PNG, or a save the window began from
    } catch (const Error& e) {
      throw Error(e.kind,
                  replay_path + ":" + std::to_string(replay.scene_line) + ": scene: " + e.what());
    }
  }();
  CheckReplaySeed(replay, world, replay_path);
  CheckReplayWork(replay, world.Width(), world.Height(), replay_path);
  return world;
}

}  // namespace sandfall::io
