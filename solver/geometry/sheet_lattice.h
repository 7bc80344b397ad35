// SheetLattice: where the flow-tangency condition of each thin-sheet panel is applied, and where
// its doublet value sits along the chord. Built once per body geometry (body frame) from the
// mesh's strips; used by Simulation (the Neumann rows' collocation points) and SurfaceLoads (the
// doublet moved to the centroid for dmu/dt). Thick panels: the centroid, no offset.
//
// Why not the centroid. A constant-doublet sheet is a vortex lattice with a vortex on every panel
// edge. Tangency at the panel midpoints is the lumped-vortex rule (vortex at 1/4, collocation at
// 3/4) on elements shifted a quarter panel forward, so the discrete plate runs from h/4 ahead of
// the leading edge to h/4 ahead of the trailing edge, where the wake leaves: the steady lift is
// exact (the shift does not change it), but the added mass is that of a longer plate and
// converges only as 1/N (AR 40 heave at k 0.5: |cl| 12 % high on 10 cosine panels, 4.6 % on 40).
// Here each strip is read as a lumped-vortex lattice of elements L_k that ends exactly at the
// trailing edge: with h_k the panels' chordwise lengths and x_k their leading edges,
//   x_{k+1} - x_k = h_k = 3 L_k / 4 + L_{k+1} / 4,   L_{N-1} = 4 h_{N-1} / 3,
// solved from the trailing edge forward, and panel k's tangency point is x_k + L_k / 2 (the 3/4
// point of element k). Its doublet is then the potential jump at x_k + 3 L_k / 4 (the element's
// end). In a 2-D model of the heaving plate this converges as the lumped-vortex rule does (k 0.5:
// 2.110, 2.098, 2.095 on 10, 20, 40 cosine panels; midpoints 2.221, 2.159, 2.127); the steady lift
// of cosine-spaced plates moves by +0.3 % at 10 panels, +0.02 % at 40.
// Applied on sheet strips whose last panel sheds from a trailing edge and whose element lengths
// stay positive; other sheet panels keep their centroids.
#pragma once

#include <vector>

#include "solver/geometry/mesh.h"
#include "solver/geometry/panel.h"

namespace upanel {

class SheetLattice {
 public:
  SheetLattice(const Mesh& mesh, const std::vector<Panel>& panels_body);

  // Where panel i's boundary condition is applied [m, body frame]: on the panel's mean plane.
  const Vec3& collocation_body(int panel) const { return collocation_[panel]; }
  // From panel i's centroid to the point its doublet value describes [m, body frame].
  const Vec3& doublet_offset_body(int panel) const { return doublet_offset_[panel]; }

 private:
  std::vector<Vec3> collocation_;
  std::vector<Vec3> doublet_offset_;
};

}  // namespace upanel
