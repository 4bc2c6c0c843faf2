// The words of a replay's lines: a reader of one line's words, and the table of events that
// gives each event's word and fields in order, which both reading and writing a replay follow.
#pragma once

#include <cstddef>
#include <cstdint>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sandfall/replay.h"

namespace sandfall::io::detail {

/// One line of a replay cut into words, read a word at a time; each reading checks its word and
/// throws an Error naming the file, the line and the field if it is wrong.
class LineReader {
 public:
  LineReader(const std::string& name, int line, std::string_view text, const MaterialTable& t);
  [[noreturn]] void Fail(const std::string& what) const;
  size_t Size() const { return words_.size(); }
  const std::string& Word(size_t i) const;
  int64_t Int(size_t i, int64_t lo, int64_t hi, const char* what) const;
  uint64_t Steps(size_t i, const char* what) const;
  uint64_t Seed(size_t i) const;
  float Unit(size_t i, const char* what) const;  ///< a plain decimal from 0 to 1
  float Wind(size_t i, const char* what) const;  ///< cells per step, within +-kMaxReplayWind
  bool Square(size_t i) const;
  int Material(size_t i) const;
  int Over(size_t i) const;       ///< -1 for "any"
  int Direction(size_t i) const;  ///< a fan's way, up (0) where the line has no word `i`
  void End(size_t n) const;       ///< the line has no word after its first `n`

 private:
  const std::string& name_;
  int line_;
  const MaterialTable& t_;
  std::vector<std::string> words_;
};

/// One field of an event's line.
enum class ReplayField {
  kMaterial,  ///< the material painted, by name
  kFrom,      ///< x0 y0: cells
  kTo,        ///< x1 y1: cells
  kRadius,    ///< the brush's radius, cells
  kShape,     ///< round | square
  kDensity,   ///< the brush's density, 0 to 1
  kOver,      ///< any | the only material painted over
  kWay,       ///< a fan's way; said only where it is not up, so it comes last
  kWindX,     ///< a blow's wind rightward, cells per step
  kWindY,     ///< a blow's wind downward, cells per step
};

/// An event as its line says it: `STEP WORD FIELD...`.
struct ReplayEventForm {
  ReplayEvent::Type type;
  const char* word;
  std::span<const ReplayField> fields;
};

/// Every event's form, in the order of ReplayEvent::Type.
std::span<const ReplayEventForm> ReplayEventForms();
/// The form of the event named `word`, or nullptr if no event is.
const ReplayEventForm* FindReplayEventForm(std::string_view word);
const ReplayEventForm& ReplayEventFormOf(ReplayEvent::Type type);

/// Reads the fields of `e`'s form from the line's words from `first` on, to the line's end.
void ReadReplayFields(const LineReader& in, size_t first, ReplayEvent& e);
/// Writes each field of `e`'s form, a space before each.
void WriteReplayFields(std::ostream& out, const ReplayEvent& e, const MaterialTable& table);

}  // namespace sandfall::io::detail
