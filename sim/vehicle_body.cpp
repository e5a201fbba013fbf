#include "vehicle_body.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numbers>
#include <vector>

namespace starfish::sim {
namespace {

constexpr double kGravity = 9.80665;
constexpr int kMaxContacts = 8;
constexpr double kRollDamping = 0.5;       // N m s: fin roll damping Prestero's table omits
constexpr double kSurfaceHeaveDamping = 40; // N s/m: wave-making damping of a hull in the surface

std::once_flag ode_init;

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
  int contact_count = 0;
};

VehicleBody::VehicleBody(const HullCoefficients& hull, const Environment& environment, const Eigen::Vector3d& position,
                         double heading_rad)
    : hull_(hull), environment_(environment), ode_(std::make_unique<Ode>()), mass_kg_(hull.mass_kg) {
  std::call_once(ode_init, [] { dInitODE2(0); });
  ode_->world = dWorldCreate();
  dWorldSetGravity(ode_->world, 0, 0, 0);
  ode_->space = dSimpleSpaceCreate(nullptr);
  ode_->contacts = dJointGroupCreate(0);

  ode_->body = dBodyCreate(ode_->world);
  dMass mass;
  // Added rotational inertia goes into the tensor; translational added mass is applied per axis.
  dMassSetParameters(&mass, hull.mass_kg, 0, 0, 0, hull.inertia_kg_m2.x() - hull.Kpdot,
                     hull.inertia_kg_m2.y() - hull.Mqdot, hull.inertia_kg_m2.z() - hull.Nrdot, 0, 0, 0);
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

void VehicleBody::applyForces(const Actuation& actuation, const Eigen::Vector2d& current) {
  const Eigen::Matrix3d r = fromOde(dBodyGetRotation(ode_->body));
  const dReal* lv = dBodyGetLinearVel(ode_->body);
  const dReal* av = dBodyGetAngularVel(ode_->body);
  const Eigen::Vector3d v_world(lv[0], lv[1], lv[2]);
  const Eigen::Vector3d water(current.x(), current.y(), 0);
  Eigen::Matrix<double, 6, 1> nu;
  nu.head<3>() = r.transpose() * (v_world - water);
  nu.tail<3>() = r.transpose() * Eigen::Vector3d(av[0], av[1], av[2]);

  // Buoyancy in two halves, each at its own immersion: a hull in the surface gets the waterplane's
  // pitch-restoring moment, and a hull out of the water gets none.
  const Eigen::Vector3d centre(dBodyGetPosition(ode_->body)[0], dBodyGetPosition(ode_->body)[1], dBodyGetPosition(ode_->body)[2]);
  const Eigen::Vector3d cb_body(0, 0, -hull_.cg_below_cb_m);
  const double radius = hull_.diameter_m / 2;
  double wet = 0;
  Eigen::Vector3d buoyancy_force_body = Eigen::Vector3d::Zero(), buoyancy_moment_body = Eigen::Vector3d::Zero();
  for (double along : {-hull_.length_m / 4, hull_.length_m / 4}) {
    const Eigen::Vector3d at = cb_body + Eigen::Vector3d(along, 0, 0);
    const double half_wet = submergedFraction((centre + r * at).z(), radius);
    wet += half_wet / 2;
    const Eigen::Vector3d f = r.transpose() * Eigen::Vector3d(0, 0, -hull_.buoyancy_kg * kGravity * half_wet / 2);
    buoyancy_force_body += f;
    buoyancy_moment_body += at.cross(f);
  }
  // Prestero's fin signs: positive rudder yaws to port, positive stern plane pitches nose down.
  BodyWrench w = hydrodynamicWrench(hull_, nu, -actuation.rudder_rad, -actuation.elevator_rad);
  w.force *= std::max(wet, 0.2);
  w.moment *= std::max(wet, 0.2);
  w.moment.x() -= kRollDamping * nu[3];
  w.force.x() += actuation.thrust_fraction * std::abs(actuation.thrust_fraction) * hull_.max_thrust_n * wet;

  const Eigen::Vector3d weight(0, 0, mass_kg_ * kGravity);
  Eigen::Vector3d heave_damping(0, 0, 0);
  if (wet < 1) heave_damping.z() = -kSurfaceHeaveDamping * v_world.z();
  Eigen::Vector3d force_body = w.force + buoyancy_force_body + r.transpose() * (weight + heave_damping);
  // Translational added mass: each body axis accelerates as if (m - X_udot) etc. were moving.
  const Eigen::Vector3d added(-hull_.Xudot, -hull_.Yvdot, -hull_.Zwdot);
  for (int i = 0; i < 3; ++i) force_body[i] *= mass_kg_ / (mass_kg_ + added[i]);
  const Eigen::Vector3d moment_body = w.moment + buoyancy_moment_body;
  dBodyAddRelForce(ode_->body, force_body.x(), force_body.y(), force_body.z());
  dBodyAddRelTorque(ode_->body, moment_body.x(), moment_body.y(), moment_body.z());
}

void VehicleBody::handleContacts() {
  ode_->contact_count = 0;
  auto near = [](void* data, dGeomID a, dGeomID b) {
    auto* self = static_cast<VehicleBody*>(data);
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
  };
  dSpaceCollide(ode_->space, this, near);
  const bool touching = ode_->contact_count > 0;
  if (touching && !in_contact_) ++collisions_;
  in_contact_ = touching;
}

void VehicleBody::step(double dt, const Actuation& actuation, const Eigen::Vector2d& current_north_east) {
  applyForces(actuation, current_north_east);
  // Contact is only possible within a hull length of something; skip the collider otherwise.
  if (clearance() < hull_.length_m) handleContacts();
  else in_contact_ = false;
  dWorldStep(ode_->world, dt);
  dJointGroupEmpty(ode_->contacts);
  const Eigen::Matrix3d r = fromOde(dBodyGetRotation(ode_->body));
  const dReal* lv = dBodyGetLinearVel(ode_->body);
  const Eigen::Vector3d v_body = r.transpose() * Eigen::Vector3d(lv[0], lv[1], lv[2]);
  acceleration_body_ = (v_body - last_velocity_body_) / dt;
  last_velocity_body_ = v_body;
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
