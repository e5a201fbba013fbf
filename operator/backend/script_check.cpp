#include "script_check.hpp"

#include "common/file_checksum.hpp"

namespace starfish {

const char* nameOf(ScriptCheck::Result result) {
  switch (result) {
    case ScriptCheck::Result::Matches: return "matches";
    case ScriptCheck::Result::Differs: return "differs";
    default: return "not reported";
  }
}

std::string describe(const ScriptCheck& check, const std::string& file) {
  const std::string ours = "mission " + std::to_string(check.mission) + " of " + file + " (script " + ccl::crc32Text(check.local_crc32) + ")";
  if (!check.reported) return "the vehicle has not reported the script it runs: cannot check it is " + ours;
  if (check.result == ScriptCheck::Result::Matches) return "the vehicle runs " + ours;
  return "the vehicle runs " + ccl::scriptReportText(*check.reported) + ", not " + ours;
}

ScriptCheck checkScript(const VehiclePicture& picture, std::uint32_t local_crc32, int mission, TimeUs since) {
  ScriptCheck check;
  check.mission = mission;
  check.local_crc32 = local_crc32;
  if (!picture.script || picture.script->at < since) return check;
  check.reported = picture.script->value;
  check.result = *check.reported == ccl::ScriptReport{mission, local_crc32} ? ScriptCheck::Result::Matches
                                                                             : ScriptCheck::Result::Differs;
  return check;
}

std::optional<ScriptCheck> checkScriptFile(const VehiclePicture& picture, const std::string& file, int mission,
                                           TimeUs since, Diagnostics& out) {
  const auto crc = fileCrc32(file, out);
  if (!crc) return std::nullopt;
  return checkScript(picture, *crc, mission, since);
}

}  // namespace starfish
