#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace starfish::ccl {

// The vehicle's report of the mission script it runs, sent as MDAT_ERROR text when a mission
// starts (docs/acoustic.md, "Script check"). Exactly
//   mission N script HHHHHHHH
// N the mission number 1..255 in decimal without leading zeros, HHHHHHHH the CRC-32 of the script
// file's bytes as eight lowercase hex digits, one space between words: 18 to 27 characters, within
// MDAT_ERROR's 31. It cannot be taken for a command's answer, which begins with '#'.
struct ScriptReport {
  int mission = 0;
  std::uint32_t crc32 = 0;
  bool operator==(const ScriptReport&) const = default;
};
std::string scriptReportText(const ScriptReport& report);
std::string crc32Text(std::uint32_t crc32);  // eight lowercase hex digits, as the report writes it
// The report a text carries; nullopt for any text not exactly of that form.
std::optional<ScriptReport> parseScriptReport(std::string_view text);

}  // namespace starfish::ccl
