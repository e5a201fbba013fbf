#include "navigator_component.hpp"

#include <starfish/altimeter_t.hpp>
#include <starfish/attitude_t.hpp>
#include <starfish/depth_t.hpp>
#include <starfish/dvl_t.hpp>
#include <starfish/gps_fix_t.hpp>

#include "navigator.hpp"

namespace starfish {
namespace {

// Wiring only: sensor messages into the Navigator, NAV_STATE out at the container's rate.
class NavigatorComponent final : public C2Component {
 public:
  NavigatorComponent(const std::string& name, ComponentContext& context, const ComponentSettings& settings)
      : C2Component(name, context) {
    if (settings.has("initial_x") || settings.has("initial_y"))
      navigator_.setInitialPosition(settings.number("initial_x", 0), settings.number("initial_y", 0),
                                    settings.number("initial_error_m", 10));
    subscribe<attitude_t>(channel::kAttitude, [this](const attitude_t& m) {
      if (m.valid) navigator_.onAttitude(m.heading_rad, m.pitch_rad, m.roll_rad);
    });
    subscribe<depth_t>(channel::kDepth, [this](const depth_t& m) {
      if (m.valid) navigator_.onDepth(m.depth_m);
    });
    subscribe<altimeter_t>(channel::kAltimeter, [this](const altimeter_t& m) {
      if (m.valid) navigator_.onAltimeter(m.range_m, m.echo);
    });
    subscribe<dvl_t>(channel::kDvl, [this](const dvl_t& m) {
      if (m.valid) navigator_.onDvl(m.utime, m.bottom_lock, m.velocity_m_s);
    });
    subscribe<gps_fix_t>(channel::kGps, [this](const gps_fix_t& m) {
      if (m.fix) navigator_.onGpsFix(m.x_m, m.y_m);
    });
  }

 protected:
  void initialise(TimeUs) override { apply(Event::Initialised, "waiting for a first fix"); }
  void standby(TimeUs now) override { publish(now); }
  void run(TimeUs now) override { publish(now); }
  void suspended(TimeUs now) override { publish(now); }

 private:
  // Navigation is needed in every state, mission or not.
  void publish(TimeUs now) {
    if (navigator_.propagate(now)) send(channel::kNavState, navigator_.state(now));
  }
  Navigator navigator_;
};

}  // namespace

std::unique_ptr<C2Component> makeNavigatorComponent(const std::string& name, ComponentContext& context,
                                                    const ComponentSettings& settings, const VehicleConfig&) {
  return std::make_unique<NavigatorComponent>(name, context, settings);
}

}  // namespace starfish
