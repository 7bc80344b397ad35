// Influence kernels of constant-strength panels and of vortex segments. Called by the linear
// system (potentials at collocation points) and by the wake (velocities at wake nodes).
//
// Sign conventions, those of Katz & Maskew Eq. 13:
// - Source of unit strength: potential +1/(4 pi) * Int 1/r dS. With sigma = -n.(V0 + Omega x r)
//   (Eq. 14) this is the internal-Dirichlet choice: a positive sigma is a sink.
// - Doublet of unit strength, axis n: potential (1/4 pi) Int n.(x - q)/|x - q|^3 dS, i.e. the
//   signed solid angle / (4 pi): it jumps by +1 crossing the panel toward +n, -> +1/2 just outside
//   (fluid side) and -1/2 just inside. A doublet panel equals a vortex ring of circulation -mu
//   taken in the corner order (counter-clockwise seen from +n); its velocity is computed so.
// Accuracy: exact closed forms (Hess-Smith edge logarithms, Van Oosterom-Strackee solid angle on
// the two triangles of the quadrilateral) within `far_factor` panel diameters of the centroid; a
// point source / point doublet about the area centroid beyond (default 5 diameters, where the
// measured relative error is below 2.5e-3 in potential and 6e-3 in velocity, falling as
// (diameter/r)^2; checked in tests against the exact forms).
// Vortex segments use the Vatistas n = 2 (Scully) core: the Biot-Savart velocity times
// h^2 / sqrt(h^4 + rc^4), h the distance from the segment's line, rc the core radius.
#pragma once

#include "solver/geometry/panel.h"

namespace upanel {

constexpr double kDefaultFarFieldFactor = 5.0;

struct PanelPotentials {
  double source = 0.0;   // potential of a unit source (paper sign)
  double doublet = 0.0;  // potential of a unit doublet
};

// Potentials at x of unit source and doublet on `panel`. `on_panel_inside` asks for the limit at
// the panel's own centroid taken from the inside (doublet -1/2), used for the diagonal.
PanelPotentials PanelPotentialsAt(const Panel& panel, const Vec3& x, bool on_panel_inside = false,
                                  double far_factor = kDefaultFarFieldFactor);
// The doublet potential of a wake panel: its surface is the bilinear one through its corners. A
// rolled-up or helical wake's panels are twisted, and a blade passing close to an older sheet
// (a rotor's next blade, a few millimetres off it) can have collocation points between the two
// triangles' fold and that surface, where the triangles put them on the wrong side (a jump of mu
// between neighbouring collocation points, which the Kutta condition turned into a circulation
// spike some twenty times the blade's). Near such a fold the surface is subdivided on itself.
double DoubletPotential(const Panel& panel, const Vec3& x,
                        double far_factor = kDefaultFarFieldFactor);
// Velocity at x of a unit source (paper sign: a sink for positive strength). Edge logarithms are
// regularised by `core` [m] (r^2 -> r^2 + core^2) so points on an edge stay finite.
Vec3 SourceVelocity(const Panel& panel, const Vec3& x, double core = 0.0,
                    double far_factor = kDefaultFarFieldFactor);
// Velocity at x of a unit doublet, as its vortex ring with Vatistas cores of radius `core`.
Vec3 DoubletVelocity(const Panel& panel, const Vec3& x, double core = 0.0);
// Velocity at x of a straight vortex segment a->b of unit circulation (right-handed about a->b).
Vec3 VortexSegmentVelocity(const Vec3& a, const Vec3& b, const Vec3& x, double core);
// Signed solid angle of triangle (a, b, c) seen from x: positive when x is on the side toward
// which (b - a) x (c - a) points.
double TriangleSolidAngle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& x);

}  // namespace upanel
