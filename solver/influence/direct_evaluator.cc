#include "solver/influence/direct_evaluator.h"

#include "solver/kernels/panel_kernels.h"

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
#pragma omp parallel for schedule(dynamic, 16)
  for (int i = 0; i < n; ++i) {
    const Vec3& x = targets[i];
    Vec3 u = sources.uniform;
    for (int j = 0; j < np; ++j) {
      if (sp.strengths[j] != 0.0) {
        u += sp.strengths[j] * SourceVelocity(sp.panels[j], x, source_core, far);
      }
    }
    for (const VortexSegment& s : vs.segments) {
      u += s.gamma * VortexSegmentVelocity(s.a, s.b, x, vs.core_radius);
    }
    v[i] = u;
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
