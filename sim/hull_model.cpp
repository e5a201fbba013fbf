#include "hull_model.hpp"

#include <cmath>

namespace starfish::sim {

HullCoefficients HullCoefficients::starfish(double length_m, double diameter_m) {
  // Prestero (2001) REMUS 100: L = 1.33 m, d = 0.191 m.
  const double l = length_m / 1.33, d = diameter_m / 0.191;
  HullCoefficients c{};
  c.length_m = length_m;
  c.diameter_m = diameter_m;
  c.trim_ballast_kg = 5.0;         // thesis 6.2.1: 34.5 kg hull, ~40 kg buoyancy, trimmed slightly positive
  c.mass_kg = 34.5 + c.trim_ballast_kg;
  c.buoyancy_kg = 40.0;
  c.cg_below_cb_m = 0.02;
  c.inertia_kg_m2 = {c.mass_kg * (diameter_m / 2) * (diameter_m / 2) / 2, c.mass_kg * length_m * length_m / 12,
                     c.mass_kg * length_m * length_m / 12};
  // Added mass scales with volume (d^2 l) and, for rotation, with l^2 more.
  c.Xudot = -0.93 * d * d * l;
  c.Yvdot = -35.5 * d * d * l;
  c.Zwdot = -35.5 * d * d * l;
  c.Kpdot = -0.0704 * d * d * d * d * l;
  c.Mqdot = -4.88 * d * d * l * l * l;
  c.Nrdot = -4.88 * d * d * l * l * l;
  // Axial drag scales with frontal area; cross-flow terms with planform area d*l and lever arms.
  c.Xuu = -1.62 * d * d;
  c.Yvv = -1310.0 * d * l;
  c.Zww = -1310.0 * d * l;
  c.Yrr = 0.632 * d * l * l * l;
  c.Zqq = -0.632 * d * l * l * l;
  c.Kpp = -0.130 * d * d * d * d * l;
  c.Mww = 3.18 * d * l * l;
  c.Nvv = -3.18 * d * l * l;
  c.Mqq = -188.0 * d * l * l * l * l;
  c.Nrr = -94.0 * d * l * l * l * l;
  c.Yuv = -28.6 * d * l;
  c.Zuw = -28.6 * d * l;
  c.Yur = 5.22 * d * l * l;
  c.Zuq = -5.22 * d * l * l;
  c.Muw = 24.0 * d * l * l;
  c.Nuv = -24.0 * d * l * l;
  c.Muq = -2.0 * d * l * l * l;
  c.Nur = -2.0 * d * l * l * l;
  // Fins keep REMUS's area; their lever arm grows with the hull.
  c.Yuudr = 9.64;
  c.Zuuds = -9.64;
  c.Muuds = -6.15 * l;
  c.Nuudr = -6.15 * l;
  // Thrust that balances axial drag at the 2 m/s top speed.
  c.max_thrust_n = -c.Xuu * 2.0 * 2.0;
  return c;
}

BodyWrench hydrodynamicWrench(const HullCoefficients& c, const Eigen::Matrix<double, 6, 1>& nu, double rudder_rad,
                              double stern_plane_rad) {
  const double u = nu[0], v = nu[1], w = nu[2], p = nu[3], q = nu[4], r = nu[5];
  const double uu = u * std::abs(u);
  BodyWrench out;
  out.force.x() = c.Xuu * u * std::abs(u);
  out.force.y() = c.Yvv * v * std::abs(v) + c.Yrr * r * std::abs(r) + c.Yuv * u * v + c.Yur * u * r + c.Yuudr * uu * rudder_rad;
  out.force.z() = c.Zww * w * std::abs(w) + c.Zqq * q * std::abs(q) + c.Zuw * u * w + c.Zuq * u * q + c.Zuuds * uu * stern_plane_rad;
  out.moment.x() = c.Kpp * p * std::abs(p);
  out.moment.y() = c.Mww * w * std::abs(w) + c.Mqq * q * std::abs(q) + c.Muw * u * w + c.Muq * u * q + c.Muuds * uu * stern_plane_rad;
  out.moment.z() = c.Nvv * v * std::abs(v) + c.Nrr * r * std::abs(r) + c.Nuv * u * v + c.Nur * u * r + c.Nuudr * uu * rudder_rad;
  return out;
}

}  // namespace starfish::sim
