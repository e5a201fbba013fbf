#include "operator_link.hpp"

#include <algorithm>

#include "command_records.hpp"
#include "common/modem_frame.hpp"

namespace starfish {
OperatorLink::Settings OperatorLink::from(const OperatorConfig& config) {
  Settings settings;
  settings.address = config.modem_address;
  settings.vehicle_address = config.vehicle_address;
  settings.x_m = config.x;
  settings.y_m = config.y;
  return settings;
}

OperatorLink::OperatorLink(MessageBus& bus, Settings settings)
    : bus_(bus),
      settings_(settings),
      datum_(std::make_shared<const LocalFrame>(settings.datum_lat_deg, settings.datum_lon_deg)),
      inbox_(bus),
      slots_(fromSeconds(settings.frame_period_s), fromSeconds(settings.slot_offset_s)),
      queue_(settings.retries) {
  inbox_.on(kMothershipChannels, channel::kModemRx, [this](const modem_frame_t& m) { onFrame(m); });
  inbox_.on(kMothershipChannels, channel::kModemStats, [this](const modem_stats_t& m) { modem_stats_ = m; });
  // Every change of a command goes on the mothership's network, so its recording alone holds them.
  queue_.observe([this](const CommandQueue::Entry& e, TimeUs at) {
    bus_.send(kMothershipChannels(channel::kCommandRecord), commandRecord(e, at));
  });
}

void OperatorLink::onFrame(const modem_frame_t& frame) {
  // The vehicle's frames, and the MDAT_STATE of its emergency beacon (its own modem) when it is dark.
  const bool beacon = frame.source == kEmergencyBeaconAddress && frame.data[0] == ccl::kModeState;
  if ((frame.source != settings_.vehicle_address && !beacon) ||
      (frame.destination != settings_.address && frame.destination != kModemBroadcast))
    return;
  LinkFrame heard{frame.utime, true, bytesOf(frame), ""};
  heard.problem = picture_.take(heard.data, frame.utime);
  if (heard.problem.empty()) {
    if (heard.data[0] == ccl::kModeStatus) {
      const ccl::Status& s = picture_.status->value;
      double x = 0, y = 0;
      datum_->toLocal(s.latitude, s.longitude, x, y);
      picture_.x = x;
      picture_.y = y;
      queue_.continueAfter(s.last_command_id);
      queue_.onEcho(s.last_command_id, frame.utime);
    } else if (heard.data[0] == ccl::kModeError) {
      if (const auto refusal = ccl::parseCommandAnswer(picture_.texts.back().text))
        queue_.onRefusal(refusal->first, refusal->second, frame.utime);
    }
  }
  if (observer_) observer_(heard);
}

void OperatorLink::transmit(const ccl::Frame& frame, TimeUs now) {
  bus_.send(kMothershipChannels(channel::kModemTx), modemFrame(frame, now, settings_.address, settings_.vehicle_address));
  last_sent_ = now;
  ++frames_sent_;
  if (observer_) observer_({now, false, frame, ""});
}

// The mothership's own state (standard MDAT_STATE): its position and the time.
std::optional<ccl::Frame> OperatorLink::heartbeat(TimeUs now) const {
  ccl::State state;
  datum_->toGeodetic(settings_.x_m, settings_.y_m, state.latitude, state.longitude);
  state.time = ccl::timeDateOf(now);
  state.mission_mode = 1;  // manual: a ship, not a vehicle on a mission
  return ccl::encoded(state);
}

void OperatorLink::tick(TimeUs now) {
  inbox_.drain();
  if (!slots_.due(now)) return;
  if (const auto command = queue_.due(now)) {
    if (const auto frame = ccl::encoded(*command)) transmit(*frame, now);
    return;
  }
  if (last_sent_ < 0 || toSeconds(now - last_sent_) >= settings_.heartbeat_s)
    if (const auto frame = heartbeat(now)) transmit(*frame, now);
}

}  // namespace starfish
