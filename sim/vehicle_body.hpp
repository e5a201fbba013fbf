#pragma once
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "environment.hpp"
#include "hull_model.hpp"

namespace starfish::sim {

struct Actuation {
  double thrust_fraction = 0;   // -1..1 of full thrust (already through the motor's lag)
  double rudder_rad = 0;        // positive turns the nose to starboard
  double elevator_rad = 0;      // positive pitches the nose up
};

// The true state of the hull. Frame x north, y east, z up; body x forward, y starboard, z down.
struct HullState {
  Eigen::Vector3d position;          // metres
  Eigen::Vector3d euler;             // roll, pitch (nose up +), heading (clockwise from north), radians
  Eigen::Vector3d velocity;          // over ground, x north, y east, z up, m/s
  Eigen::Vector3d body_rates;        // p, q, r, rad/s
  Eigen::Vector3d body_acceleration; // specific force, body frame, m/s^2
  Eigen::Matrix3d body_to_world;     // rotation, body frame to (north, east, down)
};

// An error ODE reported (its error, debug or assertion handler), or a state that must never
// reach it (non-finite, or a rotation that is no rotation). The simulation cannot go on after one:
// the simulator fails with "physics engine error: ..." (docs/robustness.md), never aborts.
class PhysicsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Installs ODE's error, debug and message handlers (once per process): errors and failed
// assertions throw PhysicsError out of the ODE call instead of aborting the process.
void installOdeHandlers();

// Whether the points along a hull of `length` on `heading_rad` (bow, middle, stern) and its
// `radius` are clear of the seabed and every obstacle, on the chart: nullopt in open water.
struct OpenWaterProblem {
  std::string text;                 // what the hull is in, e.g. "x=0 y=0 is on land (...)"
  std::optional<Obstacle> obstacle;  // the obstacle it is inside, if that is the problem
};
std::optional<OpenWaterProblem> openWaterProblem(const Environment& environment, const Eigen::Vector3d& position,
                                                 double heading_rad, double length, double radius);

// ODE rigid body of the STARFISH hull: gravity and buoyancy (with the surface), Prestero
// hydrodynamics about the centre of buoyancy relative to the current, the full added-mass matrix,
// thrust and propeller torque, stalling fins, and capsule contact with the seabed heightfield and
// obstacle cylinders.
class VehicleBody {
 public:
  VehicleBody(const HullCoefficients& hull, const Environment& environment, const Eigen::Vector3d& position,
              double heading_rad);
  ~VehicleBody();
  VehicleBody(const VehicleBody&) = delete;
  VehicleBody& operator=(const VehicleBody&) = delete;

  void step(double dt, const Actuation& actuation, const Eigen::Vector2d& current_north_east);
  void releaseBallast();
  HullState state() const;
  // Contacts begun so far, each counted once while it lasts: with an obstacle, and with the seabed.
  int collisions() const { return collisions_; }
  int seabedContacts() const { return seabed_contacts_; }
  // Thrust times the hull's speed through the water in the last step: the useful propulsive power, W.
  double thrustPowerW() const { return thrust_power_w_; }
  bool ballastReleased() const { return ballast_released_; }
  // Distance from the hull surface to the seabed or the nearest obstacle, metres.
  double clearance() const;

 private:
  struct Ode;
  void applyForces(const Actuation& actuation, const Eigen::Vector2d& current);
  Vector6 rigidBodyCoriolis(const Vector6& nu) const;
  Eigen::Vector3d cgToCb() const;  // body frame
  void handleContacts();
  void checkState() const;

  HullCoefficients hull_;
  const Environment& environment_;
  std::unique_ptr<Ode> ode_;
  double mass_kg_;
  bool ballast_released_ = false;
  bool touching_obstacle_ = false, touching_seabed_ = false;
  int collisions_ = 0, seabed_contacts_ = 0;
  double thrust_power_w_ = 0;
  Eigen::Vector3d last_velocity_body_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration_body_ = Eigen::Vector3d::Zero();
  // Mass matrix M_RB + M_A, factorised for the immersion and mass it was last built for.
  Matrix6 added_mass_ = Matrix6::Zero();
  Eigen::LDLT<Matrix6> mass_solver_;
  double solved_immersion_ = -1, solved_mass_kg_ = -1;
};

}  // namespace starfish::sim
