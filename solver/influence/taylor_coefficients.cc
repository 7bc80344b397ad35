#include "solver/influence/taylor_coefficients.h"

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
