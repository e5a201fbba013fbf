#include "vehicle_body.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <mutex>
#include <numbers>
#include <vector>

#include "common/numbers.hpp"

namespace starfish::sim {
namespace {

constexpr double kGravity = 9.80665;
constexpr int kMaxContacts = 8;
constexpr double kRollDamping = 0.5;       // N m s: fin roll damping Prestero's table omits
constexpr double kSurfaceHeaveDamping = 40; // N s/m: wave-making damping of a hull in the surface
constexpr double kDivergedSpeedM_s = 50;    // ten times any speed a small AUV reaches, currents included
constexpr double kDivergedRateRad_s = 50;   // eight turns a second

std::once_flag ode_init;

// ODE's handlers take printf arguments; the message goes into the exception.
[[noreturn]] void throwPhysicsError(const char* kind, int number, const char* format, va_list arguments) {
  char text[512];
  std::vsnprintf(text, sizeof text, format, arguments);
  throw PhysicsError(std::string(kind) + " " + std::to_string(number) + ": " + text);
}
void odeError(int number, const char* format, va_list arguments) { throwPhysicsError("ODE error", number, format, arguments); }
void odeDebug(int number, const char* format, va_list arguments) { throwPhysicsError("ODE assertion", number, format, arguments); }
// Messages are warnings ODE carries on after (e.g. an LCP it solved less well): not an error.
void odeMessage(int, const char*, va_list) {}

bool finite(const dReal* values, int count) {
  return std::all_of(values, values + count, [](dReal v) { return std::isfinite(v); });
}

Eigen::Matrix3d fromOde(const dReal* r) {
  Eigen::Matrix3d m;
  m << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
  return m;
}

// Fraction of a horizontal cylinder's cross-section below the surface, centre at `depth`.
double submergedFraction(double depth, double radius) {
  if (depth >= radius) return 1;
  if (depth <= -radius) return 0;
  const double h = depth + radius;
  const double segment = radius * radius * std::acos((radius - h) / radius) - (radius - h) * std::sqrt(2 * radius * h - h * h);
  return segment / (std::numbers::pi * radius * radius);
}

}  // namespace

void installOdeHandlers() {
  std::call_once(ode_init, [] {
    dSetErrorHandler(odeError);
    dSetDebugHandler(odeDebug);
    dSetMessageHandler(odeMessage);
    dInitODE2(0);
  });
}

std::optional<OpenWaterProblem> openWaterProblem(const Environment& environment, const Eigen::Vector3d& position,
                                                 double heading_rad, double length, double radius) {
  const Chart& chart = environment.chart();
  const auto at = [](double x, double y) { return "x=" + formatNumber(x) + " y=" + formatNumber(y); };
  if (position.x() < chart.originX() || position.x() > chart.maxX() || position.y() < chart.originY() ||
      position.y() > chart.maxY())
    return OpenWaterProblem{at(position.x(), position.y()) + " is off the chart (x " + formatNumber(chart.originX()) + ".." +
           formatNumber(chart.maxX()) + ", y " + formatNumber(chart.originY()) + ".." + formatNumber(chart.maxY()) + ")", std::nullopt};
  const Eigen::Vector3d along(std::cos(heading_rad), std::sin(heading_rad), 0);
  for (double offset : {0.0, length / 2, -length / 2}) {
    const Eigen::Vector3d p = position + along * offset;
    const double depth = chart.depthAt(p.x(), p.y());
    if (depth <= 0)
      return OpenWaterProblem{at(p.x(), p.y()) + " is on land (the chart's " + formatRounded(-depth, 1) + " m above the water)", std::nullopt};
    const double seabed = environment.seabedDepth(p.x(), p.y());
    if (-p.z() + radius > seabed)
      return OpenWaterProblem{"z=" + formatNumber(position.z()) + " at " + at(p.x(), p.y()) + " is in the seabed (" +
                              formatRounded(seabed, 1) + " m of water there, the hull is " + formatNumber(2 * radius) + " m across)", std::nullopt};
    for (const Obstacle& o : environment.obstacles())
      if (environment.obstacleDistance(o, p) < radius)
        return OpenWaterProblem{"the hull at " + at(p.x(), p.y()) + " z=" + formatNumber(p.z()) + " is inside it", o};
  }
  return std::nullopt;
}

struct VehicleBody::Ode {
  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contacts = nullptr;
  dBodyID body = nullptr;
  dGeomID hull = nullptr;
  dGeomID seabed = nullptr;
  dHeightfieldDataID heights = nullptr;
  std::vector<dReal> height_samples;
  std::vector<dGeomID> obstacles;
  int contact_count = 0, seabed_contact_count = 0;  // of the hull, in this step
};

VehicleBody::VehicleBody(const HullCoefficients& hull, const Environment& environment, const Eigen::Vector3d& position,
                         double heading_rad)
    : hull_(hull), environment_(environment), ode_(std::make_unique<Ode>()), mass_kg_(hull.mass_kg) {
  installOdeHandlers();
  ode_->world = dWorldCreate();
  dWorldSetGravity(ode_->world, 0, 0, 0);
  ode_->space = dSimpleSpaceCreate(nullptr);
  ode_->contacts = dJointGroupCreate(0);

  ode_->body = dBodyCreate(ode_->world);
  dMass mass;
  // Rigid body only, about the centre of gravity (parallel axes from the centre of buoyancy); the
  // added mass is applied as a force each step (applyForces).
  const double offset = hull.mass_kg * hull.cg_below_cb_m * hull.cg_below_cb_m;
  dMassSetParameters(&mass, hull.mass_kg, 0, 0, 0, hull.inertia_kg_m2.x() - offset, hull.inertia_kg_m2.y() - offset,
                     hull.inertia_kg_m2.z(), 0, 0, 0);
  dBodySetMass(ode_->body, &mass);
  dBodySetPosition(ode_->body, position.x(), position.y(), -position.z());
  dMatrix3 r;
  dRFromAxisAndAngle(r, 0, 0, 1, heading_rad);  // yaw about down: clockwise from north
  dBodySetRotation(ode_->body, r);
  dBodySetAutoDisableFlag(ode_->body, 0);

  const double radius = hull.diameter_m / 2;
  ode_->hull = dCreateCapsule(ode_->space, radius, hull.length_m - 2 * radius);
  dGeomSetBody(ode_->hull, ode_->body);
  dMatrix3 along_x;
  dRFromAxisAndAngle(along_x, 0, 1, 0, std::numbers::pi / 2);
  dGeomSetOffsetRotation(ode_->hull, along_x);

  // Heightfield: ODE's field has local Y up and is centred on its position; map local X to north,
  // local Y to up (-down) and local Z to east. Samples indexed [row + col * rows].
  const Chart& chart = environment.chart();
  ode_->height_samples.resize(static_cast<std::size_t>(chart.rows()) * chart.cols());
  for (int c = 0; c < chart.cols(); ++c)
    for (int row = 0; row < chart.rows(); ++row) {
      const double d = chart.cellDepth(row, c);
      ode_->height_samples[static_cast<std::size_t>(row) + static_cast<std::size_t>(c) * chart.rows()] =
          -(std::isfinite(d) ? d : chart.deepest());
    }
  ode_->heights = dGeomHeightfieldDataCreate();
  dGeomHeightfieldDataBuildDouble(ode_->heights, ode_->height_samples.data(), 0, (chart.rows() - 1) * chart.cell(),
                                  (chart.cols() - 1) * chart.cell(), chart.rows(), chart.cols(), 1.0, 0.0, 10.0, 0);
  dGeomHeightfieldDataSetBounds(ode_->heights, -chart.deepest() - 1, 0);
  ode_->seabed = dCreateHeightfield(ode_->space, ode_->heights, 1);
  dMatrix3 field;
  dRSetIdentity(field);
  // Columns are the world images of local X, Y, Z: north, up (= -down), east.
  field[0] = 1, field[1] = 0, field[2] = 0;
  field[4] = 0, field[5] = 0, field[6] = 1;
  field[8] = 0, field[9] = -1, field[10] = 0;
  dGeomSetRotation(ode_->seabed, field);
  dGeomSetPosition(ode_->seabed, (chart.originX() + chart.maxX()) / 2, (chart.originY() + chart.maxY()) / 2, 0);

  for (const Obstacle& o : environment.obstacles()) {
    dGeomID cylinder = dCreateCylinder(ode_->space, o.radius, o.height);
    const double base_down = -environment.obstacleBase(o);
    dGeomSetPosition(cylinder, o.x, o.y, base_down - o.height / 2);
    ode_->obstacles.push_back(cylinder);
  }
}

VehicleBody::~VehicleBody() {
  dJointGroupDestroy(ode_->contacts);
  dSpaceDestroy(ode_->space);  // destroys the geoms in it
  dGeomHeightfieldDataDestroy(ode_->heights);
  dWorldDestroy(ode_->world);
}

void VehicleBody::releaseBallast() {
  if (ballast_released_) return;
  ballast_released_ = true;
  mass_kg_ = hull_.mass_kg - hull_.trim_ballast_kg;
  dMass mass;
  dBodyGetMass(ode_->body, &mass);
  dMassAdjust(&mass, mass_kg_);
  dBodySetMass(ode_->body, &mass);
}

Eigen::Vector3d VehicleBody::cgToCb() const { return {0, 0, -hull_.cg_below_cb_m}; }

void VehicleBody::applyForces(const Actuation& actuation, const Eigen::Vector2d& current) {
  const Eigen::Matrix3d r = fromOde(dBodyGetRotation(ode_->body));
  const dReal* lv = dBodyGetLinearVel(ode_->body);
  const dReal* av = dBodyGetAngularVel(ode_->body);
  const Eigen::Vector3d v_world(lv[0], lv[1], lv[2]);
  const Eigen::Vector3d omega = r.transpose() * Eigen::Vector3d(av[0], av[1], av[2]);
  // Prestero's origin is the centre of buoyancy: its velocity, over ground and through the water.
  Vector6 nu;
  nu << r.transpose() * v_world + omega.cross(cgToCb()), omega;
  const Eigen::Vector3d water = r.transpose() * Eigen::Vector3d(current.x(), current.y(), 0);
  Vector6 nu_r = nu;
  nu_r.head<3>() -= water;

  // Buoyancy in two halves, each at its own immersion: a hull in the surface gets the waterplane's
  // pitch-restoring moment, and a hull out of the water gets none.
  const Eigen::Vector3d centre(dBodyGetPosition(ode_->body)[0], dBodyGetPosition(ode_->body)[1], dBodyGetPosition(ode_->body)[2]);
  const double radius = hull_.diameter_m / 2;
  double wet = 0;
  BodyWrench tau;  // everything but the inertia, about the centre of buoyancy
  for (double along : {-hull_.length_m / 4, hull_.length_m / 4}) {
    const Eigen::Vector3d at(along, 0, 0);
    const double half_wet = submergedFraction((centre + r * (cgToCb() + at)).z(), radius);
    wet += half_wet / 2;
    const Eigen::Vector3d f = r.transpose() * Eigen::Vector3d(0, 0, -hull_.buoyancy_kg * kGravity * half_wet / 2);
    tau.force += f;
    tau.moment += at.cross(f);
  }
  // Weight at the centre of gravity below: with buoyancy, the couple that rights roll and pitch.
  const Eigen::Vector3d weight = r.transpose() * Eigen::Vector3d(0, 0, mass_kg_ * kGravity);
  tau.force += weight;
  tau.moment += (-cgToCb()).cross(weight);
  if (wet < 1) tau.force += r.transpose() * Eigen::Vector3d(0, 0, -kSurfaceHeaveDamping * v_world.z());

  // Prestero's fin signs: positive rudder yaws to port, positive stern plane pitches nose down.
  const double immersion = std::max(wet, 0.2);
  const BodyWrench hydro = hydrodynamicWrench(hull_, nu_r, -actuation.rudder_rad, -actuation.elevator_rad);
  tau.force += hydro.force * immersion;
  tau.moment += hydro.moment * immersion;
  tau.moment.x() -= kRollDamping * nu[3];
  const double thrust = actuation.thrust_fraction * std::abs(actuation.thrust_fraction) * hull_.max_thrust_n * wet;
  tau.force.x() += thrust;
  thrust_power_w_ = std::abs(thrust * nu_r[0]);
  // K_prop, the shaft's reaction (Prestero 2001, ch. 3; the value: docs/simulator.md, Roll)
  tau.moment.x() -= hull_.propeller_torque_per_thrust_m * thrust;

  // Added mass, off-diagonal terms included: (M_RB + M_A) nu_dot = tau - C_RB(nu) nu + M_A nu_c_dot
  // gives the true acceleration, and the ODE body (rigid-body mass only) gets tau - M_A (nu_dot -
  // nu_c_dot), under which it accelerates exactly so. The current is steady in the world frame, so
  // in the body frame it turns against the hull: nu_c_dot = -omega x water.
  if (immersion != solved_immersion_ || mass_kg_ != solved_mass_kg_) {
    added_mass_ = hull_.addedMass() * immersion;
    mass_solver_.compute(hull_.rigidBodyMass(mass_kg_) + added_mass_);
    solved_immersion_ = immersion;
    solved_mass_kg_ = mass_kg_;
  }
  Vector6 current_rate = Vector6::Zero();
  current_rate.head<3>() = -omega.cross(water);
  const Vector6 nu_dot = mass_solver_.solve(tau.stacked() - rigidBodyCoriolis(nu) + added_mass_ * current_rate);
  const Vector6 applied = tau.stacked() - added_mass_ * (nu_dot - current_rate);
  const Eigen::Vector3d at_cb = cgToCb();
  dBodyAddRelForceAtRelPos(ode_->body, applied[0], applied[1], applied[2], at_cb.x(), at_cb.y(), at_cb.z());
  dBodyAddRelTorque(ode_->body, applied[3], applied[4], applied[5]);
}

// C_RB(nu) nu about the centre of buoyancy with the centre of gravity at r_g: Newton-Euler about a
// point other than the CG (Fossen 2021, ch. 3), the terms ODE's own integration produces.
Vector6 VehicleBody::rigidBodyCoriolis(const Vector6& nu) const {
  const Eigen::Vector3d v = nu.head<3>(), omega = nu.tail<3>(), r_g = -cgToCb();
  const Eigen::Vector3d inertia = hull_.inertia_kg_m2 * (mass_kg_ / hull_.mass_kg);
  Vector6 c;
  c << mass_kg_ * (omega.cross(v) + omega.cross(omega.cross(r_g))),
      omega.cross(inertia.cwiseProduct(omega)) + mass_kg_ * r_g.cross(omega.cross(v));
  return c;
}

void VehicleBody::handleContacts() {
  ode_->contact_count = 0;
  ode_->seabed_contact_count = 0;
  auto near = [](void* data, dGeomID a, dGeomID b) {
    auto* self = static_cast<VehicleBody*>(data);
    if (a != self->ode_->hull && b != self->ode_->hull) return;  // an obstacle standing on the seabed
    dContactGeom contacts[kMaxContacts];
    const int n = dCollide(a, b, kMaxContacts, contacts, sizeof(dContactGeom));
    for (int i = 0; i < n; ++i) {
      dContact contact{};
      contact.surface.mode = dContactBounce | dContactSoftCFM;
      contact.surface.mu = 0.5;
      contact.surface.bounce = 0.1;
      contact.surface.soft_cfm = 1e-4;
      contact.geom = contacts[i];
      dJointID joint = dJointCreateContact(self->ode_->world, self->ode_->contacts, &contact);
      dJointAttach(joint, dGeomGetBody(contact.geom.g1), dGeomGetBody(contact.geom.g2));
    }
    self->ode_->contact_count += n;
    if (a == self->ode_->seabed || b == self->ode_->seabed) self->ode_->seabed_contact_count += n;
  };
  dSpaceCollide(ode_->space, this, near);
  const bool seabed = ode_->seabed_contact_count > 0, obstacle = ode_->contact_count > ode_->seabed_contact_count;
  if (seabed && !touching_seabed_) ++seabed_contacts_;
  if (obstacle && !touching_obstacle_) ++collisions_;
  touching_seabed_ = seabed;
  touching_obstacle_ = obstacle;
}

void VehicleBody::step(double dt, const Actuation& actuation, const Eigen::Vector2d& current_north_east) {
  applyForces(actuation, current_north_east);
  // Contact is only possible within a hull length of something; skip the collider otherwise.
  if (clearance() < hull_.length_m) handleContacts();
  else touching_seabed_ = touching_obstacle_ = false;
  checkState();
  dWorldStep(ode_->world, dt);
  dJointGroupEmpty(ode_->contacts);
  checkState();
  const Eigen::Matrix3d r = fromOde(dBodyGetRotation(ode_->body));
  const dReal* lv = dBodyGetLinearVel(ode_->body);
  const Eigen::Vector3d v_body = r.transpose() * Eigen::Vector3d(lv[0], lv[1], lv[2]);
  acceleration_body_ = (v_body - last_velocity_body_) / dt;
  last_velocity_body_ = v_body;
}

// What ODE is handed, and what it gives back, must be a state: finite, with a unit quaternion
// (ODE's dNormalize4 asserts on a zero one). Anything else ends the simulation with the reason.
void VehicleBody::checkState() const {
  const dReal* q = dBodyGetQuaternion(ode_->body);
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!finite(dBodyGetPosition(ode_->body), 3) || !finite(dBodyGetLinearVel(ode_->body), 3) ||
      !finite(dBodyGetAngularVel(ode_->body), 3) || !finite(dBodyGetForce(ode_->body), 3) ||
      !finite(dBodyGetTorque(ode_->body), 3) || !finite(q, 4) || std::abs(norm - 1) > 1e-3)
    throw PhysicsError("the hull's state is not finite or its rotation not a unit quaternion");
  // A state that is finite but beyond any this hull can reach is ODE diverging (seen with the hull
  // lying on the seabed's heightfield for long): stopped here, before its power reaches energy_wh.
  const dReal* v = dBodyGetLinearVel(ode_->body);
  const dReal* w = dBodyGetAngularVel(ode_->body);
  const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]), rate = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  if (speed > kDivergedSpeedM_s || rate > kDivergedRateRad_s)
    throw PhysicsError("the hull's state diverged: " + formatRounded(speed, 1) + " m/s, " + formatRounded(rate, 1) + " rad/s");
}

HullState VehicleBody::state() const {
  HullState s;
  const dReal* p = dBodyGetPosition(ode_->body);
  const dReal* lv = dBodyGetLinearVel(ode_->body);
  const dReal* av = dBodyGetAngularVel(ode_->body);
  s.body_to_world = fromOde(dBodyGetRotation(ode_->body));
  const Eigen::Matrix3d& r = s.body_to_world;
  s.position = {p[0], p[1], -p[2]};
  s.velocity = {lv[0], lv[1], -lv[2]};
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double pitch = -std::asin(std::clamp(r(2, 0), -1.0, 1.0));
  double heading = std::atan2(r(1, 0), r(0, 0));
  if (heading < 0) heading += 2 * std::numbers::pi;
  // NED pitch is nose-up positive already (rotation about starboard axis).
  s.euler = {roll, pitch, heading};
  s.body_rates = r.transpose() * Eigen::Vector3d(av[0], av[1], av[2]);
  const Eigen::Vector3d gravity_body = r.transpose() * Eigen::Vector3d(0, 0, kGravity);
  s.body_acceleration = acceleration_body_ - gravity_body;
  return s;
}

double VehicleBody::clearance() const {
  const dReal* p = dBodyGetPosition(ode_->body);
  const Eigen::Matrix3d r = fromOde(dBodyGetRotation(ode_->body));
  const Eigen::Vector3d centre(p[0], p[1], p[2]);
  const double half = hull_.length_m / 2, radius = hull_.diameter_m / 2;
  double best = 1e9;
  for (double along : {-half, 0.0, half}) {
    const Eigen::Vector3d ned = centre + r.col(0) * along;
    const Eigen::Vector3d up(ned.x(), ned.y(), -ned.z());
    best = std::min(best, up.z() + environment_.seabedDepth(up.x(), up.y()) - radius);
    best = std::min(best, environment_.obstacleDistance(up) - radius);
  }
  return best;
}

}  // namespace starfish::sim
