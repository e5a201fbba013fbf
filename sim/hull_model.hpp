#pragma once
#include <Eigen/Core>

namespace starfish::sim {

// Hydrodynamic coefficients in Prestero's notation (REMUS 100, MIT thesis 2001, tables 4.x),
// body frame x forward, y starboard, z down. docs/simulator.md gives the values and the scaling.
struct HullCoefficients {
  double length_m, diameter_m;
  double mass_kg;                 // dry hull plus trim weights
  double trim_ballast_kg;         // the droppable emergency ballast (part of mass_kg)
  double buoyancy_kg;             // displaced water
  double cg_below_cb_m;           // righting arm
  Eigen::Vector3d inertia_kg_m2;  // Ixx, Iyy, Izz about the centre of buoyancy
  // Added mass (negative, Prestero's sign convention)
  double Xudot, Yvdot, Zwdot, Kpdot, Mqdot, Nrdot;
  // Quadratic damping and lift
  double Xuu, Yvv, Yrr, Zww, Zqq, Kpp, Mww, Mqq, Nvv, Nrr;
  double Yuv, Yur, Zuw, Zuq, Muw, Muq, Nuv, Nur;
  // Fin lift per u^2 and radian of deflection
  double Yuudr, Zuuds, Muuds, Nuudr;
  double max_thrust_n;

  // REMUS 100 values scaled to the STARFISH hull of the given length and diameter.
  static HullCoefficients starfish(double length_m = 1.6, double diameter_m = 0.2);
};

struct BodyWrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // N, body frame
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // N m, body frame, about the centre of buoyancy
};

// Damping, lift, Munk moment and fin forces for a velocity relative to the water.
// nu = (u, v, w, p, q, r). Fin angles in Prestero's sign: positive rudder yaws the nose to port,
// positive stern plane pitches the nose down.
BodyWrench hydrodynamicWrench(const HullCoefficients& c, const Eigen::Matrix<double, 6, 1>& nu, double rudder_rad,
                              double stern_plane_rad);

}  // namespace starfish::sim
