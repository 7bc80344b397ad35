// Trefftz-plane induced drag: the far-field check of the near-field (pressure-integrated) drag.
// Called by Simulation after each solve; written to history.csv as CDi_trefftz.
//
// Which wake: the shedding lines as they are now, each edge carrying its Kutta doublet
// mu_upper - mu_lower (the newest wake row), projected along the relative wind onto a plane
// normal to it, and continued downstream as a straight, flat sheet. This is the classic Trefftz
// analysis of the wing's present circulation (what VLM and panel codes report); it does not see
// the rolled-up shape of the wake, and for unsteady motion it is the quasi-steady induced drag of
// the instantaneous circulation (the shed spanwise vorticity is left out).
//
// In the plane the sheet trace is a chain of segments with constant potential jump mu_j (the
// jump from its lower to its upper side). The kinetic energy of the cross-flow per unit length
// is the drag: D_i = -(rho / 2) sum_j mu_j w_j L_j, w_j the cross-flow velocity along segment j's
// upper-side normal at its midpoint, induced by the whole trace (a constant-jump segment is a
// pair of opposite 2-D point vortices at its ends). Segments shorter than 1e-12 of the longest
// (collapsed by the projection) are skipped.
#pragma once

#include <vector>

#include "solver/geometry/mesh.h"
#include "solver/geometry/panel.h"
#include "solver/loads/coefficients.h"

namespace upanel {

struct TrefftzLoads {
  double CDi = 0.0;  // induced drag D_i / (q S), q = rho V_ref^2 / 2
  // Lift from the same trace, rho V_ref times the circulation integrated along it (projected on
  // the lift direction of the wind axes) over q S: the lift that goes with CDi when the two are
  // compared as a span efficiency e = CL^2 / (pi AR CDi).
  double CL = 0.0;
};

// `edge_mu[l][k]`: the doublet shed from edge k of shedding line l [m^2/s]; `panels_body` the
// mesh's panels in the body frame (for the upper side's normal); `wind_body` the relative wind
// direction (the onset velocity at the reference point; zero gives zero loads).
TrefftzLoads TrefftzPlaneLoads(const Mesh& mesh, const std::vector<Panel>& panels_body,
                               const std::vector<std::vector<double>>& edge_mu,
                               const Vec3& wind_body, const ReferenceValues& reference);

}  // namespace upanel
