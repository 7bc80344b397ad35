#include "solver/kernels/vortex_segment_arrays.h"

#include <cmath>

namespace upanel {

namespace {

constexpr double kInv4Pi = 1.0 / (4.0 * kPi);

// A free function: the multiversioned clones are made per function, and a member would tie
// them to the class's ABI.
UPANEL_SIMD_CLONES
void AddSegmentVelocities(const double* __restrict ax, const double* __restrict ay,
                          const double* __restrict az, const double* __restrict bx,
                          const double* __restrict by, const double* __restrict bz,
                          const double* __restrict gamma, const double* __restrict rc4,
                          int begin, int end, const TargetLanes& x, VelocityLanes* u) {
  double ux[kLanes], uy[kLanes], uz[kLanes];
  for (int l = 0; l < kLanes; ++l) {
    ux[l] = u->x[l];
    uy[l] = u->y[l];
    uz[l] = u->z[l];
  }
  for (int j = begin; j < end; ++j) {
    const double r0x = bx[j] - ax[j], r0y = by[j] - ay[j], r0z = bz[j] - az[j];
    const double l0sq = r0x * r0x + r0y * r0y + r0z * r0z;
    if (l0sq < 1e-28) continue;  // as the scalar kernel: a degenerate segment induces nothing
    const double core_term = rc4[j] * l0sq * l0sq;
    const double g = gamma[j] * kInv4Pi;
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
      const double r1x = x.x[l] - ax[j], r1y = x.y[l] - ay[j], r1z = x.z[l] - az[j];
      const double r2x = x.x[l] - bx[j], r2y = x.y[l] - by[j], r2z = x.z[l] - bz[j];
      const double crx = r1y * r2z - r1z * r2y;
      const double cry = r1z * r2x - r1x * r2z;
      const double crz = r1x * r2y - r1y * r2x;
      const double crsq = crx * crx + cry * cry + crz * crz;
      const double n1 = std::sqrt(r1x * r1x + r1y * r1y + r1z * r1z);
      const double n2 = std::sqrt(r2x * r2x + r2y * r2y + r2z * r2z);
      const double d = std::sqrt(crsq * crsq + core_term);
      const double num = (r0x * r1x + r0y * r1y + r0z * r1z) * n2 -
                         (r0x * r2x + r0y * r2y + r0z * r2z) * n1;
      const double den = n1 * n2 * d;
      // The scalar kernel's zero cases: on an end point, or on the line without a core.
      const bool ok = n1 >= 1e-300 && n2 >= 1e-300 && d >= 1e-300 && den > 0.0;
      const double f = ok ? g * num / (ok ? den : 1.0) : 0.0;
      ux[l] += f * crx;
      uy[l] += f * cry;
      uz[l] += f * crz;
    }
  }
  for (int l = 0; l < kLanes; ++l) {
    u->x[l] = ux[l];
    u->y[l] = uy[l];
    u->z[l] = uz[l];
  }
}

}  // namespace

void VortexSegmentArrays::Reserve(int n) {
  for (std::vector<double>* v : {&ax_, &ay_, &az_, &bx_, &by_, &bz_, &gamma_, &rc4_}) v->reserve(n);
}

void VortexSegmentArrays::Clear() {
  for (std::vector<double>* v : {&ax_, &ay_, &az_, &bx_, &by_, &bz_, &gamma_, &rc4_}) v->clear();
}

void VortexSegmentArrays::Add(const Vec3& a, const Vec3& b, double gamma, double core) {
  ax_.push_back(a.x());
  ay_.push_back(a.y());
  az_.push_back(a.z());
  bx_.push_back(b.x());
  by_.push_back(b.y());
  bz_.push_back(b.z());
  gamma_.push_back(gamma);
  rc4_.push_back(core * core * core * core);
}

void VortexSegmentArrays::AddVelocities(int begin, int end, const TargetLanes& x,
                                        VelocityLanes* u) const {
  AddSegmentVelocities(ax_.data(), ay_.data(), az_.data(), bx_.data(), by_.data(), bz_.data(),
                       gamma_.data(), rc4_.data(), begin, end, x, u);
}

}  // namespace upanel
