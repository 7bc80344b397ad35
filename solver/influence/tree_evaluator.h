// TreeEvaluator: the InfluenceEvaluator that sums far sources through an octree of multipole
// moments (Barnes-Hut), O(M log N) for M targets and N sources instead of DirectEvaluator's O(M N).
// Made by InfluenceEvaluator::Create for InfluenceOptions::Method::kTree.
//
// Each call builds an octree over the centres of its sources (panel centroids, segment midpoints;
// at most kLeafSize per leaf) and, per cell, the Cartesian Taylor moments of order <= kOrder about
// the mean of its members' centres (taylor_coefficients.h):
//   - a source panel is the point source sigma*A at its centroid,
//   - a doublet panel is the point doublet mu*A*n at its centroid,
//   these being exactly what DirectEvaluator (panel_kernels.h) uses beyond far_field_factor
//   panel diameters, so the tree converges to the direct sum, not to a different model;
//   - a vortex segment is the vortex element gamma*(b - a) spread uniformly along a -> b: its
//   moments are the segment averages of d^k, taken exactly by 3-point Gauss-Legendre (exact to
//   degree 5 >= kOrder). Its far field is therefore that of the straight filament, without
//   the Vatistas core, whose factor h^2/sqrt(h^4 + rc^4) differs from 1 by rc^4 / (2 h^4).
//
// A target x takes a cell's expansion when the cell passes the opening test
//   radius < theta * |x - c|      (radius: the farthest reach of any of its sources from c)
// and x lies beyond every member's own far-field switch (far_field_factor diameters of a panel),
// so that no source DirectEvaluator would evaluate exactly is approximated. The truncation error
// of an accepted cell is bounded by |its strength| / |x - c|^m * theta^(kOrder + 1) / (1 - theta),
// m the kernel's decay; theta is the one accuracy parameter. Every other source, in the leaves
// reached, is summed with the same kernel calls as DirectEvaluator (with the vortex core), so
// close interactions are unchanged.
//
// Targets are shared among OpenMP threads, one target per thread, each walking the tree in a
// fixed order: the result does not depend on the thread count.
#pragma once

#include "solver/influence/influence_evaluator.h"

namespace upanel {

class TreeEvaluator : public InfluenceEvaluator {
 public:
  static constexpr int kOrder = 4;      // highest moment order kept
  static constexpr int kLeafSize = 16;  // sources per leaf cell

  TreeEvaluator(double far_field_factor, double theta)
      : far_field_factor_(far_field_factor), theta_(theta) {}

  std::vector<Vec3> Velocity(const VelocitySources& sources,
                             std::span<const Vec3> targets) const override;
  std::vector<double> Potential(const PotentialSources& sources,
                                std::span<const Vec3> targets) const override;

 private:
  struct Tree;  // the octree of one call's sources, tree_evaluator.cc

  double far_field_factor_;
  double theta_;
};

}  // namespace upanel
