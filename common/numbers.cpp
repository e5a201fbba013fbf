#include "common/numbers.hpp"

#include <charconv>
#include <cmath>
#include <numbers>

namespace starfish {
namespace {

std::string_view trimmed(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

}  // namespace

std::optional<double> parseReal(std::string_view text, bool* not_finite) {
  text = trimmed(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  const bool whole = !text.empty() && end == text.data() + text.size();
  const bool finite = error == std::errc() && std::isfinite(value);
  if (not_finite) *not_finite = whole && !finite;
  if (!whole || !finite) return std::nullopt;
  return value;
}

bool parseReal(std::string_view text, double& out) {
  const auto value = parseReal(text);
  if (value) out = *value;
  return value.has_value();
}

std::optional<std::int64_t> parseInteger(std::string_view text) {
  text = trimmed(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

std::string formatNumber(double value) {
  if (value == 0) value = 0;  // -0 (a rounded small negative) reads as 0 in a message
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return error == std::errc() ? std::string(buffer, end) : std::string("?");
}

std::string formatRounded(double value, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return formatNumber(std::round(value * scale) / scale);
}

double wrapAngle(double radians) {
  // Already within half a turn, the remainder is the angle itself, exactly: no library call.
  return std::abs(radians) <= std::numbers::pi ? radians : std::remainder(radians, 2 * std::numbers::pi);
}

double wrapTwoPi(double radians) {
  const double wrapped = std::fmod(radians, 2 * std::numbers::pi);
  return wrapped < 0 ? wrapped + 2 * std::numbers::pi : wrapped;
}

}  // namespace starfish
