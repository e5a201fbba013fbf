#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "ccl/script_report.hpp"
#include "common/diagnostics.hpp"
#include "common/time.hpp"
#include "vehicle_picture.hpp"

namespace starfish {

// Does the vehicle run the mission script the operator loaded? (docs/acoustic.md, "Script
// check".) When a mission starts the vehicle reports the CRC-32 of its script's bytes; the
// operator computes the same of their own file.
struct ScriptCheck {
  enum class Result { NotReported, Matches, Differs };
  Result result = Result::NotReported;
  int mission = 0;                           // the mission the operator started
  std::uint32_t local_crc32 = 0;             // of the operator's file
  std::optional<ccl::ScriptReport> reported;  // the vehicle's, when heard
};
const char* nameOf(ScriptCheck::Result result);  // "not reported", "matches", "differs"
// One line for the operator, naming the vehicle's script and `file`, e.g. "the vehicle runs
// mission 1 of missions/default.xml (script 1a2b3c4d)".
std::string describe(const ScriptCheck& check, const std::string& file);

// Against the vehicle's last report heard at or after `since` (when the START was queued: an
// earlier report belongs to an earlier start). It matches when it names `mission` and the CRC;
// a report of another mission differs, since that is what the vehicle runs.
ScriptCheck checkScript(const VehiclePicture& picture, std::uint32_t local_crc32, int mission, TimeUs since);
// The same with the CRC-32 of `file` read now; nullopt, with `FILE:0: why` in `out`, when it
// cannot be read.
std::optional<ScriptCheck> checkScriptFile(const VehiclePicture& picture, const std::string& file, int mission,
                                           TimeUs since, Diagnostics& out);

}  // namespace starfish
