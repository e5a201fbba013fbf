#include "case_outcome.hpp"

#include <array>
#include <utility>

namespace starfish::batch {
namespace {
constexpr std::array<std::pair<CaseClass, const char*>, 10> kNames{{
    {CaseClass::Success, "SUCCESS"}, {CaseClass::Crash, "CRASH"}, {CaseClass::Hang, "HANG"}, {CaseClass::Invalid, "INVALID"},
    {CaseClass::Collision, "COLLISION"}, {CaseClass::SeabedContact, "SEABED_CONTACT"}, {CaseClass::Emergency, "EMERGENCY"},
    {CaseClass::Failed, "FAILED"}, {CaseClass::Aborted, "ABORTED"}, {CaseClass::Timeout, "TIMEOUT"},
}};
constexpr int kExitBadInput = 2;  // starfish sim's, for input it refuses
}  // namespace

const char* nameOf(CaseClass c) {
  for (const auto& [value, name] : kNames)
    if (value == c) return name;
  return "?";
}

std::optional<CaseClass> parseCaseClass(const std::string& name) {
  for (const auto& [value, text] : kNames)
    if (name == text) return value;
  return std::nullopt;
}

CaseClass classify(const ProcessEnd& end, const nlohmann::json& summary) {
  if (end.timed_out) return CaseClass::Hang;
  if (end.signal != 0) return CaseClass::Crash;
  if (end.exit_code == kExitBadInput) return CaseClass::Invalid;
  // Exit 0 or 1 with no summary to read is a process that broke its own contract.
  if ((end.exit_code != 0 && end.exit_code != 1) || !summary.is_object() || !summary.contains("outcome")) return CaseClass::Crash;
  if (summary.value("collisions", 0) > 0) return CaseClass::Collision;
  if (summary.value("seabed_contacts", 0) > 0) return CaseClass::SeabedContact;
  const std::string outcome = summary.value("outcome", "");
  if (outcome == "COMPLETED") return CaseClass::Success;
  if (outcome == "EMERGENCY") return CaseClass::Emergency;
  if (outcome == "FAILED") return CaseClass::Failed;
  if (outcome == "TIMEOUT") return CaseClass::Timeout;
  return CaseClass::Aborted;
}

}  // namespace starfish::batch
