// SurfaceProximity: how close points are to the body's panels, for the wake's near-surface
// treatment. Built by Simulation each step from the placed (inertial) panels; asked for every
// wake node before its velocity is evaluated and after it is convected.
//
// Why: the velocity of constant-strength panels is singular at their edges and corners (their
// vortex rings), and a wake node that a blade or a rolled-up sheet brings within a panel size of
// the surface would be flung away by it; a node that ends up inside a thick body puts a wake panel
// across the body, whose doublet potential then jumps between neighbouring collocation points.
// So, with d the distance to the nearest panel (exact point-to-quadrilateral distance, the
// quadrilateral as its two triangles) and delta_p = `standoff` x sqrt(area) of that panel:
// - Evaluation point: a node closer than delta_p to the surface takes the velocity at the point
//   delta_p off the surface above its nearest point (bounded, and the surface flow's direction).
// - Push-out: a node inside a thick body, or closer than delta_p to it, moves to that point.
// - Thin sheets have no inside: a node's step through a sheet is stopped on its side instead.
#pragma once

#include <limits>
#include <vector>

#include "solver/geometry/panel.h"

namespace upanel {

class SurfaceProximity {
 public:
  // panels: the body's panels (any one frame); thick: per panel, whether it bounds a volume.
  SurfaceProximity(const std::vector<Panel>& panels, const std::vector<bool>& thick, double standoff);
  // The same with a standoff of its own per panel (in sqrt(area) units, > 0 each).
  SurfaceProximity(const std::vector<Panel>& panels, const std::vector<bool>& thick,
                   const std::vector<double>& standoff);

  struct Near {
    int panel = -1;             // the nearest panel, -1 when none is within reach
    double distance = 0.0;      // signed along its normal: < 0 inside a thick body [m]
    Vec3 closest = Vec3::Zero();
    Vec3 normal = Vec3::Zero();  // unit: the panel's, or at an edge or corner its panels' blend
    double standoff = 0.0;       // delta there [m], blended alike
  };
  // The nearest panel within `reach` panel sizes (standoff sqrt(area) each) of x, if any.
  Near Nearest(const Vec3& x) const;
  // Where a node at x takes its velocity: x itself, or delta_p off the surface (see above).
  Vec3 EvaluationPoint(const Vec3& x) const;
  // x moved out of a thick body, or to delta_p from it; unchanged when already clear. Counts
  // the moved nodes in *moved when given.
  Vec3 PushedOut(const Vec3& x, int* moved = nullptr) const;
  // A sheet has no inside, but a node must not pass through it (a leading-edge vortex rolling
  // over a thin delta wing): when the step from -> to crosses a sheet panel, the node stops where
  // it would cross, delta_p off the sheet on the side it came from; `to` otherwise.
  Vec3 KeptOnSide(const Vec3& from, const Vec3& to, int* moved = nullptr) const;
  // x moved to delta_p off a sheet on its own side when it is closer than that; unchanged
  // otherwise (and near thick panels, which PushedOut treats).
  Vec3 KeptOff(const Vec3& x, int* moved = nullptr) const;

 private:
  const std::vector<Panel>& panels_;
  std::vector<bool> thick_;
  std::vector<double> standoff_;  // delta_p per panel [m]
  double max_standoff_ = 0.0;
  double min_standoff_ = std::numeric_limits<double>::max();
  Vec3 box_min_ = Vec3::Zero(), box_max_ = Vec3::Zero();  // of all panels, widened by the largest standoff
};

}  // namespace upanel
