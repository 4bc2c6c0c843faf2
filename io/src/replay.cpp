// Undo history (zstd-compressed snapshots) and the replay text format.
#include "sandfall/replay.h"

#include <unistd.h>
#include <zstd.h>

#include <charconv>
#include <cstring>
#include <sstream>

#include "sandfall/io.h"

namespace sandfall::io {

// [SECTION] History

History::History(int max_steps, size_t max_bytes) : max_steps_(max_steps), max_bytes_(max_bytes) {}

size_t History::Bytes() const {
  size_t n = 0;
  for (const auto& s : undo_) n += s.size();
  for (const auto& s : redo_) n += s.size();
  return n;
}

// A snapshot: the cells, then the temperatures, compressed together.
std::vector<uint8_t> History::Snapshot(const World& world) const {
  CellView view = world.Cells();
  TemperatureView heat = world.Temperatures();
  const size_t count = static_cast<size_t>(view.width) * view.height;
  std::vector<uint8_t> raw(count * (sizeof(Cell) + sizeof(float)));
  uint8_t* cells = raw.data();
  uint8_t* temps = raw.data() + count * sizeof(Cell);
  for (int y = 0; y < view.height; ++y) {
    const size_t at = static_cast<size_t>(y) * view.width;
    std::memcpy(cells + at * sizeof(Cell), view.Row(y).data(), view.Row(y).size_bytes());
    std::memcpy(temps + at * sizeof(float), heat.Row(y).data(), heat.Row(y).size_bytes());
  }
  std::vector<uint8_t> out(ZSTD_compressBound(raw.size()));
  const size_t n = ZSTD_compress(out.data(), out.size(), raw.data(), raw.size(), 1);
  if (ZSTD_isError(n)) throw Error(Error::Kind::kSystem, "undo: compression failed");
  out.resize(n);
  return out;
}

void History::Load(World& world, const std::vector<uint8_t>& snapshot) const {
  const size_t count = static_cast<size_t>(world.Width()) * world.Height();
  std::vector<uint8_t> raw(count * (sizeof(Cell) + sizeof(float)));
  const size_t n = ZSTD_decompress(raw.data(), raw.size(), snapshot.data(), snapshot.size());
  if (ZSTD_isError(n) || n != raw.size())
    throw Error(Error::Kind::kSystem, "undo: a snapshot does not fit this world");
  std::vector<Cell> cells(count);
  std::vector<float> temps(count);
  std::memcpy(cells.data(), raw.data(), count * sizeof(Cell));
  std::memcpy(temps.data(), raw.data() + count * sizeof(Cell), count * sizeof(float));
  world.Restore(cells);
  world.RestoreTemperatures(temps);
}

void History::Trim() {
  while (!undo_.empty() && (static_cast<int>(undo_.size()) > max_steps_ || Bytes() > max_bytes_))
    undo_.erase(undo_.begin());
}

void History::Push(const World& world) {
  undo_.push_back(Snapshot(world));
  redo_.clear();
  Trim();
}

bool History::Undo(World& world) {
  if (undo_.empty()) return false;
  redo_.push_back(Snapshot(world));
  Load(world, undo_.back());
  undo_.pop_back();
  return true;
}

bool History::Redo(World& world) {
  if (redo_.empty()) return false;
  undo_.push_back(Snapshot(world));
  Load(world, redo_.back());
  redo_.pop_back();
  return true;
}

// [SECTION] Replays

bool ReplayEvent::operator==(const ReplayEvent& o) const {
  return step == o.step && type == o.type && material == o.material && x0 == o.x0 && y0 == o.y0 &&
         x1 == o.x1 && y1 == o.y1 && brush.radius == o.brush.radius &&
         brush.square == o.brush.square && brush.density == o.brush.density &&
         brush.only_over == o.brush.only_over;
}

namespace {

constexpr int kMaxCoordinate = 100000;
constexpr int kMaxRadius = 1024;

struct Kind {
  ReplayEvent::Type type;
  const char* word;
};
constexpr Kind kKinds[] = {{ReplayEvent::Type::kBegin, "begin"}, {ReplayEvent::Type::kLine, "line"},
                           {ReplayEvent::Type::kRect, "rect"},   {ReplayEvent::Type::kFill, "fill"},
                           {ReplayEvent::Type::kClear, "clear"}, {ReplayEvent::Type::kUndo, "undo"},
                           {ReplayEvent::Type::kRedo, "redo"}};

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
    auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec != std::errc() || end != w.data() + w.size() || v > 1000000000000ULL)
      Fail(std::string(what) + " \"" + w + "\" is not a step count");
    return v;
  }
  float Unit(size_t i, const char* what) const {
    const std::string& w = Word(i);
    char* end = nullptr;
    const float v = std::strtof(w.c_str(), &end);
    if (end != w.c_str() + w.size() || !(v >= 0.0f && v <= 1.0f))
      Fail(std::string(what) + " \"" + w + "\" must be a number from 0 to 1");
    return v;
  }
  int Material(size_t i) const {
    const int id = t_.Find(Word(i));
    if (id < 0) Fail("unknown material \"" + Word(i) + "\"");
    return id;
  }
  int Over(size_t i) const { return Word(i) == "any" ? -1 : Material(i); }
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
    if (head == "scene") {
      r.scene = in.Word(1);
      in.End(2);
    } else if (head == "size") {
      r.width = static_cast<int>(in.Int(1, 1, kMaxWorldSide, "width"));
      r.height = static_cast<int>(in.Int(2, 1, kMaxWorldSide, "height"));
      in.End(3);
    } else if (head == "seed") {
      r.seed = in.Steps(1, "seed");
      in.End(2);
    } else if (head == "end") {
      r.end = in.Steps(1, "end");
      if (!r.events.empty() && r.end < r.events.back().step)
        in.Fail("end " + in.Word(1) + " comes before the last event");
      in.End(2);
      ended = true;
    } else {
      ReplayEvent e;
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
          e.material = in.Material(2);
          coords(3, e.x0, e.y0);
          coords(5, e.x1, e.y1);
          e.brush.radius = static_cast<int>(in.Int(7, 0, kMaxRadius, "radius"));
          if (in.Word(8) != "round" && in.Word(8) != "square")
            in.Fail("the shape must be round or square");
          e.brush.square = in.Word(8) == "square";
          e.brush.density = in.Unit(9, "density");
          e.brush.only_over = in.Over(10);
          in.End(11);
          break;
        case ReplayEvent::Type::kRect:
          e.material = in.Material(2);
          coords(3, e.x0, e.y0);
          coords(5, e.x1, e.y1);
          e.brush.density = in.Unit(7, "density");
          e.brush.only_over = in.Over(8);
          in.End(9);
          break;
        case ReplayEvent::Type::kFill:
          e.material = in.Material(2);
          coords(3, e.x0, e.y0);
          in.End(5);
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
  out << "sandfall-replay 1\n";
  if (!r.scene.empty())
    out << "scene " << r.scene << "\n";
  else
    out << "size " << r.width << " " << r.height << "\n";
  out << "seed " << r.seed << "\n";
  for (const ReplayEvent& e : r.events) {
    const char* word = "line";
    for (const Kind& k : kKinds)
      if (k.type == e.type) word = k.word;
    out << e.step << " " << word;
    switch (e.type) {
      case ReplayEvent::Type::kLine:
        out << " " << table.Def(e.material).name << " " << e.x0 << " " << e.y0 << " " << e.x1 << " "
            << e.y1 << " " << e.brush.radius << " " << (e.brush.square ? "square" : "round") << " "
            << e.brush.density << " " << over(e.brush.only_over);
        break;
      case ReplayEvent::Type::kRect:
        out << " " << table.Def(e.material).name << " " << e.x0 << " " << e.y0 << " " << e.x1 << " "
            << e.y1 << " " << e.brush.density << " " << over(e.brush.only_over);
        break;
      case ReplayEvent::Type::kFill:
        out << " " << table.Def(e.material).name << " " << e.x0 << " " << e.y0;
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
  }
}

}  // namespace sandfall::io

namespace sandfall::io {

void ReplayPlayer::ApplyDue(World& world, History& history) {
  while (next_ < replay_.events.size() && replay_.events[next_].step <= world.StepCount())
    Apply(world, history, replay_.events[next_++]);
}

World ReplayWorld(const Replay& replay, const std::string& replay_path, WorldDef def) {
  def.seed = replay.seed;
  if (replay.scene.empty()) {
    def.width = replay.width;
    def.height = replay.height;
    return World(def);
  }
  std::string path = replay.scene;
  if (path[0] != '/' && ::access(path.c_str(), R_OK) != 0) {
    const size_t slash = replay_path.find_last_of('/');
    if (slash != std::string::npos) path = replay_path.substr(0, slash + 1) + path;
  }
  return LoadScene(path, def);
}

}  // namespace sandfall::io
