// DirectEvaluator: the InfluenceEvaluator that sums every source at every target with the exact
// kernels (point singularities beyond far_field_factor diameters). Made by
// InfluenceEvaluator::Create for InfluenceOptions::Method::kDirect.
//
// The summation order is fixed and part of the contract, since runs are compared to the bit: per
// target, the uniform stream first, then the source panels in batch order (zero strengths
// skipped), then the vortex segments in batch order; potentials take the doublet panels, then the
// source panels, in batch order. The segments go through the SIMD kernel of
// kernels/vortex_segment_arrays.h, eight targets at a time (its terms agree with
// VortexSegmentVelocity's to round-off); the panels through the scalar kernels. Blocks of
// targets are shared among OpenMP threads, each target's sum made by one thread in that fixed
// order, so the result does not depend on the thread count.
#pragma once

#include "solver/influence/influence_evaluator.h"

namespace upanel {

class DirectEvaluator : public InfluenceEvaluator {
 public:
  explicit DirectEvaluator(double far_field_factor) : far_field_factor_(far_field_factor) {}

  std::vector<Vec3> Velocity(const VelocitySources& sources,
                             std::span<const Vec3> targets) const override;
  std::vector<double> Potential(const PotentialSources& sources,
                                std::span<const Vec3> targets) const override;

 private:
  double far_field_factor_;
};

}  // namespace upanel
