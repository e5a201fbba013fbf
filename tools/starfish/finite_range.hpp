#pragma once
#include <CLI/CLI.hpp>
#include <cmath>
#include <string>

#include "common/numbers.hpp"

namespace starfish::cli {

// CLI::Range for real numbers, refusing NaN and infinities too (CLI::Range lets NaN through, and
// a NaN duration or wait never ends).
inline CLI::Validator FiniteRange(double minimum, double maximum) {
  const std::string description = "a number " + formatNumber(minimum) + " to " + formatNumber(maximum);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        const auto value = parseReal(text);
        if (!value || !std::isfinite(*value) || *value < minimum || *value > maximum) return "must be " + description + ", got " + text;
        return "";
      },
      description);
}

// A text option that must say something: an empty --lcm-url would silently mean the default.
inline CLI::Validator NonEmpty() {
  return CLI::Validator([](std::string& text) -> std::string { return text.empty() ? "must not be empty" : ""; }, "TEXT");
}

}  // namespace starfish::cli
