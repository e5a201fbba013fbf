#include "vehicle_picture.hpp"

#include <algorithm>
#include <variant>

namespace starfish {
namespace {
template <class Item>
void addNew(std::vector<Item>& known, const std::vector<Item>& reported) {
  for (const Item& item : reported)
    if (std::ranges::find(known, item) == known.end()) known.push_back(item);
}

template <class T>
const ccl::DecodeError* failed(const std::variant<T, ccl::DecodeError>& decoded) {
  return std::get_if<ccl::DecodeError>(&decoded);
}
}  // namespace

std::string VehiclePicture::take(const ccl::Frame& frame, TimeUs at) {
  std::string problem;
  const auto keep = [&](const auto& decoded, auto&& use) {
    if (const ccl::DecodeError* e = failed(decoded)) problem = e->str();
    else use(std::get<0>(decoded));
  };
  switch (frame[0]) {
    case ccl::kModeStatus: keep(ccl::decodeStatus(frame), [&](const ccl::Status& s) { status = Heard<ccl::Status>{s, at}; }); break;
    case ccl::kModeCurrentPath:
      keep(ccl::decodeCurrentPath(frame), [&](const ccl::CurrentPath& p) { path = Heard<ccl::CurrentPath>{p, at}; });
      break;
    case ccl::kModeState: keep(ccl::decodeState(frame), [&](const ccl::State& s) { state = Heard<ccl::State>{s, at}; }); break;
    case ccl::kModeError:
      keep(ccl::decodeError(frame), [&](const ccl::ErrorText& e) {
        texts.push_back({at, e.text});
        if (texts.size() > kTexts) texts.pop_front();
        if (const auto report = ccl::parseScriptReport(e.text)) script = Heard<ccl::ScriptReport>{*report, at};
      });
      break;
    // Each batch comes twice (shared CCL.md), and a restarted Signalling_Officer sends the Chart
    // Room's layer again: an obstacle or target already known is not added twice.
    case ccl::kModeObstacles:
      keep(ccl::decodeObstacles(frame), [&](const ccl::Obstacles& o) { addNew(obstacles, o.obstacles); });
      break;
    case ccl::kModeTargets:
      keep(ccl::decodeTargets(frame), [&](const ccl::Targets& t) { addNew(targets, t.targets); });
      break;
    default: problem = "byte 0 (mode): not a message the vehicle sends (" + std::to_string(frame[0]) + ")";
  }
  if (problem.empty()) ++frames;
  else ++refused;
  return problem;
}

}  // namespace starfish
