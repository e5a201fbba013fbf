#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace starfish {

// A component's declared parameter, as DUNE tasks and MOOS-IvP apps declare theirs: what
// `starfish describe` prints and what the vehicle configuration is checked against.
struct ParameterSpec {
  enum class Kind { Real, Integer, Choice, Path, Text };
  std::string name;
  Kind kind = Kind::Real;
  std::string unit;            // "" for none
  std::string default_text;    // as it would be written in the configuration
  double minimum = 0, maximum = 0;  // Real and Integer only, inclusive
  std::vector<std::string> choices; // Choice only
  std::string description;
};
std::string_view nameOf(ParameterSpec::Kind kind);

// Declarations, written at the point of use: settings.real({.name = "lookahead_m", ...}).
struct RealParameter {
  std::string_view name, unit;
  double fallback, minimum, maximum;
  std::string_view description;
};
struct IntegerParameter {
  std::string_view name, unit;
  std::int64_t fallback, minimum, maximum;
  std::string_view description;
};
struct ChoiceParameter {
  std::string_view name;
  std::vector<std::string_view> choices;  // the first is the default
  std::string_view description;
};
// A file name, resolved against the vehicle configuration's folder when relative.
struct PathParameter {
  std::string_view name, fallback, description;
};
struct TextParameter {
  std::string_view name, fallback, description;
};

}  // namespace starfish
