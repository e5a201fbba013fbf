#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "command_queue.hpp"
#include "common/container.hpp"
#include "common/geodesy.hpp"
#include "common/inbox.hpp"
#include "common/operator_config.hpp"
#include "common/slot_clock.hpp"
#include "vehicle_picture.hpp"

namespace starfish {

// Thesis 3.6.1 (Fig. 3.10): the operator's side of the acoustic link, without any user interface
// (the console and `starfish operator` are built on it). Commands go out as MDAT_COMMAND frames
// in the mothership's transmit slots, each repeated until the vehicle acknowledges it; whatever
// the vehicle sends is decoded into the VehiclePicture. When it has nothing to say for
// heartbeat_s, it sends its own MDAT_STATE, so the vehicle can tell a quiet operator from a lost
// link. Each command's every change goes out as a command_record_t on MOTHERSHIP_COMMAND_RECORD.
class OperatorLink final : public Tickable {
 public:
  struct Settings {
    int address = 2;          // the mothership's modem
    int vehicle_address = 1;  // the vehicle's
    double frame_period_s = 14, slot_offset_s = 7;  // the mothership's slot in the modem's TDMA cycle
    double heartbeat_s = 60;
    CommandQueue::Settings retries;
    double datum_lat_deg = 1.3171, datum_lon_deg = 103.7482;  // the chart's
    double x_m = 0, y_m = 0;  // the mothership's own position, local metres, for its MDAT_STATE
  };
  struct LinkFrame {
    TimeUs at = 0;         // sent, or arrived
    bool received = false;
    ccl::Frame data{};
    std::string problem;   // why a received frame was refused; "" when it decoded
  };

  // The mothership configuration's part of the settings: both addresses and the ship's position.
  static Settings from(const OperatorConfig& config);
  OperatorLink(MessageBus& bus, Settings settings);
  // Queues a command; returns its message ID.
  int send(const ccl::Command& command, TimeUs now) { return queue_.add(command, now); }
  void tick(TimeUs now) override;
  TimeUs period() const override { return 100'000; }
  const std::string& name() const override { return name_; }

  const CommandQueue& commands() const { return queue_; }
  const VehiclePicture& picture() const { return picture_; }
  const std::optional<modem_stats_t>& modemStats() const { return modem_stats_; }
  int framesSent() const { return frames_sent_; }
  // Called with every frame sent or received, as it happens.
  void observe(std::function<void(const LinkFrame&)> observer) { observer_ = std::move(observer); }

 private:
  void onFrame(const modem_frame_t& frame);
  void transmit(const ccl::Frame& frame, TimeUs now);
  std::optional<ccl::Frame> heartbeat(TimeUs now) const;

  MessageBus& bus_;
  Settings settings_;
  std::shared_ptr<const LocalFrame> datum_;
  Inbox inbox_;
  SlotClock slots_;
  CommandQueue queue_;
  VehiclePicture picture_;
  std::optional<modem_stats_t> modem_stats_;
  std::function<void(const LinkFrame&)> observer_;
  TimeUs last_sent_ = -1;
  int frames_sent_ = 0;
  std::string name_ = "operator";
};

}  // namespace starfish
