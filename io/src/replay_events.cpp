// The words of a replay's lines: checked reading of each kind of word, and the table of events.
#include "replay_events.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "sandfall/io.h"

namespace sandfall::io::detail {

// [SECTION] Words

namespace {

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

}  // namespace

LineReader::LineReader(const std::string& name, int line, std::string_view text,
                       const MaterialTable& t)
    : name_(name), line_(line), t_(t) {
  std::string word;
  std::istringstream in{std::string(text)};
  while (in >> word) words_.push_back(word);
}

void LineReader::Fail(const std::string& what) const {
  throw Error(Error::Kind::kInput, name_ + ":" + std::to_string(line_) + ": " + what);
}

const std::string& LineReader::Word(size_t i) const {
  if (i >= words_.size()) Fail("the line ends too soon");
  return words_[i];
}

int64_t LineReader::Int(size_t i, int64_t lo, int64_t hi, const char* what) const {
  const std::string& w = Word(i);
  int64_t v = 0;
  auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
  if (ec != std::errc() || end != w.data() + w.size())
    Fail(std::string(what) + " \"" + w + "\" is not a whole number");
  if (v < lo || v > hi) Fail(std::string(what) + " " + w + " is out of range");
  return v;
}

uint64_t LineReader::Steps(size_t i, const char* what) const {
  const std::string& w = Word(i);
  uint64_t v = 0;
  if (!IsDecimal(w)) Fail(std::string(what) + " \"" + w + "\" is not a step count");
  if (!ParseDecimal(w, kMaxSteps, v))
    Fail(std::string(what) + " " + w + " is more than " + std::to_string(kMaxSteps) +
         " steps (the most a run takes)");
  return v;
}

uint64_t LineReader::Seed(size_t i) const {
  const std::string& w = Word(i);
  uint64_t v = 0;
  if (!IsDecimal(w)) Fail("seed \"" + w + "\" is not a whole number");
  if (!ParseDecimal(w, UINT64_MAX, v)) Fail("seed " + w + " is more than 2^64 - 1");
  return v;
}

float LineReader::Unit(size_t i, const char* what) const {
  const std::string& w = Word(i);
  // Plain decimals only (digits with at most one point: no sign, exponent or hex), checked
  // here, then read by strtof in the C locale the program runs in. (Not from_chars: the
  // libc++ of the web build has no floating-point from_chars.)
  const float v = PlainDecimal(w, false) ? std::strtof(w.c_str(), nullptr) : -1.0f;
  if (!(v >= 0.0f && v <= 1.0f))
    Fail(std::string(what) + " \"" + w + "\" must be a number from 0 to 1");
  return v;
}

float LineReader::Wind(size_t i, const char* what) const {
  const std::string& w = Word(i);
  const float v = PlainDecimal(w, true) ? std::strtof(w.c_str(), nullptr) : 2 * kMaxReplayWind;
  if (!(v >= -kMaxReplayWind && v <= kMaxReplayWind))
    Fail(std::string(what) + " \"" + w + "\" must be a number from -16 to 16 (cells per step)");
  return v;
}

bool LineReader::Square(size_t i) const {
  if (Word(i) != "round" && Word(i) != "square") Fail("the shape must be round or square");
  return Word(i) == "square";
}

int LineReader::Material(size_t i) const {
  const int id = t_.Find(Word(i));
  if (id < 0) Fail("unknown material \"" + Word(i) + "\"");
  return id;
}

int LineReader::Over(size_t i) const {
  return Word(i) == "any" ? -1 : Material(i);
}

int LineReader::Direction(size_t i) const {
  if (i >= words_.size()) return 0;
  for (int d = 0; d < 8; ++d)
    if (Word(i) == kDirectionNames[d]) return d;
  Fail("the direction \"" + Word(i) +
       "\" must be up, up-right, right, down-right, down, down-left, left or up-left");
}

void LineReader::End(size_t n) const {
  if (words_.size() > n) Fail("unexpected \"" + words_[n] + "\" at the end of the line");
}

// [SECTION] Events

namespace {

using Field = ReplayField;
using Type = ReplayEvent::Type;

constexpr Field kStroke[] = {Field::kMaterial, Field::kFrom,    Field::kTo,   Field::kRadius,
                             Field::kShape,    Field::kDensity, Field::kOver, Field::kWay};
constexpr Field kBox[] = {Field::kMaterial, Field::kFrom, Field::kTo,
                          Field::kDensity,  Field::kOver, Field::kWay};
constexpr Field kCell[] = {Field::kMaterial, Field::kFrom};
constexpr Field kWindStroke[] = {Field::kFrom, Field::kTo, Field::kWindX, Field::kWindY,
                                 Field::kRadius};
constexpr Field kSparkStroke[] = {Field::kFrom, Field::kTo, Field::kRadius, Field::kShape};

// In the order of ReplayEvent::Type, so that an event's form is found by its type.
constexpr ReplayEventForm kForms[] = {
    {Type::kBegin, "begin", {}},
    {Type::kLine, "line", kStroke},
    {Type::kRect, "rect", kBox},
    {Type::kFill, "fill", kCell},
    {Type::kClear, "clear", {}},
    {Type::kUndo, "undo", {}},
    {Type::kRedo, "redo", {}},
    {Type::kBlow, "blow", kWindStroke},
    {Type::kSpark, "spark", kSparkStroke},
    {Type::kBody, "body", kStroke},
};

/// Reads a point's two words at `i`: cells, within kMaxReplayCoordinate of the world's corner.
void ReadPoint(const LineReader& in, size_t i, int& x, int& y) {
  x = static_cast<int>(in.Int(i, -kMaxReplayCoordinate, kMaxReplayCoordinate, "x"));
  y = static_cast<int>(in.Int(i + 1, -kMaxReplayCoordinate, kMaxReplayCoordinate, "y"));
}

/// Reads one field at word `i`; returns the word after it.
size_t ReadField(const LineReader& in, size_t i, Field field, ReplayEvent& e) {
  switch (field) {
    case Field::kMaterial:
      e.material = in.Material(i);
      break;
    case Field::kFrom:
      ReadPoint(in, i, e.x0, e.y0);
      return i + 2;
    case Field::kTo:
      ReadPoint(in, i, e.x1, e.y1);
      return i + 2;
    case Field::kRadius:
      e.brush.radius = static_cast<int>(in.Int(i, 0, kMaxReplayRadius, "radius"));
      break;
    case Field::kShape:
      e.brush.square = in.Square(i);
      break;
    case Field::kDensity:
      e.brush.density = in.Unit(i, "density");
      break;
    case Field::kOver:
      e.brush.only_over = in.Over(i);
      break;
    case Field::kWay:
      e.brush.direction = in.Direction(i);
      break;
    case Field::kWindX:
      e.wind_x = in.Wind(i, "wind_x");
      break;
    case Field::kWindY:
      e.wind_y = in.Wind(i, "wind_y");
      break;
  }
  return i + 1;
}

void WriteField(std::ostream& out, Field field, const ReplayEvent& e, const MaterialTable& t) {
  switch (field) {
    case Field::kMaterial:
      out << " " << t.Def(e.material).name;
      break;
    case Field::kFrom:
      out << " " << e.x0 << " " << e.y0;
      break;
    case Field::kTo:
      out << " " << e.x1 << " " << e.y1;
      break;
    case Field::kRadius:
      out << " " << e.brush.radius;
      break;
    case Field::kShape:
      out << " " << (e.brush.square ? "square" : "round");
      break;
    case Field::kDensity:
      out << " " << e.brush.density;
      break;
    case Field::kOver:
      out << " " << (e.brush.only_over < 0 ? std::string("any") : t.Def(e.brush.only_over).name);
      break;
    case Field::kWay:  // up goes unsaid, so that a line without a way reads as up
      if ((e.brush.direction & 7) != 0) out << " " << kDirectionNames[e.brush.direction & 7];
      break;
    case Field::kWindX:
      out << " " << ExactDecimal(e.wind_x);
      break;
    case Field::kWindY:
      out << " " << ExactDecimal(e.wind_y);
      break;
  }
}

}  // namespace

std::span<const ReplayEventForm> ReplayEventForms() {
  return kForms;
}

const ReplayEventForm* FindReplayEventForm(std::string_view word) {
  for (const ReplayEventForm& form : kForms)
    if (word == form.word) return &form;
  return nullptr;
}

const ReplayEventForm& ReplayEventFormOf(ReplayEvent::Type type) {
  return kForms[static_cast<size_t>(type)];
}

void ReadReplayFields(const LineReader& in, size_t first, ReplayEvent& e) {
  size_t i = first;
  for (Field field : ReplayEventFormOf(e.type).fields) i = ReadField(in, i, field, e);
  in.End(i);
}

void WriteReplayFields(std::ostream& out, const ReplayEvent& e, const MaterialTable& table) {
  for (Field field : ReplayEventFormOf(e.type).fields) WriteField(out, field, e, table);
}

}  // namespace sandfall::io::detail
