#include "side_scan_scientist.hpp"

#include <cmath>

#include "common/numbers.hpp"
#include "target_locator.hpp"

namespace starfish {
namespace {

std::string metres(double m) { return formatRounded(m, 1) + " m"; }

}  // namespace

SideScanScientist::SideScanScientist(Settings settings) : settings_(std::move(settings)) {}

void SideScanScientist::onCommand(const payload_cmd_t& command, TimeUs now) {
  if (command.device != settings_.device || command.on == on_) return;
  on_ = command.on;
  on_since_ = now;
}

void SideScanScientist::onMission(std::int16_t mission) {
  if (mission == mission_ || mission == 0) return;
  mission_ = mission;
  targets_.clear();
}

void SideScanScientist::onPing(const side_scan_t& ping, TimeUs now) {
  last_ping_ = ping;
  last_ping_at_ = now;
  if (!on_ || !ping.valid || !nav_) return;
  for (const side_scan_contact_t& contact : ping.contacts) {
    seabed_target_t t = locateContact(*nav_, ping.utime, ping.altitude_m, contact);
    t.device = settings_.device;
    t.sequence = static_cast<std::int32_t>(targets_.size() + 1);
    targets_.push_back(t);
    orders_.found.push_back(t);
    orders_.events.push_back(settings_.device + ": target " + std::to_string(t.sequence) + " at x=" +
                             std::to_string(std::lround(t.x_m)) + " y=" + std::to_string(std::lround(t.y_m)) + ", " +
                             metres(t.ground_range_m) + " to " +
                             (t.side == side_scan_contact_t::STARBOARD ? "starboard" : "port") + ", confidence " +
                             std::to_string(std::lround(t.confidence * 100)) + " %");
  }
}

payload_state_t SideScanScientist::state(TimeUs now) const {
  payload_state_t s{};
  s.utime = now;
  s.device = settings_.device;
  s.scientist = settings_.name;
  s.on = on_;
  s.detections = static_cast<std::int32_t>(targets_.size());
  s.health = payload_state_t::HEALTHY;
  if (!on_) return s;
  // The sonar's health shows in its pings: they must come, be valid, and see the seabed in band.
  const TimeUs since = last_ping_at_ >= on_since_ ? last_ping_at_ : on_since_;
  if (toSeconds(now - since) > settings_.ping_timeout_s) {
    s.health = payload_state_t::FAILED;
    s.detail = "no ping for " + std::to_string(std::lround(toSeconds(now - since))) + " s";
  } else if (last_ping_ && !last_ping_->valid) {
    s.health = payload_state_t::FAILED;
    s.detail = "the sonar reports its pings invalid";
  } else if (last_ping_ && (last_ping_->altitude_m < settings_.minimum_altitude_m ||
                            last_ping_->altitude_m > settings_.maximum_altitude_m)) {
    s.health = payload_state_t::DEGRADED;
    s.detail = "at " + metres(last_ping_->altitude_m) + " altitude, outside its " + metres(settings_.minimum_altitude_m) +
               " to " + metres(settings_.maximum_altitude_m) + " band: it sees nothing";
  }
  return s;
}

seabed_targets_t SideScanScientist::targets() const {
  seabed_targets_t list{};
  list.mission = mission_;
  list.targets = targets_;
  list.count = static_cast<std::int16_t>(targets_.size());
  return list;
}

SideScanScientist::Orders SideScanScientist::takeOrders() {
  Orders out;
  std::swap(out, orders_);
  return out;
}

}  // namespace starfish
