// SurfaceGradient: the tangential gradient, at every panel centroid, of a quantity given as one
// value per panel (the doublet mu, whose surface gradient is the perturbation velocity along the
// surface). Built once per body geometry by SurfaceLoads; each evaluation is a fixed stencil.
//
// Why it is built this way (issue 7: a thin wing on 8 chordwise panels had a leading-edge Cp of
// -16 and a lift slope twice the converged one):
// - Distances are measured along the surface. A neighbour is unfolded into the panel's plane
//   about their shared edge (turned about it until both lie flat, side by side), so across a thin
//   nose the upper and lower leading-edge panels sit one surface arc apart. The straight
//   centroid-to-centroid offset used before put them about a third of that apart, and its 1/d^2
//   least-squares weight let that one neighbour set the gradient.
// - Interior panels use the Green-Gauss form, grad mu = (1/A) sum over edges of L_e n_e mu_e,
//   with mu_e linear between the two centroids along the unfolded line. It is the exact mean
//   gradient over the panel of that edge reconstruction, so the chordwise velocities sum, panel
//   by panel, to the jump of mu across the section: the integrated pressure lift stays consistent
//   with the circulation on coarse meshes. A three-point (quadratic) derivative at the centroid,
//   as in the 2-D mode, is formally second order but overshoots across an under-resolved nose:
//   on an AR 8 NACA 0006 wing with 8 chordwise panels it gave a lift slope 5.4 % above the
//   40-panel one, this form 1.0 % below (and surface Cp closer to the fine-mesh values).
// - Interior panels whose centroid-to-centroid lines miss a shared edge's midpoint by more than
//   1 % of the edge (kGreenGaussMiss: an unstructured triangle mesh, a junction, a tip, a pole)
//   leave Green-Gauss: its edge value sits where the line crosses, so its gradient of a linear mu
//   is off by about four times the miss on a triangle. A quadrilateral takes the weighted
//   least-squares plane through its edge neighbours (which face each other in pairs: a central
//   difference). A triangle's three neighbours do not face each other, and the plane through
//   them is first order; it takes a weighted least-squares quadratic over two rings of
//   neighbours with its constant free (the panel's own value one sample, not a pin). On a sphere
//   meshed by Gmsh (1384 triangles, misses of 1-20 %) Cp was off by up to 0.40 with Green-Gauss,
//   0.074 with the plane, 0.033 with the quadratic (rms 0.055 / 0.011 / 0.0077). The free
//   constant matters at Gmsh's pole slivers, whose own mu a constant-strength panel gets least
//   accurately (1 % off at 0.10 R). A triangle whose stencil turns by more than 30 degrees (a
//   tip cap's corner, beside the upper and lower surfaces) keeps the plane: the quadratic assumes
//   a smooth surface over both rings. Structured wing strips miss by under 1 % and keep
//   Green-Gauss; the builder's wings and rotors, whose only triangles are cap corners, did not
//   move. The builder's sphere, whose poles are fans of thin triangles, moved the other way:
//   worst |dCp| 0.0032 -> 0.0053 on 24 x 24, 0.0011 -> 0.0014 on 48 x 48 (order 1.9).
// - Boundary panels (an edge without a neighbour: a shedding edge, where mu jumps, or an open
//   edge) cannot close the edge sum. They use a weighted (1/d^2) least-squares quadratic,
//   mu - mu_i = g.x + x'Hx/2, over their edge neighbours and those neighbours' neighbours
//   (unfolded through both hinges): at a trailing edge, a one-sided second-order difference as
//   in the 2-D mode. Too few or collinear points (or nearly collinear: the scaled design's pivots
//   below 1e-3 of the largest, kFitConditioning): the linear fit of the edge neighbours, and with
//   fewer than two independent directions its minimum-norm solution.
// - Panels of a thin sheet (Component::thin): Green-Gauss over every edge, with the value on a
//   shedding edge equal to the panel's own (the wake continues it) and zero on a free edge (a
//   sheet's leading edge or tip, round which the potential is continuous). The chordwise sum
//   over a strip then telescopes to the trailing-edge value.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "solver/geometry/mesh.h"
#include "solver/geometry/mesh_topology.h"
#include "solver/geometry/panel.h"

namespace upanel {

class SurfaceGradient {
 public:
  // `panels` must be the mesh's panels in one frame (the body frame); the gradient comes out in
  // that frame.
  SurfaceGradient(const Mesh& mesh, const MeshTopology& topology, const std::vector<Panel>& panels);

  // Tangential gradient of `values` at panel i's centroid [values per m], in the panels' frame.
  Vec3 At(int panel, const Eigen::VectorXd& values) const;

  // Stencil of panel i (for tests and diagnostics): panel ids and, per id, the (l, m) unfolded
  // offset from panel i's centroid [m]; and whether the boundary panel's quadratic fit was used.
  const std::vector<int>& StencilIds(int panel) const { return ids_[panel]; }
  const std::vector<Vec2>& StencilOffsets(int panel) const { return offsets_[panel]; }
  bool Quadratic(int panel) const { return quadratic_[panel]; }

 private:
  const std::vector<Panel>& panels_;
  std::vector<std::vector<int>> ids_;
  std::vector<std::vector<Vec2>> offsets_;
  // Per panel: the 2 x n matrix mapping (value_j - value_i) to the gradient along (l, m).
  std::vector<Eigen::Matrix<double, 2, Eigen::Dynamic>> weights_;
  std::vector<bool> quadratic_;
  std::vector<Vec2> self_;  // per panel: weight of value_i itself (a sheet's free edges)
};

}  // namespace upanel
