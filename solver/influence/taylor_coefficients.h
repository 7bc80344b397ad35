// TaylorCoefficients: the Cartesian Taylor coefficients of the Laplace kernel G = 1/|x - y| in
// the source point y, a_k(R) = (1/k!) D_y^k G at R = x - c, for every multi-index k with
// |k| <= order. TreeEvaluator expands a cell's sources about its centre c with them:
//   G(x - c - d) = sum_k d^k a_k(R),
// so a cell's moments m_k = sum_j s_j d_j^k (d_j = y_j - c) give its far field as sum_k m_k a_k.
// Every kernel of panel_kernels.h is a derivative of G (point source, point doublet, vortex
// element), and D_x = -D_y gives the gradients from the coefficients one order higher:
//   d/dx_b a_k = -(k_b + 1) a_{k + e_b}.
//
// The coefficients follow from the recurrence of the 1/r kernel (Lindsay & Krasny, J. Comput.
// Phys. 172, 2001, with their smoothing parameter zero):
//   |k| r^2 a_k - (2|k| - 1) sum_i R_i a_{k - e_i} + (|k| - 1) sum_i a_{k - 2 e_i} = 0,
// a_0 = 1/r; terms with a negative index are absent. It costs O(1) per coefficient.
//
// Multi-indices are numbered in graded order (all of |k| = 0, then 1, ...), so the first
// Count(p) entries are those of order <= p for any p <= order.
#pragma once

#include <array>
#include <vector>

#include "solver/geometry/vec.h"
#include "solver/kernels/target_lanes.h"

namespace upanel {

class TaylorCoefficients {
 public:
  explicit TaylorCoefficients(int order);

  // Number of multi-indices with |k| <= p.
  static constexpr int Count(int p) { return (p + 1) * (p + 2) * (p + 3) / 6; }
  int order() const { return order_; }
  int size() const { return static_cast<int>(index_.size()); }
  const std::array<int, 3>& Index(int n) const { return index_[n]; }
  // The number of k + e_b (or -1 beyond `order`).
  int Raised(int n, int b) const { return raised_[n][b]; }
  // For building monomials d^k: k = Lowered(n) + e_{LoweredAxis(n)} (n > 0).
  int Lowered(int n) const { return lowered_[n]; }
  int LoweredAxis(int n) const { return lowered_axis_[n]; }

  // a_k(R) for all |k| <= order into `a` (size()). R must be non-zero.
  void Evaluate(const Vec3& r, double* a) const;
  // The same for eight R at once (SIMD across the lanes): a[k * kLanes + l] = a_k(R_l).
  void EvaluateLanes(const TargetLanes& r, double* a) const;
  // d^k for all |k| <= order into `mono` (size()).
  void Monomials(const Vec3& d, double* mono) const;

 private:
  int order_;
  std::vector<std::array<int, 3>> index_;
  std::vector<std::array<int, 3>> raised_, minus1_, minus2_;
  std::vector<int> lowered_, lowered_axis_;
  // The recurrence as flat tables for EvaluateLanes: per coefficient, its three a_{k - e_i} and
  // a_{k - 2 e_i} (index 0, a_0, with a zero weight where absent) and the weights of the two sums.
  std::vector<int> lane_minus1_, lane_minus2_;
  std::vector<double> lane_use1_, lane_use2_, lane_c1_, lane_c2_;
};

}  // namespace upanel
