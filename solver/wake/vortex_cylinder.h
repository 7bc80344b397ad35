// VortexCylinder: a semi-infinite cylinder of tangential vorticity, the far wake of a rotor in
// hover beyond its modelled free wake. Made by Simulation's far-wake closure (simulation.h) from
// the rotor's thrust by momentum theory, and added to the convection of the wake's nodes.
//
// The cylinder starts at the plane through `start` normal to `axis` and extends to infinity along
// `axis`; far inside it the velocity is gamma * axis, at its start plane inside gamma / 2 axially.
// The field is the closed form in complete elliptic integrals of a semi-infinite cylinder
// (E. Branlard and M. Gaunaa, "Cylindrical vortex wake model: right cylinder", Wind Energy 18,
// 2015): with (r, z) the radial distance from the axis and the distance along it from the start
// plane, k^2 = 4 r R / ((R + r)^2 + z^2) and k0^2 = 4 r R / (R + r)^2,
//   u_z = gamma/2 [ (R - r + |R - r|) / (2 |R - r|)
//                   + z k / (2 pi sqrt(r R)) (K(k) + (R - r)/(R + r) Pi(k0^2, k)) ],
//   u_r = -gamma/(2 pi) sqrt(R / r) [ (2 - k^2)/k K(k) - 2/k E(k) ].
// Near the start edge (r = R, z = 0) the sheet's edge makes the velocity grow like log(1/d); points
// closer than `edge_core` to the edge circle are evaluated at that distance.
#pragma once

#include "solver/geometry/vec.h"

namespace upanel {

struct VortexCylinder {
  Vec3 start = Vec3::Zero();     // centre of the start plane [m]
  Vec3 axis = Vec3::UnitZ();     // unit; the cylinder extends (and its inner flow points) this way
  double radius = 1.0;           // [m], > 0
  double gamma = 0.0;            // tangential vorticity per unit length [m/s]
  double edge_core = 0.0;        // [m]

  Vec3 Velocity(const Vec3& x) const;

 private:
  // The closed form at (r, z) with r != R, e_r the unit radial direction.
  Vec3 OffSheet(double r, double z, const Vec3& e_r) const;
};

}  // namespace upanel
