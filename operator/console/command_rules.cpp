#include "command_rules.hpp"

#include <algorithm>
#include <initializer_list>

namespace starfish {
namespace {

using Code = ccl::Command::Code;
using Mode = ccl::Status::Mode;

struct Rule {
  Code code;
  std::initializer_list<Mode> modes;  // where the Captain acts on it (docs/captain.md)
  const char* when;                   // the same, said to the operator
};

// The Captain's mission mode table: START from any mode without a running mission (rule 1); the
// aborts while a mission runs (rule 10); STOP also during an abort (rule 12); CONTINUE only while
// keeping station (rule 9); MODIFY_PATH while a mission runs (rule 9a); EMERGENCY from every mode
// but EMERGENCY, which is final.
const Rule kRules[] = {
    {Code::Start, {Mode::Idle, Mode::Surfaced, Mode::Completed, Mode::Fault}, "start only when no mission runs"},
    {Code::AbortImmediate, {Mode::Running, Mode::StationKeeping}, "abort only while a mission runs"},
    {Code::AbortNextPoint, {Mode::Running, Mode::StationKeeping}, "abort only while a mission runs"},
    {Code::AbortToStart, {Mode::Running, Mode::StationKeeping}, "abort only while a mission runs"},
    {Code::AbortToDestination, {Mode::Running, Mode::StationKeeping}, "abort only while a mission runs"},
    {Code::Stop, {Mode::Running, Mode::StationKeeping, Mode::Aborting}, "stop only while a mission runs or aborts"},
    {Code::Continue, {Mode::StationKeeping}, "continue only while keeping station"},
    {Code::ModifyPath, {Mode::Running, Mode::StationKeeping}, "modify the path only while a mission runs"},
    {Code::Emergency,
     {Mode::Idle, Mode::Running, Mode::StationKeeping, Mode::Aborting, Mode::Surfaced, Mode::Completed, Mode::Fault},
     "the emergency has already been taken: ballast dropped, power cut"},
};

}  // namespace

std::string whyNot(Code code, const CommandContext& context) {
  // The operator link numbers its commands after the vehicle's last handled ID, which only a
  // status frame tells: before one, a new command could be taken for a repeat and ignored.
  if (!context.mode) return "no status frame from the vehicle yet";
  const Rule& rule = *std::ranges::find(kRules, code, &Rule::code);
  if (std::ranges::find(rule.modes, *context.mode) == rule.modes.end())
    return std::string("the vehicle is ") + ccl::nameOf(*context.mode) + ": " + rule.when;
  if (code == Code::Start && !context.script_loaded) return "no mission script loaded (--mission FILE)";
  if (code == Code::Start && !context.mission_in_script) return "the chosen mission is not in the loaded script";
  if (context.pending_sends)
    return std::string(ccl::nameOf(code)) + " is already on its way (send " + std::to_string(*context.pending_sends) + " of " +
           std::to_string(context.max_sends) + ")";
  return "";
}

}  // namespace starfish
