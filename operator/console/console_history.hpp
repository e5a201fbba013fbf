#pragma once
#include <cstddef>
#include <deque>
#include <optional>

#include "operator/backend/operator_link.hpp"

namespace starfish {

// What the console draws over time, kept from the frames the link brought (thesis 3.6.1: the
// operator sees only those) and, when the operator asked for it, the simulator's truth.
class ConsoleHistory {
 public:
  struct StatusSample {
    double t_s = 0;  // the frame's arrival, mothership time
    double x = 0, y = 0, depth = 0, bearing = 0, speed = 0;
    std::optional<double> altitude;  // none: no bottom lock
  };
  struct TruthSample {
    double t_s = 0, x = 0, y = 0;
  };
  // Bounds, so a console left open for days keeps its memory: a status every 14 s fills the
  // samples in about 8 days; the frames shown are the newest thousand.
  static constexpr std::size_t kSamples = 50'000, kFrames = 1'000, kTruth = 50'000;

  // Every frame the link sent or received; a decoded status adds a sample.
  void onFrame(const OperatorLink::LinkFrame& frame, const VehiclePicture& picture);
  // The simulator's vehicle, at most once a second of its time.
  void onTruth(const TruthSample& sample);

  const std::deque<StatusSample>& samples() const { return samples_; }
  const std::deque<OperatorLink::LinkFrame>& frames() const { return frames_; }
  const std::deque<TruthSample>& truth() const { return truth_; }
  std::size_t framesSeen() const { return seen_; }  // sent or received, ever (frames() keeps the newest)
  int framesReceived() const { return received_; }
  int framesRefused() const { return refused_; }

 private:
  std::deque<StatusSample> samples_;
  std::deque<OperatorLink::LinkFrame> frames_;
  std::deque<TruthSample> truth_;
  std::size_t seen_ = 0;
  int received_ = 0, refused_ = 0;
};

}  // namespace starfish
