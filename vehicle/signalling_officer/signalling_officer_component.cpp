#include "signalling_officer_component.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "common/chart_setting.hpp"
#include "signalling_officer.hpp"

namespace starfish {
namespace {

// $STARFISH_STATE_DIR, else the XDG state folder: one file per vehicle (name and channel prefix),
// so the window outlives the process, as CCL.md asks.
std::string defaultWindowFile(const VehicleConfig& config) {
  std::filesystem::path folder;
  if (const char* dir = std::getenv("STARFISH_STATE_DIR"); dir && *dir) folder = dir;
  else if (const char* xdg = std::getenv("XDG_STATE_HOME"); xdg && *xdg) folder = std::filesystem::path(xdg) / "starfish";
  else if (const char* home = std::getenv("HOME"); home && *home) folder = std::filesystem::path(home) / ".local/state/starfish";
  else folder = std::filesystem::temp_directory_path() / "starfish-state";
  return (folder / (config.name + "-" + config.channel_prefix + "command-window")).string();
}

// Wiring only: MODEM_RX, the Captain's replies and the vehicle's state in; MODEM_TX frames,
// OPERATOR_COMMAND, ACOUSTIC_LINK and events out. It works in STANDBY too: that is where START
// arrives.
class SignallingOfficerComponent final : public C2Component {
 public:
  SignallingOfficerComponent(const std::string& name, ComponentContext& context, SignallingOfficer::Settings settings)
      : C2Component(name, context), settings_(std::move(settings)), officer_(settings_) {
    // Heard when its last bit arrived (the modem's stamp), not at this tick.
    subscribe(channel::kModemRx, [this](const modem_frame_t& m) { officer_.onFrame(m, m.utime); });
    subscribe(channel::kOperatorReply, [this](const operator_reply_t& m) { officer_.onReply(m); });
    subscribe(channel::kMissionState, [this](const mission_state_t& m) { officer_.onMissionState(m); });
    subscribe(channel::kSafetyAction, [this](const safety_action_t& m) { officer_.onSafety(m); });
    subscribe(channel::kChartRoom, [this](const chart_room_t& m) { officer_.onChartRoom(m); });
    subscribe(channel::kSeabedTargets, [this](const seabed_targets_t& m) { officer_.onTargets(m); });
    subscribe(channel::kNavState, [this](const nav_state_t& m) { officer_.snapshot().nav = m; });
    subscribe(channel::kBattery, [this](const battery_t& m) { officer_.snapshot().battery = m; });
    subscribe(channel::kActuators, [this](const actuator_status_t& m) {
      if (m.device == "thruster") officer_.snapshot().thruster = m;
    });
    subscribe(channel::kTemperature, [this](const temperature_t& m) {
      if (m.valid) sections_[m.section] = m.celsius;
      else sections_.erase(m.section);
      officer_.snapshot().temperature_c.reset();
      for (const auto& [section, celsius] : sections_)
        officer_.snapshot().temperature_c = std::max(celsius, officer_.snapshot().temperature_c.value_or(celsius));
    });
    subscribe(channel::kHealth, [this](const health_report_t& m) { officer_.snapshot().health = m; });
    subscribe(channel::kMissionPath, [this](const mission_path_t& m) { officer_.snapshot().path = m; });
    subscribe(channel::kMissionTasks, [this](const mission_tasks_t& m) { officer_.onTasks(m); });
    subscribe(channel::kLegProgress, [this](const leg_progress_t& m) { officer_.snapshot().progress = m; });
  }

 protected:
  void initialise(TimeUs) override { apply(Event::Initialised, "ready"); }
  void standby(TimeUs now) override { signal(now); }
  void run(TimeUs now) override { signal(now); }
  // RESET starts the link afresh; the command window is kept (in its file).
  void clear() override {
    officer_ = SignallingOfficer(settings_);
    sections_.clear();
  }

 private:
  void signal(TimeUs now) {
    SignallingOfficer::Orders orders = officer_.tick(now);
    for (const modem_frame_t& f : orders.frames) modem_out_.send(f);
    for (const operator_command_t& c : orders.commands) command_out_.send(c);
    for (const std::string& text : orders.events) event(text);
    if (orders.link) link_out_.send(*orders.link);
  }

  SignallingOfficer::Settings settings_;
  SignallingOfficer officer_;
  std::map<std::string, double> sections_;  // each hull section's last valid temperature
  Output<modem_frame_t> modem_out_ = publishes(channel::kModemTx);
  Output<operator_command_t> command_out_ = publishes(channel::kOperatorCommand);
  Output<acoustic_link_t> link_out_ = publishes(channel::kAcousticLink);
};

}  // namespace

std::unique_ptr<C2Component> makeSignallingOfficerComponent(const std::string& name, ComponentContext& context,
                                                            const ComponentSettings& settings, const VehicleConfig& config) {
  SignallingOfficer::Settings s;
  FrameSchedule::Settings& f = s.schedule;
  f.frame_period_s = settings.real({"frame_period_s", "s", f.frame_period_s, 0.1, 3600,
                                    "one transmit slot of the vehicle every this long: the modem's TDMA cycle (docs/acoustic.md)"});
  f.slot_offset_s = settings.real({"slot_offset_s", "s", f.slot_offset_s, 0, 600, "the vehicle's slot starts this far into each period"});
  f.status_period_s = settings.real({"status_period_s", "s", f.status_period_s, 1, 3600, "MDAT_STATUS_STARFISH due this long after the last (sent in the next slot it is the most overdue)"});
  f.path_period_s = settings.real({"path_period_s", "s", f.path_period_s, 1, 3600, "MDAT_CURRENT_PATH due this long after the last (sent in the next slot it is the most overdue)"});
  s.lost_link_s = settings.real({"lost_link_s", "s", s.lost_link_s, 10, 86400,
                                 "nothing heard from the mothership this long: the link is lost (the mission's LostLink rule)"});
  s.address = config.modem_address;
  s.mothership_address = static_cast<int>(
      settings.integer({"mothership_address", "", s.mothership_address, 0, 254, "commands are taken from this modem only"}));
  s.window_file = settings.path({"command_window_file", "",
                                 "where the last 64 command IDs handled are kept across a restart; empty: in the state folder"});
  if (s.window_file.empty()) s.window_file = defaultWindowFile(config);
  if (f.slot_offset_s >= f.frame_period_s) settings.invalid("slot_offset_s must be less than frame_period_s");
  if (s.address == s.mothership_address) settings.invalid("mothership_address must differ from the vehicle's modem_address");
  const std::shared_ptr<const Chart> chart = knownChart(settings);
  s.datum_lat_deg = chart->datumLatitude();
  s.datum_lon_deg = chart->datumLongitude();
  return std::make_unique<SignallingOfficerComponent>(name, context, std::move(s));
}

}  // namespace starfish
