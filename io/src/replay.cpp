// Undo history (zstd-compressed snapshots) and the replay text format.
#include "sandfall/replay.h"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <set>
#include <sstream>

#include "packing.h"
#include "sandfall/io.h"
#include "sandfall/save.h"

namespace sandfall::io {

// [SECTION] History
//
// A snapshot is compressed as it is read from the world, row by row, and kept in a buffer of
// its own size: no copy of the world and no buffer of zstd's worst case stay allocated, and
// the bound counts the bytes the snapshots really hold.

namespace {

[[noreturn]] void UndoFailed(const char* what) {
  throw Error(Error::Kind::kSystem, std::string("undo: ") + what);
}

}  // namespace

History::History(int max_steps, size_t max_bytes) : max_steps_(max_steps), max_bytes_(max_bytes) {}

size_t History::Bytes() const {
  size_t n = 0;
  for (const auto& s : undo_) n += s.capacity();
  for (const auto& s : redo_) n += s.capacity();
  return n;
}

// A snapshot: every layer of the world (the cells, the temperatures, ...), compressed together.
std::vector<uint8_t> History::Snapshot(const World& world) const {
  const std::vector<LayerView> layers = world.Layers();
  // After the layers, the rigid bodies as a save's bodies section keeps them, after its size.
  const std::vector<uint8_t> bodies = EncodeBodies(world);
  uint8_t bodies_size[8];
  for (int b = 0; b < 8; ++b)
    bodies_size[b] = static_cast<uint8_t>(uint64_t{bodies.size()} >> (8 * b));
  size_t total = sizeof bodies_size + bodies.size();
  for (const LayerView& l : layers) total += l.Row(0).size() * static_cast<size_t>(l.height);
  std::vector<uint8_t> out;
  detail::Packer packer(out, total, 1, false,
                        [](const std::string&) { UndoFailed("compression failed"); });
  for (const LayerView& l : layers)
    for (int y = 0; y < l.height; ++y) packer.Put(l.Row(y).data(), l.Row(y).size());
  packer.Put(bodies_size, sizeof bodies_size);
  packer.Put(bodies.data(), bodies.size());
  packer.End();
  return std::vector<uint8_t>(out.begin(), out.end());
}

void History::Load(World& world, const std::vector<uint8_t>& snapshot) const {
  const std::vector<LayerView> layers = world.Layers();
  std::vector<std::vector<uint8_t>> contents;
  detail::Unpacker unpacker(
      snapshot, [](const std::string&) { UndoFailed("a snapshot does not fit this world"); });
  for (const LayerView& l : layers) {
    contents.emplace_back(l.Row(0).size() * static_cast<size_t>(l.height));
    unpacker.Read(contents.back().data(), contents.back().size());
  }
  uint8_t bodies_size[8];
  unpacker.Read(bodies_size, sizeof bodies_size);
  uint64_t size = 0;
  for (int b = 0; b < 8; ++b) size |= uint64_t{bodies_size[b]} << (8 * b);
  const uint64_t cells = static_cast<uint64_t>(world.Width()) * world.Height();
  if (size > MaxBodiesBytes(cells)) UndoFailed("a snapshot does not fit this world");
  std::vector<uint8_t> bodies(static_cast<size_t>(size));
  unpacker.Read(bodies.data(), bodies.size());
  unpacker.End();
  for (size_t i = 0; i < layers.size(); ++i) world.RestoreLayer(layers[i].name, contents[i]);
  world.RestoreBodies(DecodeBodies(bodies, "an undo snapshot", cells));
}

// Over the bound, the oldest undo steps go first, then the redo steps furthest away.
void History::Trim() {
  auto over = [&] { return static_cast<int>(undo_.size()) > max_steps_ || Bytes() > max_bytes_; };
  while (!undo_.empty() && over()) undo_.erase(undo_.begin());
  while (!redo_.empty() && Bytes() > max_bytes_) redo_.erase(redo_.begin());
}

void History::Push(const World& world) {
  undo_.push_back(Snapshot(world));
  redo_.clear();
  Trim();
}

bool History::Undo(World& world) {
  if (undo_.empty()) return false;
  std::vector<uint8_t> now = Snapshot(world);
  Load(world, undo_.back());
  undo_.pop_back();
  redo_.push_back(std::move(now));
  Trim();
  return true;
}

bool History::Redo(World& world) {
  if (redo_.empty()) return false;
  std::vector<uint8_t> now = Snapshot(world);
  Load(world, redo_.back());
  redo_.pop_back();
  undo_.push_back(std::move(now));
  Trim();
  return true;
}

// [SECTION] Replays

bool ReplayEvent::operator==(const ReplayEvent& o) const {
  return step == o.step && type == o.type && material == o.material && x0 == o.x0 && y0 == o.y0 &&
         x1 == o.x1 && y1 == o.y1 && brush.radius == o.brush.radius &&
         brush.square == o.brush.square && brush.density == o.brush.density &&
         brush.only_over == o.brush.only_over && brush.direction == o.brush.direction &&
         wind_x == o.wind_x && wind_y == o.wind_y;
}

namespace {

constexpr int kMaxCoordinate = kMaxReplayCoordinate;
constexpr int kMaxRadius = kMaxReplayRadius;

struct Kind {
  ReplayEvent::Type type;
  const char* word;
};
constexpr Kind kKinds[] = {
    {ReplayEvent::Type::kBegin, "begin"}, {ReplayEvent::Type::kLine, "line"},
    {ReplayEvent::Type::kRect, "rect"},   {ReplayEvent::Type::kFill, "fill"},
    {ReplayEvent::Type::kClear, "clear"}, {ReplayEvent::Type::kUndo, "undo"},
    {ReplayEvent::Type::kRedo, "redo"},   {ReplayEvent::Type::kBlow, "blow"},
    {ReplayEvent::Type::kSpark, "spark"}, {ReplayEvent::Type::kBody, "body"}};

/// Whether `w` is a plain decimal: digits with at most one point, and with `sign`, a leading
/// minus allowed (no plus, exponent or hex).
bool PlainDecimal(const std::string& w, bool sign) {
  const size_t from = sign && !w.empty() && w[0] == '-' ? 1 : 0;
  const std::string_view digits = std::string_view(w).substr(from);
  return !digits.empty() && digits != "." && std::all_of(digits.begin(), digits.end(), [](char ch) {
    return (ch >= '0' && ch <= '9') || ch == '.';
  }) && std::count(digits.begin(), digits.end(), '.') <= 1;
}

/// The shortest plain decimal that reads back as exactly `v` (a wind, written for replays).
std::string ExactDecimal(float v) {
  char buf[96];
  for (int digits = 0; digits <= 60; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*f", digits, static_cast<double>(v));
    if (std::strtof(buf, nullptr) == v) break;
  }
  return std::string(buf[0] == '-' && std::strtof(buf, nullptr) == 0.0f ? buf + 1 : buf);
}

class LineReader {
 public:
  LineReader(const std::string& name, int line, std::string_view text, const MaterialTable& t)
      : name_(name), line_(line), t_(t) {
    std::string word;
    std::istringstream in{std::string(text)};
    while (in >> word) words_.push_back(word);
  }
  [[noreturn]] void Fail(const std::string& what) const {
    throw Error(Error::Kind::kInput, name_ + ":" + std::to_string(line_) + ": " + what);
  }
  size_t Size() const { return words_.size(); }
  const std::string& Word(size_t i) const {
    if (i >= words_.size()) Fail("the line ends too soon");
    return words_[i];
  }
  int64_t Int(size_t i, int64_t lo, int64_t hi, const char* what) const {
    const std::string& w = Word(i);
    int64_t v = 0;
    auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec != std::errc() || end != w.data() + w.size())
      Fail(std::string(what) + " \"" + w + "\" is not a whole number");
    if (v < lo || v > hi) Fail(std::string(what) + " " + w + " is out of range");
    return v;
  }
  uint64_t Steps(size_t i, const char* what) const {
    const std::string& w = Word(i);
    uint64_t v = 0;
    if (!IsDecimal(w)) Fail(std::string(what) + " \"" + w + "\" is not a step count");
    if (!ParseDecimal(w, kMaxSteps, v))
      Fail(std::string(what) + " " + w + " is more than " + std::to_string(kMaxSteps) +
           " steps (the most a run takes)");
    return v;
  }
  uint64_t Seed(size_t i) const {
    const std::string& w = Word(i);
    uint64_t v = 0;
    if (!IsDecimal(w)) Fail("seed \"" + w + "\" is not a whole number");
    if (!ParseDecimal(w, UINT64_MAX, v)) Fail("seed " + w + " is more than 2^64 - 1");
    return v;
  }
  float Unit(size_t i, const char* what) const {
    const std::string& w = Word(i);
    // Plain decimals only (digits with at most one point: no sign, exponent or hex), checked
    // here, then read by strtof in the C locale the program runs in. (Not from_chars: the
    // libc++ of the web build has no floating-point from_chars.)
    const float v = PlainDecimal(w, false) ? std::strtof(w.c_str(), nullptr) : -1.0f;
    if (!(v >= 0.0f && v <= 1.0f))
      Fail(std::string(what) + " \"" + w + "\" must be a number from 0 to 1");
    return v;
  }
  /// A wind, cells per step: a plain decimal that may be negative, within +-kMaxReplayWind.
  float Wind(size_t i, const char* what) const {
    const std::string& w = Word(i);
    const float v = PlainDecimal(w, true) ? std::strtof(w.c_str(), nullptr) : 2 * kMaxReplayWind;
    if (!(v >= -kMaxReplayWind && v <= kMaxReplayWind))
      Fail(std::string(what) + " \"" + w + "\" must be a number from -16 to 16 (cells per step)");
    return v;
  }
  bool Square(size_t i) const {
    if (Word(i) != "round" && Word(i) != "square") Fail("the shape must be round or square");
    return Word(i) == "square";
  }
  int Material(size_t i) const {
    const int id = t_.Find(Word(i));
    if (id < 0) Fail("unknown material \"" + Word(i) + "\"");
    return id;
  }
  int Over(size_t i) const { return Word(i) == "any" ? -1 : Material(i); }
  /// The way a fan painted blows, if the line goes on to name it (up when it does not).
  int Direction(size_t i) const {
    if (i >= words_.size()) return 0;
    for (int d = 0; d < 8; ++d)
      if (Word(i) == kDirectionNames[d]) return d;
    Fail("the direction \"" + Word(i) +
         "\" must be up, up-right, right, down-right, down, down-left, left or up-left");
  }
  void End(size_t n) const {
    if (words_.size() > n) Fail("unexpected \"" + words_[n] + "\" at the end of the line");
  }

 private:
  const std::string& name_;
  int line_;
  const MaterialTable& t_;
  std::vector<std::string> words_;
};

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
    LineReader in(name, number, line, table);
    if (in.Size() == 0) continue;
    const std::string& head = in.Word(0);
    if (!header) {
      if (head != "sandfall-replay")
        in.Fail("not a sandfall replay (it must begin \"sandfall-replay 1\")");
      if (in.Int(1, 0, 1000, "version") != 1) in.Fail("unknown replay version " + in.Word(1));
      in.End(2);
      header = true;
      continue;
    }
    if (ended) in.Fail("nothing may follow \"end\"");
    // What the world is (its scene or size, seed and bodies) is said once, before what is done
    // to it: a second line, or one among the events, would change it under them.
    if (head == "scene" || head == "size" || head == "seed" || head == "bodies") {
      if (!r.events.empty())
        in.Fail("\"" + head + "\" must come before the events (line " +
                std::to_string(r.events.front().line) + " is the first)");
      const bool size = head == "size" || head == "scene";  // the same question
      if (!said.insert(size ? "scene" : head).second)
        in.Fail(size ? "the world's scene or size is said twice"
                     : "\"" + head + "\" is said twice");
    }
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
    } else if (head == "bodies") {
      if (in.Word(1) != "on" && in.Word(1) != "off")
        in.Fail("bodies must be on or off, not \"" + in.Word(1) + "\"");
      r.bodies = in.Word(1) == "on";
      in.End(2);
    } else if (head == "end") {
      r.end = in.Steps(1, "end");
      if (!r.events.empty() && r.end < r.events.back().step)
        in.Fail("end " + in.Word(1) + " comes before the last event");
      in.End(2);
      ended = true;
    } else {
      ReplayEvent e;
      e.line = number;
      e.step = in.Steps(0, "step");
      if (!r.events.empty() && e.step < r.events.back().step)
        in.Fail("events must come in the order of their steps");
      const std::string& word = in.Word(1);
      bool known = false;
      for (const Kind& k : kKinds)
        if (word == k.word) e.type = k.type, known = true;
      if (!known) in.Fail("unknown event \"" + word + "\"");
      auto coords = [&](size_t i, int& x, int& y) {
        x = static_cast<int>(in.Int(i, -kMaxCoordinate, kMaxCoordinate, "x"));
        y = static_cast<int>(in.Int(i + 1, -kMaxCoordinate, kMaxCoordinate, "y"));
      };
      switch (e.type) {
        case ReplayEvent::Type::kLine:
        case ReplayEvent::Type::kBody:
          e.material = in.Material(2);
          coords(3, e.x0, e.y0);
          coords(5, e.x1, e.y1);
          e.brush.radius = static_cast<int>(in.Int(7, 0, kMaxRadius, "radius"));
          e.brush.square = in.Square(8);
          e.brush.density = in.Unit(9, "density");
          e.brush.only_over = in.Over(10);
          e.brush.direction = in.Direction(11);
          in.End(12);
          break;
        case ReplayEvent::Type::kRect:
          e.material = in.Material(2);
          coords(3, e.x0, e.y0);
          coords(5, e.x1, e.y1);
          e.brush.density = in.Unit(7, "density");
          e.brush.only_over = in.Over(8);
          e.brush.direction = in.Direction(9);
          in.End(10);
          break;
        case ReplayEvent::Type::kFill:
          e.material = in.Material(2);
          coords(3, e.x0, e.y0);
          in.End(5);
          break;
        case ReplayEvent::Type::kBlow:
          coords(2, e.x0, e.y0);
          coords(4, e.x1, e.y1);
          e.wind_x = in.Wind(6, "wind_x");
          e.wind_y = in.Wind(7, "wind_y");
          e.brush.radius = static_cast<int>(in.Int(8, 0, kMaxRadius, "radius"));
          in.End(9);
          break;
        case ReplayEvent::Type::kSpark:
          coords(2, e.x0, e.y0);
          coords(4, e.x1, e.y1);
          e.brush.radius = static_cast<int>(in.Int(6, 0, kMaxRadius, "radius"));
          e.brush.square = in.Square(7);
          in.End(8);
          break;
        default:
          in.End(2);
          break;
      }
      r.events.push_back(e);
    }
  }
  if (!header) throw Error(Error::Kind::kInput, name + ": empty replay");
  if (!ended)
    throw Error(Error::Kind::kInput, name + ": the replay has no \"end\" line (cut short?)");
  return r;
}

std::string FormatReplay(const Replay& r, const MaterialTable& table) {
  std::ostringstream out;
  auto over = [&](int id) { return id < 0 ? std::string("any") : table.Def(id).name; };
  // A fan's direction, said only where it is not up (so a line without one reads as it was).
  auto way = [](const ReplayEvent& e) {
    const int d = e.brush.direction & 7;
    return d == 0 ? std::string() : std::string(" ") + kDirectionNames[d];
  };
  out << "sandfall-replay 1\n";
  if (!r.scene.empty())
    out << "scene " << r.scene << "\n";
  else
    out << "size " << r.width << " " << r.height << "\n";
  out << "seed " << r.seed << "\n";
  if (r.bodies) out << "bodies " << (*r.bodies ? "on" : "off") << "\n";
  for (const ReplayEvent& e : r.events) {
    const char* word = "line";
    for (const Kind& k : kKinds)
      if (k.type == e.type) word = k.word;
    out << e.step << " " << word;
    switch (e.type) {
      case ReplayEvent::Type::kLine:
      case ReplayEvent::Type::kBody:
        out << " " << table.Def(e.material).name << " " << e.x0 << " " << e.y0 << " " << e.x1 << " "
            << e.y1 << " " << e.brush.radius << " " << (e.brush.square ? "square" : "round") << " "
            << e.brush.density << " " << over(e.brush.only_over) << way(e);
        break;
      case ReplayEvent::Type::kRect:
        out << " " << table.Def(e.material).name << " " << e.x0 << " " << e.y0 << " " << e.x1 << " "
            << e.y1 << " " << e.brush.density << " " << over(e.brush.only_over) << way(e);
        break;
      case ReplayEvent::Type::kFill:
        out << " " << table.Def(e.material).name << " " << e.x0 << " " << e.y0;
        break;
      case ReplayEvent::Type::kBlow:
        out << " " << e.x0 << " " << e.y0 << " " << e.x1 << " " << e.y1 << " "
            << ExactDecimal(e.wind_x) << " " << ExactDecimal(e.wind_y) << " " << e.brush.radius;
        break;
      case ReplayEvent::Type::kSpark:
        out << " " << e.x0 << " " << e.y0 << " " << e.x1 << " " << e.y1 << " " << e.brush.radius
            << " " << (e.brush.square ? "square" : "round");
        break;
      default:
        break;
    }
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

}  // namespace sandfall::io

namespace sandfall::io {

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
