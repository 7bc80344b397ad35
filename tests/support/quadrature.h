// Test utility: brute-force Gauss quadrature over a planar quadrilateral (bilinear map), used to
// check the closed-form kernels.
#pragma once

#include <array>
#include <cmath>
#include <functional>
#include <vector>

#include "solver/geometry/vec.h"

namespace upanel::testing {

inline void GaussLegendre(int n, std::vector<double>* x, std::vector<double>* w) {
  x->resize(n);
  w->resize(n);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5));
    for (int it = 0; it < 100; ++it) {
      double p1 = 1.0, p2 = 0.0;
      for (int j = 1; j <= n; ++j) {
        const double p3 = p2;
        p2 = p1;
        p1 = ((2.0 * j - 1.0) * z * p2 - (j - 1.0) * p3) / j;
      }
      const double pp = n * (z * p1 - p2) / (z * z - 1.0);
      const double dz = p1 / pp;
      z -= dz;
      if (std::abs(dz) < 1e-15) {
        (*x)[i] = z;
        (*w)[i] = 2.0 / ((1.0 - z * z) * pp * pp);
        break;
      }
    }
  }
}

// Integral of f(q) dS over the bilinear quadrilateral c0..c3.
template <typename T>
T IntegrateQuad(const std::array<Vec3, 4>& c, int n, const std::function<T(const Vec3&)>& f) {
  std::vector<double> x, w;
  GaussLegendre(n, &x, &w);
  T sum{};
  bool first = true;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double u = 0.5 * (x[i] + 1.0), v = 0.5 * (x[j] + 1.0);
      const Vec3 q = (1 - u) * (1 - v) * c[0] + u * (1 - v) * c[1] + u * v * c[2] + (1 - u) * v * c[3];
      const Vec3 du = (1 - v) * (c[1] - c[0]) + v * (c[2] - c[3]);
      const Vec3 dv = (1 - u) * (c[3] - c[0]) + u * (c[2] - c[1]);
      const double jac = du.cross(dv).norm() * 0.25;
      const T val = f(q) * (w[i] * w[j] * jac);
      if (first) {
        sum = val;
        first = false;
      } else {
        sum = sum + val;
      }
    }
  }
  return sum;
}

}  // namespace upanel::testing
