// Force and moment coefficients, and the reference values that make them non-dimensional.
// Filled by SurfaceLoads; written by the case runner to history.csv.
//
// Axes and signs (body axes x aft, y starboard, z up):
// - force_body: (CX, CY, CZ) = F_body / (q S), q = rho V_ref^2 / 2.
// - wind axes from the relative wind w at the reference point (alpha = atan2(w_z, w_x),
//   beta = asin(w_y/|w|)): CD along w, CL along (w x y_body) normalised (up for small alpha),
//   CY_wind = CL_dir x CD_dir (starboard). When the reference point does not move relative to the
//   air (hover), wind axes coincide with body axes at alpha = beta = 0.
// - moments about the reference point, conventional flight-mechanics signs:
//   Cl (roll)  = -M_x / (q S b): right wing down positive;
//   Cm (pitch) = +M_y / (q S c): nose up positive;
//   Cn (yaw)   = -M_z / (q S b): nose right positive.
#pragma once

#include "solver/geometry/vec.h"

namespace upanel {

struct ReferenceValues {
  double area = 0.0;                // S [m^2]
  double chord = 0.0;               // c [m]
  double span = 0.0;                // b [m]
  double speed = 0.0;               // V_ref [m/s]
  Vec3 point_body = Vec3::Zero();   // moment reference point [m]
};

struct Coefficients {
  Vec3 force_body = Vec3::Zero();   // CX, CY, CZ
  // The moment about the reference point over q S [m], body axes: the vector Cl, Cm and Cn are
  // made from (and what a moment about another point, a rotor hub, is computed from).
  Vec3 moment_body = Vec3::Zero();
  double CL = 0.0, CD = 0.0, CY = 0.0;
  double Cl = 0.0, Cm = 0.0, Cn = 0.0;
  double alpha = 0.0, beta = 0.0;   // of the relative wind at the reference point [rad]
};

}  // namespace upanel
