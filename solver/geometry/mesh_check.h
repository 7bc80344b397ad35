// MeshCheck: validates a Mesh against the conventions of mesh.h before a run, so that a wrong
// mesh fails loudly with the component, panel and nodes at fault instead of producing a plausible
// but wrong solution (a flipped panel changes the sign of its source term; an open body leaks
// potential; a swapped shedding line flips the Kutta condition).
//
// CheckMesh checks, in this order, and throws MeshError at the first failure:
//  1. structure: node indices in range; every panel in exactly one component; a triangle repeats
//     its last node (i3 == i2 or i3 == i0) and no other; transpiration empty or one per panel;
//  2. zero-area panels: area < 1e-12 * (component size)^2, size = its bounding-box diagonal (a
//     triangle has the area of its three corners, so the triangles of a pointed tip pass);
//  3. open bodies: every edge of a component is shared by exactly two of its panels (edges of
//     zero length, as a triangle's repeated node makes, are ignored); a thin component
//     (Component::thin, an open sheet) may have edges of one panel, but none of three or more;
//  4. inverted panels: a panel that traverses every one of its shared edges in the same direction
//     as the neighbour across it (its normal disagrees with all its neighbours);
//  5. inconsistent normals: two panels that traverse a shared edge in the same direction;
//  6. inverted components: a closed component whose enclosed signed volume is negative (every
//     normal points into the body); not for a thin component, which encloses nothing;
//  7. shedding lines: sizes, indices in range, upper_panels[k] and lower_panels[k] both contain
//     edge k = (nodes[k], nodes[k+1]) and lie on the sides the convention says: the upper panel
//     traverses nodes[k] -> nodes[k+1], the lower one nodes[k+1] -> nodes[k]. (The wake panel
//     (nodes[k], nodes[k] + d, nodes[k+1] + d, nodes[k+1]) traverses the edge as
//     nodes[k+1] -> nodes[k]; the upper surface and the wake must form one consistently oriented
//     sheet for the wake normal to point to the upper side.) lower_panels[k] is -1 exactly when
//     upper_panels[k] belongs to a thin component (a sheet edge has one side), and a thin
//     component's panel is never a lower panel.
// Components are checked one at a time: a component is a closed body (or a sheet) on its own, so
// edges shared between components do not close each other; except the components of one
// assembly (Component::assembly, a wing joined to a fuselage), which items 3-6 check as the one
// closed surface they form together.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "solver/geometry/mesh.h"

namespace upanel {

class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MeshCheckOptions {
  // Accept open edges that lie on the plane y = 0 (both nodes within 1e-9 * component size of
  // it), for half bodies meant for a solver that images them in a symmetry plane. The volume of
  // such a component is then measured against the plane, which closes it.
  bool symmetry_plane_y0 = false;
};

// Throws MeshError describing the first violation found; returns normally for a valid mesh.
void CheckMesh(const Mesh& mesh);
void CheckMesh(const Mesh& mesh, const MeshCheckOptions& options);

// Enclosed signed volume of a component [m^3], positive when the normals point out of it: the
// divergence theorem, V = 1/3 sum (mean corner - reference) . (d1 x d2) / 2, which is exact for
// the bilinear surfaces the quadrilaterals span (see the .cc). Meaningful for closed components,
// or with `about_plane_y0` for a half body open on y = 0.
double ComponentVolume(const Mesh& mesh, int component, bool about_plane_y0 = false);

// The same for the surface several components close together (an assembly), about one common
// reference point.
double SurfaceVolume(const Mesh& mesh, const std::vector<int>& components,
                     bool about_plane_y0 = false);

// The closed surfaces of a mesh: each component on its own, except that the components of one
// assembly (Component::assembly >= 0) form one surface, listed in component order.
std::vector<std::vector<int>> ClosedSurfaces(const Mesh& mesh);

// Sum of the panel areas of a component [m^2] (|d1 x d2| / 2 per panel, as Panel defines it).
double ComponentArea(const Mesh& mesh, int component);

}  // namespace upanel
