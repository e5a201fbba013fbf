#pragma once
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "ccl/reports.hpp"
#include "ccl/script_report.hpp"
#include "ccl/state.hpp"
#include "ccl/status.hpp"
#include "ccl/text_and_path.hpp"
#include "common/time.hpp"

namespace starfish {

// What the operator knows of the vehicle: only what the acoustic link brought (thesis 3.6.1),
// each part with the arrival time of the frame that carried it.
// A part of the picture with the arrival time of the frame that carried it. At namespace scope:
// clang 14 (the sanitizer build's) cannot compile a member read of it as a nested class template.
template <class T>
struct HeardValue {
  T value;
  TimeUs at = 0;
};

struct VehiclePicture {
  template <class T>
  using Heard = HeardValue<T>;
  struct Text {
    TimeUs at = 0;
    std::string text;
  };
  static constexpr std::size_t kTexts = 100;  // the newest MDAT_ERROR texts kept

  std::optional<Heard<ccl::Status>> status;
  std::optional<double> x, y;  // the status's position in the local frame, metres
  std::optional<Heard<ccl::CurrentPath>> path;
  std::optional<Heard<ccl::State>> state;  // MDAT_STATE, e.g. the emergency beacon's
  std::vector<ccl::Obstacles::Obstacle> obstacles;  // every one reported, repeats dropped
  std::vector<ccl::Targets::Target> targets;
  std::deque<Text> texts;
  // The vehicle's last report of the script it runs ("mission N script HHHHHHHH", also in texts):
  // what script_check.hpp compares with the operator's own.
  std::optional<Heard<ccl::ScriptReport>> script;
  int frames = 0, refused = 0;  // frames decoded; frames that did not decode

  // Takes in one frame; the reason it was refused, or "".
  std::string take(const ccl::Frame& frame, TimeUs at);
};

}  // namespace starfish
