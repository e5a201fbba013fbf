#pragma once
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace starfish::batch {

// How a case ended, as a batch counts it (docs/batch.md, "Success"). Success is COMPLETED with no
// obstacle collision and no seabed contact; everything else is a failure of one named class,
// taken in this order: a run that touched anything is a COLLISION or SEABED_CONTACT whatever its
// outcome, for the vehicle must never do either.
enum class CaseClass { Success, Crash, Hang, Invalid, Collision, SeabedContact, Emergency, Failed, Aborted, Timeout };
const char* nameOf(CaseClass c);
std::optional<CaseClass> parseCaseClass(const std::string& name);

// How the `starfish sim` process of a case ended.
struct ProcessEnd {
  bool timed_out = false;  // killed at the case's wall-clock limit
  int exit_code = -1;      // when it exited
  int signal = 0;          // when a signal killed it
};

// The class of a case from how its process ended and the summary it printed (null when none).
CaseClass classify(const ProcessEnd& end, const nlohmann::json& summary);

}  // namespace starfish::batch
