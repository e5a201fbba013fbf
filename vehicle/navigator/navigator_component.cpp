#include "navigator_component.hpp"

#include "navigator.hpp"

#include <cmath>
#include <numbers>
#include <utility>

#include "common/numbers.hpp"

namespace starfish {
namespace {

// Wiring only: sensor messages into the Navigator, NAV_STATE out at the container's rate.
class NavigatorComponent final : public C2Component {
 public:
  NavigatorComponent(const std::string& name, ComponentContext& context, const ComponentSettings& settings, bool has_dvl,
                     double top_speed_m_s)
      : C2Component(name, context), launch_(launchFrom(settings)), has_dvl_(has_dvl), top_speed_m_s_(top_speed_m_s) {
    clear();
    subscribe(channel::kAttitude, [this](const attitude_t& m) {
      if (m.valid) navigator_.onAttitude(m.utime, m.heading_rad, m.pitch_rad, m.roll_rad);
    });
    subscribe(channel::kImu, [this](const imu_t& m) {
      if (m.valid) navigator_.onGyro(m.utime, m.rate_rad_s[1], m.rate_rad_s[2]);
    });
    subscribe(channel::kDepth, [this](const depth_t& m) {
      if (m.valid) navigator_.onDepth(m.depth_m);
    });
    subscribe(channel::kAltimeter, [this](const altimeter_t& m) {
      if (m.valid) navigator_.onAltimeter(m.utime, m.range_m, m.echo);
    });
    subscribe(channel::kDvl, [this](const dvl_t& m) {
      if (!m.valid) return;
      navigator_.onDvl(m.utime, m.bottom_lock, m.velocity_m_s);
      if (m.water_track) navigator_.onWaterTrack(m.utime, m.water_velocity_m_s);
    });
    subscribe(channel::kGps, [this](const gps_fix_t& m) {
      if (m.fix) navigator_.onGpsFix(m.x_m, m.y_m);
    });
    subscribe(channel::kActuators, [this](const actuator_status_t& m) {
      if (m.valid && m.device == "thruster") navigator_.onShaftSpeed(m.utime, m.measured);
    });
    subscribe(channel::kHealth, [this](const health_report_t& m) { onHealth(m); });
  }

 protected:
  void initialise(TimeUs) override {
    // The DVL is the Advanced Navigation payload's (docs/payloads.md): without it dead reckoning
    // rests on the thrust model alone.
    if (!has_dvl_)
      event("no DVL on this vehicle (no advanced_navigation payload): dead reckoning on the thrust model and the compass");
    apply(Event::Initialised, "waiting for a first fix");
  }
  void standby(TimeUs now) override { publish(now); }
  void run(TimeUs now) override { publish(now); }
  void suspended(TimeUs now) override { publish(now); }
  // RESET forgets the estimate: back to the launch position as the operator entered it, if any.
  void clear() override {
    navigator_ = Navigator(top_speed_m_s_);
    source_ = pending_source_ = nav_state_t::VELOCITY_NONE;
    if (launch_) navigator_.setInitialPosition(launch_->x, launch_->y, launch_->error_m);
  }

 private:
  struct Launch {
    double x, y, error_m;
  };
  static std::optional<Launch> launchFrom(const ComponentSettings& settings) {
    const double x = settings.real({"initial_x", "m", 0, -1e7, 1e7, "launch position north, where no GPS fix is had"});
    const double y = settings.real({"initial_y", "m", 0, -1e7, 1e7, "launch position east"});
    const double error = settings.real({"initial_error_m", "m", 10, 0, 1e4, "uncertainty of the launch position"});
    if (!settings.has("initial_x") && !settings.has("initial_y")) return std::nullopt;
    return Launch{x, y, error};
  }
  // The pressure sensor failed or silent: depth from the DVL's travel since its last good reading.
  void onHealth(const health_report_t& report) {
    for (const health_record_t& r : report.records) {
      if (r.device != "depth") continue;
      const bool trusted = r.health == health_record_t::HEALTHY || r.health == health_record_t::DEGRADED;
      if (trusted == navigator_.depthTrusted()) return;
      navigator_.onDepthTrusted(trusted);
      event(trusted ? "depth from the pressure sensor again"
                    : "depth sensor " + r.detail + ": depth from the DVL's vertical travel since its last reading");
    }
  }
  // Navigation is needed in every state, mission or not.
  void publish(TimeUs now) {
    const bool known = navigator_.propagate(now);
    const std::int8_t source = navigator_.velocitySource();
    if (source != pending_source_) {
      pending_source_ = source;
      pending_since_ = now;
    }
    if (source != source_ && toSeconds(now - pending_since_) >= kSourceSettledS) sayVelocitySource(source);
    if (known) nav_out_.send(navigator_.state(now));
  }
  // Every change of what moves the position is said, so an operator knows how far to trust it;
  // once it has held for kSourceSettledS, so that a lock lost for a sample or two is not news.
  static constexpr double kSourceSettledS = 3.0;
  void sayVelocitySource(std::int8_t source) {
    const std::int8_t before = std::exchange(source_, source);
    const Eigen::Vector2d c = navigator_.current();
    const std::string current =
        navigator_.currentMeasured()
            ? "the current last measured, " + formatRounded(c.norm(), 2) + " m/s towards " +
                  formatRounded(std::round(wrapTwoPi(std::atan2(c.y(), c.x())) * 180 / std::numbers::pi), 0) + " deg"
            : "no current (none measured yet: that needs bottom and water track together)";
    const bool had_dvl = before == nav_state_t::VELOCITY_BOTTOM_TRACK || before == nav_state_t::VELOCITY_WATER_TRACK;
    switch (source) {
      case nav_state_t::VELOCITY_BOTTOM_TRACK: event("velocity from the DVL's bottom track"); break;
      case nav_state_t::VELOCITY_WATER_TRACK:
        event(std::string(before == nav_state_t::VELOCITY_BOTTOM_TRACK ? "DVL bottom lock lost" : "no DVL bottom lock") +
              ": velocity from the DVL's water track plus " + current + "; the position error grows faster");
        break;
      case nav_state_t::VELOCITY_THRUST_MODEL:
        event(std::string(had_dvl ? "DVL lost: " : "") +
              "velocity from the thrust model (" + formatRounded(navigator_.speedAtFullShaft(), 2) +
              " m/s at full shaft speed) along the compass heading plus " + current + "; the position error grows faster");
        break;
      default: event("no velocity: no DVL, no thruster feedback or no compass; the position only moves with GPS fixes");
    }
  }

  std::optional<Launch> launch_;
  bool has_dvl_;
  double top_speed_m_s_;
  Navigator navigator_;
  std::int8_t source_ = nav_state_t::VELOCITY_NONE;  // the one said last
  std::int8_t pending_source_ = nav_state_t::VELOCITY_NONE;
  TimeUs pending_since_ = 0;
  Output<nav_state_t> nav_out_ = publishes(channel::kNavState);
};

}  // namespace

std::unique_ptr<C2Component> makeNavigatorComponent(const std::string& name, ComponentContext& context,
                                                    const ComponentSettings& settings, const VehicleConfig& config) {
  return std::make_unique<NavigatorComponent>(name, context, settings, config.carriesDvl(), config.limits.maximum_speed_m_s);
}

}  // namespace starfish
