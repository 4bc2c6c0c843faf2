// The registry of named behaviours: what the materials file's `behavior` key may name, each
// with the rule that updates its particles and the check of a material that has it.
//
// A new behaviour is a rule file defining its two functions and one line in SANDFALL_BEHAVIORS;
// the enum, the parsing of its name, the validation and the step's dispatch follow from the list.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "sandfall/engine.h"

namespace sandfall::detail {

class StepContext;

/// X(enumerator, name in the materials file, update, check), where
///   bool update(StepContext&, int x, int y): updates a particle of the material at (x, y), one
///     that has not moved this step; true if that is all its update (no burning, reactions or
///     motion of its kind after it);
///   BehaviorProblem check(const MaterialDef&): why a material cannot have it, or nothing.
#define SANDFALL_BEHAVIORS(X)                                                   \
  X(kSource, "source", UpdateSource, CheckPourer)         /* behaviors.cpp */   \
  X(kDrain, "drain", UpdateDrain, CheckPourer)            /* behaviors.cpp */   \
  X(kExplode, "explode", UpdateExplosive, CheckExplosive) /* heat.cpp */        \
  X(kFan, "fan", UpdateFan, CheckFan)                     /* air_system.cpp */  \
  X(kBattery, "battery", UpdateBattery, CheckElectric)    /* electricity.cpp */ \
  X(kSpark, "spark", UpdateSpark, CheckElectric)          /* electricity.cpp */

/// Behaviours that data cannot express, named in the materials file; kNone for none.
enum class Behavior : uint8_t {
  kNone,
#define SANDFALL_BEHAVIOR_ENUM(e, name, update, check) e,
  SANDFALL_BEHAVIORS(SANDFALL_BEHAVIOR_ENUM)
#undef SANDFALL_BEHAVIOR_ENUM
};

/// A key of the material and what is wrong with it; an empty `what` is no problem.
struct BehaviorProblem {
  const char* key = "behavior";
  std::string what;
};

#define SANDFALL_BEHAVIOR_DECLARE(e, name, update, check) \
  bool update(StepContext& c, int x, int y);              \
  BehaviorProblem check(const MaterialDef& m);
SANDFALL_BEHAVIORS(SANDFALL_BEHAVIOR_DECLARE)
#undef SANDFALL_BEHAVIOR_DECLARE

/// One entry of the registry.
struct BehaviorRule {
  std::string_view name;
  bool (*update)(StepContext& c, int x, int y);
  BehaviorProblem (*check)(const MaterialDef& m);
};

/// The registry, indexed by Behavior (kNone's entry has no name and no functions).
inline constexpr BehaviorRule kBehaviorRules[] = {{"", nullptr, nullptr},
#define SANDFALL_BEHAVIOR_RULE(e, name, update, check) {name, update, check},
                                                  SANDFALL_BEHAVIORS(SANDFALL_BEHAVIOR_RULE)
#undef SANDFALL_BEHAVIOR_RULE
};

inline const BehaviorRule& RuleOf(Behavior b) {
  return kBehaviorRules[static_cast<size_t>(b)];
}

/// The behaviour a materials file names ("" is kNone), or nothing for an unknown name.
inline std::optional<Behavior> ParseBehavior(std::string_view name) {
  if (name.empty()) return Behavior::kNone;
  for (size_t i = 1; i < std::size(kBehaviorRules); ++i)
    if (kBehaviorRules[i].name == name) return static_cast<Behavior>(i);
  return std::nullopt;
}

/// The names, for a message: "source, drain or explode".
inline std::string BehaviorNames() {
  std::string s;
  const size_t n = std::size(kBehaviorRules);
  for (size_t i = 1; i < n; ++i) {
    if (i > 1) s += i + 1 == n ? " or " : ", ";
    s += kBehaviorRules[i].name;
  }
  return s;
}

}  // namespace sandfall::detail
