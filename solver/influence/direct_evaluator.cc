#include "solver/influence/direct_evaluator.h"

#include <algorithm>

#include "solver/kernels/panel_kernels.h"
#include "solver/kernels/vortex_segment_arrays.h"

namespace upanel {

std::vector<Vec3> DirectEvaluator::Velocity(const VelocitySources& sources,
                                            std::span<const Vec3> targets) const {
  const int n = static_cast<int>(targets.size());
  std::vector<Vec3> v(n);
  const PanelBatch& sp = sources.source_panels;
  const int np = static_cast<int>(sp.panels.size());
  const double source_core = sources.source_core_radius;
  const VortexSegmentBatch& vs = sources.vortices;
  const double far = far_field_factor_;
  VortexSegmentArrays segments;
  segments.Reserve(static_cast<int>(vs.segments.size()));
  for (const VortexSegment& s : vs.segments) segments.Add(s.a, s.b, s.gamma, EffectiveCore(s, vs.core_radius));
  const int blocks = (n + kLanes - 1) / kLanes;
#pragma omp parallel for schedule(dynamic, 2)
  for (int block = 0; block < blocks; ++block) {
    // Eight targets at once; the lanes past n repeat the last target and are dropped.
    const int first = block * kLanes;
    TargetLanes x;
    VelocityLanes u;
    for (int l = 0; l < kLanes; ++l) {
      const Vec3& xl = targets[std::min(first + l, n - 1)];
      x.x[l] = xl.x();
      x.y[l] = xl.y();
      x.z[l] = xl.z();
      Vec3 ul = sources.uniform;
      for (int j = 0; j < np; ++j) {
        if (sp.strengths[j] != 0.0) {
          ul += sp.strengths[j] * SourceVelocity(sp.panels[j], xl, source_core, far);
        }
      }
      u.x[l] = ul.x();
      u.y[l] = ul.y();
      u.z[l] = ul.z();
    }
    segments.AddVelocities(0, segments.size(), x, &u);
    for (int l = 0; l < kLanes && first + l < n; ++l) v[first + l] = Vec3(u.x[l], u.y[l], u.z[l]);
  }
  return v;
}

std::vector<double> DirectEvaluator::Potential(const PotentialSources& sources,
                                               std::span<const Vec3> targets) const {
  const int n = static_cast<int>(targets.size());
  std::vector<double> phi(n);
  const PanelBatch& dp = sources.doublet_panels;
  const PanelBatch& sp = sources.source_panels;
  const int nd = static_cast<int>(dp.panels.size());
  const int ns = static_cast<int>(sp.panels.size());
  const double far = far_field_factor_;
#pragma omp parallel for schedule(dynamic, 8)
  for (int i = 0; i < n; ++i) {
    const Vec3& x = targets[i];
    double s = 0.0;
    for (int j = 0; j < nd; ++j) s += dp.strengths[j] * DoubletPotential(dp.panels[j], x, far);
    for (int j = 0; j < ns; ++j) {
      s += sp.strengths[j] * PanelPotentialsAt(sp.panels[j], x, false, far).source;
    }
    phi[i] = s;
  }
  return phi;
}

}  // namespace upanel
