#pragma once
#include <optional>
#include <string>
#include <vector>

#include <starfish/nav_state_t.hpp>
#include <starfish/payload_cmd_t.hpp>
#include <starfish/payload_state_t.hpp>
#include <starfish/seabed_targets_t.hpp>
#include <starfish/side_scan_t.hpp>

#include "common/time.hpp"

namespace starfish {

// Thesis 3.5.4: the side-scan sonar payload's Scientist. While the Chief_Scientist has it on,
// every contact of every ping becomes a located seabed target; it judges its payload's health
// from the pings. Knows nothing of the bus.
class SideScanScientist {
 public:
  struct Settings {
    std::string device = "SIDESONARSCAN";
    std::string name = "Side_Scan_Scientist";
    double ping_timeout_s = 2;  // on, and no ping for this long: the payload has failed
    double minimum_altitude_m = 3, maximum_altitude_m = 25;  // its working band (the payload config)
  };
  struct Orders {
    std::vector<seabed_target_t> found;  // new this tick
    std::vector<std::string> events;
  };

  explicit SideScanScientist(Settings settings);
  void onCommand(const payload_cmd_t& command, TimeUs now);
  void onNav(const nav_state_t& nav) { nav_ = nav; }
  void onPing(const side_scan_t& ping, TimeUs now);
  // A new mission starts a new list of targets.
  void onMission(std::int16_t mission);
  Orders takeOrders();
  payload_state_t state(TimeUs now) const;
  seabed_targets_t targets() const;

 private:
  Settings settings_;
  bool on_ = false;
  TimeUs on_since_ = 0;
  std::optional<side_scan_t> last_ping_;
  TimeUs last_ping_at_ = -1;
  std::optional<nav_state_t> nav_;
  std::int16_t mission_ = 0;
  std::vector<seabed_target_t> targets_;
  Orders orders_;
};

}  // namespace starfish
