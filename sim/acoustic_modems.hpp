#pragma once
#include <optional>
#include <string>

#include "acoustic/channel.hpp"
#include "common/container.hpp"
#include "common/inbox.hpp"

namespace starfish::sim {

// The modem at each end of the acoustic link, joining the vehicle's network to the mothership's
// (docs/acoustic.md): frames handed to a modem on MODEM_TX cross the modelled water and come out of
// the other one's MODEM_RX, stamped with their arrival time; each side gets its modem's
// MODEM_STATS at 1 Hz. Nothing else crosses. The vehicle's position is the simulator's truth. The
// emergency beacon on the hull has a third modem, in the vehicle's slot (the vehicle is dark when it
// speaks): its BEACON_TX frames reach the mothership like the vehicle's.
class AcousticModems final : public Tickable {
 public:
  enum class Link { Physics, Ideal };  // Ideal: lossless and instant, for tests that need it
  struct Settings {
    Link link = Link::Physics;
    acoustic::LinkSettings channel = defaultChannel();
    int vehicle_address = 1, mothership_address = 2;
    int vehicle_slot = 0, mothership_slot = 1;
    double mothership_x = 0, mothership_y = 0, mothership_depth = 2;  // its transducer, metres
    std::uint64_t seed = 1;
  };
  // The Micro-Modem defaults with a two-slot TDMA cycle of 7 s slots: a frame's 3.2 s, the 0.5 s
  // guard and up to 3.3 s of travel (4.9 km, past the 3.8 km of 50 % frame loss) fit in each.
  static acoustic::LinkSettings defaultChannel();
  // Each end's transmit slots in that cycle, for the Signalling_Officer and the operator link:
  // without TDMA, the two ends alternate frames a frame, a guard and 4.9 km of travel apart.
  struct Slots {
    double period_s, vehicle_offset_s, mothership_offset_s;
  };
  static Slots slotsOf(const Settings& settings);
  struct Direction {
    int sent = 0, received = 0, lost = 0;  // frames; lost counts noise, collision and half duplex
  };

  AcousticModems(MessageBus& vehicle_bus, const Channels& vehicle_channels, MessageBus& mothership_bus, Settings settings);
  void tick(TimeUs now) override;
  TimeUs period() const override { return 10'000; }
  const std::string& name() const override { return name_; }
  Direction toMothership() const;
  Direction toVehicle() const;
  // Both modems' MODEM_STATS now (also periodically from tick): a run publishes them once more at
  // its end, so its log holds the final counts.
  void publishStats(TimeUs now);

 private:
  void deliver(int node, MessageBus& bus, const std::string& channel);
  modem_stats_t statsOf(int node, TimeUs now) const;
  void sendFrom(int node, const modem_frame_t& frame, TimeUs now);
  Direction between(int from, int to) const;

  MessageBus& vehicle_bus_;
  MessageBus& mothership_bus_;
  std::string vehicle_rx_, mothership_rx_, vehicle_stats_, mothership_stats_;
  Settings settings_;
  acoustic::Channel channel_;
  int vehicle_node_, mothership_node_, beacon_node_;
  Inbox vehicle_inbox_, mothership_inbox_;
  std::array<double, 3> vehicle_position_{};
  bool vehicle_powered_ = true;
  TimeUs next_stats_ = 0, now_ = 0;
  Direction ideal_up_, ideal_down_;
  std::string name_ = "modems";
};

// `--modem KEY=VALUE` and the modem's settings in files: one LinkSettings field by name; the
// problem, or "" when set.
std::string setLinkParameter(acoustic::LinkSettings& settings, const std::string& key, double value);

}  // namespace starfish::sim
