#include "solver/influence/taylor_coefficients.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace upanel {

TaylorCoefficients::TaylorCoefficients(int order) : order_(order) {
  if (order < 0) throw std::invalid_argument("TaylorCoefficients: order must be >= 0");
  for (int n = 0; n <= order; ++n)
    for (int kx = n; kx >= 0; --kx)
      for (int ky = n - kx; ky >= 0; --ky) index_.push_back({kx, ky, n - kx - ky});
  const int count = size();
  auto find = [&](std::array<int, 3> k) {
    if (k[0] < 0 || k[1] < 0 || k[2] < 0 || k[0] + k[1] + k[2] > order) return -1;
    for (int m = 0; m < count; ++m)
      if (index_[m] == k) return m;
    return -1;
  };
  raised_.resize(count);
  minus1_.resize(count);
  minus2_.resize(count);
  lowered_.assign(count, -1);
  lowered_axis_.assign(count, -1);
  for (int m = 0; m < count; ++m) {
    for (int i = 0; i < 3; ++i) {
      std::array<int, 3> k = index_[m];
      k[i] += 1;
      raised_[m][i] = find(k);
      k[i] -= 2;
      minus1_[m][i] = find(k);
      k[i] -= 1;
      minus2_[m][i] = find(k);
      if (lowered_[m] < 0 && minus1_[m][i] >= 0) {
        lowered_[m] = minus1_[m][i];
        lowered_axis_[m] = i;
      }
    }
  }
  for (int m = 0; m < count; ++m) {
    const int n = index_[m][0] + index_[m][1] + index_[m][2];
    for (int i = 0; i < 3; ++i) {
      lane_minus1_.push_back(std::max(minus1_[m][i], 0));
      lane_use1_.push_back(minus1_[m][i] >= 0 ? 1.0 : 0.0);
      lane_minus2_.push_back(std::max(minus2_[m][i], 0));
      lane_use2_.push_back(minus2_[m][i] >= 0 ? 1.0 : 0.0);
    }
    lane_c1_.push_back(n > 0 ? (2.0 * n - 1.0) / n : 0.0);
    lane_c2_.push_back(n > 0 ? (n - 1.0) / n : 0.0);
  }
}

namespace {

// The recurrence of Evaluate, lane by lane; the weights 0 and 1 stand for absent and present
// terms, so that every lane runs the same instructions.
UPANEL_SIMD_CLONES
void EvaluateRecurrenceLanes(int count, const int* __restrict minus1, const int* __restrict minus2,
                             const double* __restrict use1, const double* __restrict use2,
                             const double* __restrict c1, const double* __restrict c2,
                             const TargetLanes& r, double* __restrict a) {
  double inv_r2[kLanes];
#pragma omp simd
  for (int l = 0; l < kLanes; ++l) {
    inv_r2[l] = 1.0 / (r.x[l] * r.x[l] + r.y[l] * r.y[l] + r.z[l] * r.z[l]);
    a[l] = std::sqrt(inv_r2[l]);
  }
  for (int m = 1; m < count; ++m) {
    const int* m1 = minus1 + 3 * m;
    const int* m2 = minus2 + 3 * m;
    const double* u1 = use1 + 3 * m;
    const double* u2 = use2 + 3 * m;
    const double* a1x = a + m1[0] * kLanes;
    const double* a1y = a + m1[1] * kLanes;
    const double* a1z = a + m1[2] * kLanes;
    const double* a2x = a + m2[0] * kLanes;
    const double* a2y = a + m2[1] * kLanes;
    const double* a2z = a + m2[2] * kLanes;
    double* am = a + m * kLanes;
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
      const double s1 = u1[0] * r.x[l] * a1x[l] + u1[1] * r.y[l] * a1y[l] + u1[2] * r.z[l] * a1z[l];
      const double s2 = u2[0] * a2x[l] + u2[1] * a2y[l] + u2[2] * a2z[l];
      am[l] = (c1[m] * s1 - c2[m] * s2) * inv_r2[l];
    }
  }
}

}  // namespace

void TaylorCoefficients::EvaluateLanes(const TargetLanes& r, double* a) const {
  EvaluateRecurrenceLanes(size(), lane_minus1_.data(), lane_minus2_.data(), lane_use1_.data(),
                          lane_use2_.data(), lane_c1_.data(), lane_c2_.data(), r, a);
}

void TaylorCoefficients::Evaluate(const Vec3& r, double* a) const {
  const double r2 = r.squaredNorm();
  const double inv_r2 = 1.0 / r2;
  a[0] = std::sqrt(inv_r2);
  const int count = size();
  for (int m = 1; m < count; ++m) {
    const int n = index_[m][0] + index_[m][1] + index_[m][2];
    double s1 = 0.0, s2 = 0.0;
    for (int i = 0; i < 3; ++i) {
      if (minus1_[m][i] >= 0) s1 += r[i] * a[minus1_[m][i]];
      if (minus2_[m][i] >= 0) s2 += a[minus2_[m][i]];
    }
    a[m] = ((2 * n - 1) * s1 - (n - 1) * s2) * inv_r2 / n;
  }
}

void TaylorCoefficients::Monomials(const Vec3& d, double* mono) const {
  mono[0] = 1.0;
  const int count = size();
  for (int m = 1; m < count; ++m) mono[m] = mono[lowered_[m]] * d[lowered_axis_[m]];
}

}  // namespace upanel
