// VortexSegmentArrays: straight vortex segments in structure-of-arrays form, and their velocity at
// eight targets at once, the SIMD form of VortexSegmentVelocity (panel_kernels.h). Filled by
// DirectEvaluator (every segment of a call) and TreeEvaluator (its near field, in tree order).
//
// Per target the segments are summed in index order, one term each, as the scalar loop would;
// only the term is rearranged to need three square roots and one division instead of three and
// four (kernels_simd_test.cc: within 1e-13 of the scalar kernel relative to the velocity):
//   v = gamma/(4 pi) (r1 x r2) (r0.r1 |r2| - r0.r2 |r1|) / (|r1| |r2| sqrt(|r1 x r2|^4 + rc^4 |r0|^4)),
// which is the scalar kernel's cr k / (l0^2 sqrt(h^4 + rc^4)) with h^2 = |r1 x r2|^2 / l0^2
// multiplied through. Its edge cases are the scalar kernel's: zero for a segment shorter than
// 1e-14 m, for a target on an end point and for a target on the line without a core.
// The source file is compiled without floating-point contraction, so every dispatched version
// (target_lanes.h) gives the same bits.
#pragma once

#include <vector>

#include "solver/geometry/vec.h"
#include "solver/kernels/target_lanes.h"

namespace upanel {

class VortexSegmentArrays {
 public:
  void Reserve(int n);
  void Clear();  // keeps the storage
  // A segment with its own Vatistas core radius `core` [m].
  void Add(const Vec3& a, const Vec3& b, double gamma, double core);
  int size() const { return static_cast<int>(gamma_.size()); }

  // u_l += sum over j in [begin, end) of gamma_j VortexSegmentVelocity(a_j, b_j, x_l, core_j),
  // for each of the eight lanes l.
  void AddVelocities(int begin, int end, const TargetLanes& x, VelocityLanes* u) const;

 private:
  std::vector<double> ax_, ay_, az_, bx_, by_, bz_, gamma_, rc4_;  // rc4_: core^4
};

}  // namespace upanel
