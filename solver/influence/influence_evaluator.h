// InfluenceEvaluator: the summed influence of many singularities at many points, behind one
// narrow interface so that a tree code (Barnes-Hut, FMM) can replace the direct O(N M) sums.
// Made by InfluenceEvaluator::Create and owned by Simulation, which calls it for
//   - the frozen wake's doublet potential at the collocation points (right-hand side, Eq. 16),
//   - the velocity at the wake nodes (rollup, Eq. 12) and at any field point (InducedVelocity).
// The body's own influence matrices are not here: they are built once, element by element, by
// BodySystem, and the newest wake row's unit influences are a dense matrix of the Kutta update.
//
// Sources come as batches and targets as a batch of points, so an implementation is free to sort,
// cluster or expand them; nothing here assumes the pairwise loop. The kernels, their signs and
// their edge cases are those of kernels/panel_kernels.h:
//   velocity(x)  = uniform + sum_j sigma_j v_source_j(x) + sum_s gamma_s v_segment_s(x),
//   potential(x) = sum_j mu_j phi_doublet_j(x) + sum_j sigma_j phi_source_j(x).
// All positions in one frame (the caller's; Simulation uses the inertial frame).
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "solver/geometry/panel.h"
#include "solver/influence/vortex_segment.h"

namespace upanel {

// Constant-strength panels with one strength each (sigma [m/s] or mu [m^2/s]).
struct PanelBatch {
  std::span<const Panel> panels;
  std::span<const double> strengths;  // strengths.size() == panels.size()
};

struct VortexSegmentBatch {
  std::span<const VortexSegment> segments;
  // Vatistas n = 2 core [m], the smallest any segment is evaluated with: segment s has
  // max(s.core, core_radius) (EffectiveCore).
  double core_radius = 0.0;
};

struct VelocitySources {
  Vec3 uniform = Vec3::Zero();  // a uniform stream added to every target (a freestream) [m/s]
  PanelBatch source_panels;     // paper sign: a positive sigma is a sink
  double source_core_radius = 0.0;  // regularises the source panels' edge logarithms [m]
  VortexSegmentBatch vortices;
};

struct PotentialSources {
  PanelBatch doublet_panels;
  PanelBatch source_panels;
};

struct InfluenceOptions {
  enum class Method { kDirect, kTree };
  Method method = Method::kDirect;
  // Panels further than this many diameters act as point singularities (panel_kernels.h).
  double far_field_factor = 5.0;
  // Tree: the Barnes-Hut opening angle, cell radius / distance below which a cell's multipole
  // expansion replaces its sources (tree_evaluator.h). At 0.2 the wake velocity is within 1.3e-7
  // and the frozen-wake potential at the collocation points within 1.4e-6 of the largest direct
  // value, and the reference case's CL (tools/bench/vortexje_reference.yaml) within 1.8e-6 of the
  // direct run's at every step. At 0.3 the potential error is already 2e-5 (at the trailing
  // edge), and it matters: the right-hand side takes differences of the wake potential across
  // the thin trailing edge (tree_evaluator_test.cc, upanel-bench --case ... --accuracy).
  double tree_theta = 0.2;

  bool IsValid(std::string* error) const;
};

class InfluenceEvaluator {
 public:
  // Throws std::invalid_argument with IsValid's message for invalid options.
  static std::unique_ptr<InfluenceEvaluator> Create(const InfluenceOptions& options);

  virtual ~InfluenceEvaluator() = default;
  // Velocity at every target [m/s].
  virtual std::vector<Vec3> Velocity(const VelocitySources& sources,
                                     std::span<const Vec3> targets) const = 0;
  // Perturbation potential at every target [m^2/s].
  virtual std::vector<double> Potential(const PotentialSources& sources,
                                        std::span<const Vec3> targets) const = 0;
};

}  // namespace upanel
