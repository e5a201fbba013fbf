#include "script_report.hpp"

#include <charconv>
#include <cstdio>

namespace starfish::ccl {
namespace {
constexpr std::string_view kMission = "mission ", kScript = " script ";
constexpr std::size_t kHexDigits = 8;

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isLowerHex(char c) { return isDigit(c) || (c >= 'a' && c <= 'f'); }
}  // namespace

std::string crc32Text(std::uint32_t crc32) {
  char digits[kHexDigits + 1];
  std::snprintf(digits, sizeof digits, "%08x", static_cast<unsigned>(crc32));
  return digits;
}

std::string scriptReportText(const ScriptReport& report) {
  std::string text(kMission);
  text.append(std::to_string(report.mission)).append(kScript).append(crc32Text(report.crc32));
  return text;
}

std::optional<ScriptReport> parseScriptReport(std::string_view text) {
  if (!text.starts_with(kMission)) return std::nullopt;
  text.remove_prefix(kMission.size());
  const std::size_t digits = text.find(' ');
  // 1..255: one to three digits, the first not 0 (no leading zeros, no sign).
  if (digits == std::string_view::npos || digits < 1 || digits > 3 || text[0] == '0') return std::nullopt;
  ScriptReport report;
  for (std::size_t i = 0; i < digits; ++i) {
    if (!isDigit(text[i])) return std::nullopt;
    report.mission = report.mission * 10 + (text[i] - '0');
  }
  if (report.mission > 255) return std::nullopt;
  text.remove_prefix(digits);
  if (!text.starts_with(kScript)) return std::nullopt;
  text.remove_prefix(kScript.size());
  if (text.size() != kHexDigits) return std::nullopt;
  for (char c : text)
    if (!isLowerHex(c)) return std::nullopt;
  std::from_chars(text.data(), text.data() + text.size(), report.crc32, 16);
  return report;
}

}  // namespace starfish::ccl
