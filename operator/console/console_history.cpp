#include "console_history.hpp"

#include "ccl/status.hpp"

namespace starfish {
namespace {
template <class T>
void pushBounded(std::deque<T>& list, T value, std::size_t bound) {
  list.push_back(std::move(value));
  if (list.size() > bound) list.pop_front();
}
}  // namespace

void ConsoleHistory::onFrame(const OperatorLink::LinkFrame& frame, const VehiclePicture& picture) {
  pushBounded(frames_, frame, kFrames);
  ++seen_;
  if (!frame.received) return;
  if (!frame.problem.empty()) {
    ++refused_;
    return;
  }
  ++received_;
  if (frame.data[0] != ccl::kModeStatus || !picture.status || !picture.x || !picture.y) return;
  const ccl::Status& s = picture.status->value;
  pushBounded(samples_, StatusSample{toSeconds(frame.at), *picture.x, *picture.y, s.depth, s.bearing, s.speed, s.altitude}, kSamples);
}

void ConsoleHistory::onTruth(const TruthSample& sample) {
  if (!truth_.empty() && sample.t_s < truth_.back().t_s) truth_.clear();  // a new run, or a replay from its start
  if (!truth_.empty() && sample.t_s < truth_.back().t_s + 1) return;
  pushBounded(truth_, sample, kTruth);
}

}  // namespace starfish
