#include "hull_model.hpp"

#include <cmath>
#include <numbers>

namespace starfish::sim {
namespace {
constexpr double kDeg = std::numbers::pi / 180;
constexpr double kPostStallLiftFraction = 0.6;  // of the peak, just past the stall (docs/simulator.md)
// std::remainder(x, y) for y > 0. When |x| <= y / 2 the nearest multiple of y is 0 and the
// remainder is x itself, exactly; a fin's angle nearly always is, and the library call, mostly
// from here, was about 2 % of a mission's time.
double remainderOf(double x, double y) { return std::abs(x) <= y / 2 ? x : std::remainder(x, y); }
}  // namespace

HullCoefficients HullCoefficients::remus100() {
  HullCoefficients c{};
  c.length_m = 1.33;
  c.diameter_m = 0.191;
  c.mass_kg = 299.0 / 9.81;       // Prestero 2001: W = 299 N, B = 306 N
  c.trim_ballast_kg = 0;
  c.buoyancy_kg = 306.0 / 9.81;
  c.cg_below_cb_m = 0.0196;
  c.inertia_kg_m2 = {0.177, 3.45, 3.45};
  // Prestero's combined-coefficient table
  c.Xudot = -0.93, c.Yvdot = -35.5, c.Zwdot = -35.5, c.Kpdot = -0.0704, c.Mqdot = -4.88, c.Nrdot = -4.88;
  c.Yrdot = 1.93, c.Nvdot = 1.93, c.Zqdot = -1.93, c.Mwdot = -1.93;
  c.Xuu = -1.62;
  c.Yvv = -1310, c.Zww = -1310, c.Yrr = 0.632, c.Zqq = -0.632;
  c.Kpp = -0.130;
  c.Mww = 3.18, c.Nvv = -3.18, c.Mqq = -188, c.Nrr = -94;
  c.Yuv = -28.6, c.Zuw = -28.6, c.Yur = 5.22, c.Zuq = -5.22;
  c.Muw = 24.0, c.Nuv = -24.0, c.Muq = -2.0, c.Nur = -2.0;
  c.Xwq = -35.5, c.Xqq = -1.93, c.Xvr = 35.5, c.Xrr = -1.93;
  c.Ywp = 35.5, c.Ypq = 1.93, c.Zvp = -35.5, c.Zrp = 1.93;
  c.Mvp = -1.93, c.Mrp = 4.86, c.Nwp = -1.93, c.Npq = -4.86;
  c.Yuudr = 9.64, c.Zuuds = -9.64, c.Muuds = -6.15, c.Nuudr = -6.15;
  c.fin_stall_rad = 22 * kDeg;
  c.max_thrust_n = -c.Xuu * 2.5 * 2.5;  // REMUS 100 top speed 2.5 m/s (Fossen's remus100.m, 1525 rpm)
  // Shaft torque of remus100.m's B3-71 propeller, D K_Q / K_T = 0.14 m * 0.0312 / 0.1798, divided by
  // 10 as Fossen does to match the REMUS trials (remus100.m, revision 2023-10-07); Prestero's sign.
  c.propeller_torque_per_thrust_m = 0.14 * 0.0312 / 0.1798 / 10;
  return c;
}

HullCoefficients HullCoefficients::starfish(double length_m, double diameter_m) {
  const HullCoefficients r = remus100();
  const double l = length_m / r.length_m, d = diameter_m / r.diameter_m;
  const double volume = d * d * l;
  HullCoefficients c = r;
  c.length_m = length_m;
  c.diameter_m = diameter_m;
  c.trim_ballast_kg = 5.0;         // thesis 6.2.1: 34.5 kg hull, ~40 kg buoyancy, trimmed slightly positive
  c.mass_kg = 34.5 + c.trim_ballast_kg;
  c.buoyancy_kg = 40.0;
  c.cg_below_cb_m = 0.02;
  // Inertia scales with mass and the square of the dimension across the axis.
  const double m = c.mass_kg / r.mass_kg;
  c.inertia_kg_m2 = {r.inertia_kg_m2.x() * m * d * d, r.inertia_kg_m2.y() * m * l * l, r.inertia_kg_m2.z() * m * l * l};
  // Added mass scales with volume (d^2 l), times a length per power of rotation in its units.
  for (double* k : {&c.Xudot, &c.Yvdot, &c.Zwdot, &c.Xwq, &c.Xvr, &c.Ywp, &c.Zvp}) *k *= volume;
  for (double* k : {&c.Yrdot, &c.Nvdot, &c.Zqdot, &c.Mwdot, &c.Xqq, &c.Xrr, &c.Ypq, &c.Zrp, &c.Mvp, &c.Nwp})
    *k *= volume * l;
  for (double* k : {&c.Mqdot, &c.Nrdot, &c.Mrp, &c.Npq}) *k *= volume * l * l;
  c.Kpdot *= volume * d * d;
  // Axial drag scales with frontal area; cross-flow terms with planform area d*l and lever arms.
  c.Xuu *= d * d;
  c.Kpp *= d * d * d * d * l;
  for (double* k : {&c.Yvv, &c.Zww, &c.Yuv, &c.Zuw}) *k *= d * l;
  for (double* k : {&c.Mww, &c.Nvv, &c.Yur, &c.Zuq, &c.Muw, &c.Nuv}) *k *= d * l * l;
  for (double* k : {&c.Yrr, &c.Zqq, &c.Muq, &c.Nur}) *k *= d * l * l * l;
  for (double* k : {&c.Mqq, &c.Nrr}) *k *= d * l * l * l * l;
  // Fins keep REMUS's area; their lever arm grows with the hull.
  c.Muuds *= l;
  c.Nuudr *= l;
  // Thrust that balances axial drag at the 2 m/s top speed.
  c.max_thrust_n = -c.Xuu * 2.0 * 2.0;
  return c;
}

Matrix6 HullCoefficients::rigidBodyMass(double mass) const {
  const double mz = mass * cg_below_cb_m;
  Matrix6 m = Matrix6::Zero();
  m.diagonal() << mass, mass, mass, inertia_kg_m2 * (mass / mass_kg);
  m(0, 4) = m(4, 0) = mz;
  m(1, 3) = m(3, 1) = -mz;
  return m;
}

Matrix6 HullCoefficients::addedMass() const {
  Matrix6 m = Matrix6::Zero();
  m.diagonal() << -Xudot, -Yvdot, -Zwdot, -Kpdot, -Mqdot, -Nrdot;
  m(1, 5) = -Yrdot;
  m(5, 1) = -Nvdot;
  m(2, 4) = -Zqdot;
  m(4, 2) = -Mwdot;
  return m;
}

double finLiftAngle(double angle, double stall) {
  // Water meeting the fin from behind sees the same profile turned half a turn, lifting the other way.
  const double towards = remainderOf(angle, 2 * std::numbers::pi);
  const double a = remainderOf(towards, std::numbers::pi);
  const double sign = std::abs(towards) > std::numbers::pi / 2 ? -1.0 : 1.0;
  if (std::abs(a) <= stall) return sign * a;
  // Past the stall the lift drops to a fraction of its peak and falls to zero broadside (flat plate).
  return sign * kPostStallLiftFraction * std::copysign(stall, a) * std::sin(2 * std::abs(a)) / std::sin(2 * stall);
}

BodyWrench hydrodynamicWrench(const HullCoefficients& c, const Vector6& nu, double rudder_rad,
                              double stern_plane_rad) {
  const double u = nu[0], v = nu[1], w = nu[2], p = nu[3], q = nu[4], r = nu[5];
  const double x_fin = c.finX();
  // Prestero's combined Y_uv ... M_uq include the fins' linear lift from the flow angle at the fin
  // (his fin model: Y_uvf = -Y_uudr, Y_urf = -x_fin Y_uudr, ...); the fins are computed on their own
  // below, with that angle in full and the stall, so their part is taken out here.
  const double Yuv = c.Yuv + c.Yuudr, Yur = c.Yur + x_fin * c.Yuudr;
  const double Nuv = c.Nuv + x_fin * c.Yuudr, Nur = c.Nur + x_fin * x_fin * c.Yuudr;
  const double Zuw = c.Zuw - c.Zuuds, Zuq = c.Zuq + x_fin * c.Zuuds;
  const double Muw = c.Muw + x_fin * c.Zuuds, Muq = c.Muq - x_fin * x_fin * c.Zuuds;

  BodyWrench out;
  // Prestero 2001, ch. 3 and 4: the hydrodynamic terms of his equations of motion
  out.force.x() = c.Xuu * u * std::abs(u) + c.Xwq * w * q + c.Xqq * q * q + c.Xvr * v * r + c.Xrr * r * r;
  out.force.y() = c.Yvv * v * std::abs(v) + c.Yrr * r * std::abs(r) + Yuv * u * v + Yur * u * r + c.Ywp * w * p +
                  c.Ypq * p * q;
  out.force.z() = c.Zww * w * std::abs(w) + c.Zqq * q * std::abs(q) + Zuw * u * w + Zuq * u * q + c.Zvp * v * p +
                  c.Zrp * r * p;
  out.moment.x() = c.Kpp * p * std::abs(p);
  out.moment.y() = c.Mww * w * std::abs(w) + c.Mqq * q * std::abs(q) + Muw * u * w + Muq * u * q + c.Mvp * v * p +
                   c.Mrp * r * p;
  out.moment.z() = c.Nvv * v * std::abs(v) + c.Nrr * r * std::abs(r) + Nuv * u * v + Nur * u * r + c.Nwp * w * p +
                   c.Npq * p * q;

  // Fins at x_fin: lift from the effective angle of attack, deflection less the local flow angle.
  const double rudder_flow = v + x_fin * r, stern_flow = w - x_fin * q;
  const double rudder_attack = rudder_rad - std::atan2(rudder_flow, u);
  const double stern_attack = stern_plane_rad + std::atan2(stern_flow, u);
  const double rudder_speed2 = u * u + rudder_flow * rudder_flow, stern_speed2 = u * u + stern_flow * stern_flow;
  const double rudder_lift = c.Yuudr * rudder_speed2 * finLiftAngle(rudder_attack, c.fin_stall_rad);
  const double stern_lift = c.Zuuds * stern_speed2 * finLiftAngle(stern_attack, c.fin_stall_rad);
  out.force.y() += rudder_lift;
  out.force.z() += stern_lift;
  out.moment.y() -= x_fin * stern_lift;
  out.moment.z() += x_fin * rudder_lift;
  return out;
}

}  // namespace starfish::sim
