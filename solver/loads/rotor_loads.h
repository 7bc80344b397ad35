// RotorLoads: a rotor's thrust, torque and power coefficients and figure of merit from the loads
// of its blades (components turning on one ComponentFrame). Called by the case runner for
// history.csv; the blades' Coefficients come from Simulation in body axes.
//
// With T the force along +axis, Q the torque needed to keep the rotor turning (the aerodynamic
// moment about the hub along the axis, against the rotation), A = pi R^2 and Omega R the tip speed:
//   CT = T / (rho A (Omega R)^2),  CQ = Q / (rho A (Omega R)^2 R),  CP = CQ (power Q Omega on
//   rho A (Omega R)^3), FM = CT^(3/2) / (sqrt(2) CP) (ideal over actual power; 0 unless CT, CP > 0).
#pragma once

#include <vector>

#include "solver/loads/coefficients.h"

namespace upanel {

struct RotorCoefficients {
  double CT = 0.0, CQ = 0.0, CP = 0.0, FM = 0.0;
};

struct RotorGeometry {
  Vec3 hub_body = Vec3::Zero();
  Vec3 axis_body = Vec3::UnitZ();  // unit; thrust is positive along it
  double omega = 0.0;              // signed about axis_body [rad/s], != 0
  double radius = 0.0;             // R [m], > 0
};

// `blades`: the Coefficients of the rotor's blades (force_body, moment_body about ref.point_body,
// on q_ref and ref.area).
RotorCoefficients RotorLoads(const std::vector<Coefficients>& blades, const ReferenceValues& ref,
                             const RotorGeometry& rotor);

}  // namespace upanel
