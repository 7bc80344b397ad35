// Influence kernels of the 2-D mode: constant-strength source and doublet line panels and
// regularised point vortices, in the (x, z) plane of whatever frame the caller uses.
//
// Sign conventions (shared by everything in solver/two_d):
//   * A panel runs from node a to node b; its tangent is t = (b - a)/|b - a| and its normal is
//     n = (t_z, -t_x) (t turned clockwise by 90 deg when x points right and z up). Body contours
//     in Selig order (upper TE -> LE -> lower TE) run counter-clockwise, so n points into the fluid.
//   * Doublet: the potential jumps by +mu from the -n side to the +n side,
//     phi(+n) - phi(-n) = mu. Its potential is mu/(2 pi) times the angle the panel subtends,
//     which makes it equal, velocity for velocity, to a point vortex +mu at b and -mu at a
//     (circulations about +y, see below).
//   * Source: strengths follow the paper's Eq. 14, sigma = -n.(V0 + Omega x r) = n.v_onset, and
//     the potential of a panel is phi = -sigma/(2 pi) * Int ln r ds: a positive sigma is a sink.
//     This is the 2-D counterpart of the paper's Eq. 13 source term +sigma/(4 pi r). (Writing
//     +sigma/(2 pi) Int ln r together with Eq. 14 would double, not cancel, the onset flow's normal
//     component; the two signs must go together.)
//   * Circulation is positive about +y, y = z x x, which points into the page when x points right
//     and z up: clockwise on the page, the sense of a lifting airfoil's bound vortex and of
//     nose-up pitch. A vortex G at x_v induces v = G/(2 pi) (dz, -dx)/r^2, d = x - x_v, and has the
//     potential -G/(2 pi) atan2(dz, dx).
//
// Edge cases: potentials are finite everywhere (the source potential at a panel end uses
// 0 ln 0 = 0); a doublet potential evaluated exactly on its own panel returns the +n side limit,
// so callers needing the inner limit of a self-influence use kDoubletSelfInner instead. Source
// velocities diverge logarithmically at panel ends; vortex velocities are regularised by the core.
#pragma once

#include "solver/geometry/vec.h"

namespace upanel::two_d {

// Cross product z-component equivalent in the (x, z) plane: u_x v_z - u_z v_x.
inline double Cross2(const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); }

// A straight panel from a to b with derived geometry.
struct LinePanel {
  Vec2 a = Vec2::Zero(), b = Vec2::Zero();
  Vec2 centre = Vec2::Zero();
  Vec2 tangent = Vec2::Zero();  // (b - a)/length
  Vec2 normal = Vec2::Zero();   // (t_z, -t_x)
  double length = 0.0;

  static LinePanel FromEnds(const Vec2& a, const Vec2& b);
};

// Inner-side limit of a doublet panel's potential at its own centre, per unit mu.
constexpr double kDoubletSelfInner = -0.5;

// Potential at x of the doublet segment a -> b per unit mu (jump +1 towards the +n side):
// the signed angle the segment subtends at x, over 2 pi. Needs no LinePanel, so wake chains use it.
double DoubletSegmentPotential(const Vec2& a, const Vec2& b, const Vec2& x);
inline double DoubletPanelPotential(const LinePanel& p, const Vec2& x) {
  return DoubletSegmentPotential(p.a, p.b, x);
}

// Potential at x of the doublet segment a -> b whose strength varies linearly from mu_a at a to
// mu_b at b (a uniform vortex sheet of strength (mu_b - mu_a)/|b - a| plus end vortices), as the
// two coefficients: phi = at_a * mu_a + at_b * mu_b.
struct LinearDoubletPotential {
  double at_a = 0.0, at_b = 0.0;
};
LinearDoubletPotential LinearDoubletSegmentPotential(const Vec2& a, const Vec2& b, const Vec2& x);

// Potential at x of a semi-infinite doublet sheet that starts at `start` and runs to infinity
// along the unit vector `direction`, oriented as the segment (far end) -> start, per unit mu.
double SemiInfiniteDoubletPotential(const Vec2& start, const Vec2& direction, const Vec2& x);

// Potential and velocity at x of the source panel, per unit sigma in the paper's convention
// (sigma > 0 is a sink: phi = -1/(2 pi) Int ln r ds).
double SourcePanelPotential(const LinePanel& p, const Vec2& x);
Vec2 SourcePanelVelocity(const LinePanel& p, const Vec2& x);

// Velocity at x of a point vortex at `vortex` with circulation `circulation` (about +y), with the
// Vatistas n = 2 core: v_theta = G r / (2 pi sqrt(r^4 + rc^4)). rc = 0 gives the singular vortex;
// the vortex induces nothing at its own centre.
Vec2 VortexVelocity(const Vec2& vortex, double circulation, double core_radius, const Vec2& x);

}  // namespace upanel::two_d
