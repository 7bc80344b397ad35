#include "solver/linear_system/body_system.h"

#include <stdexcept>
#include <string>

#include "solver/kernels/panel_kernels.h"

namespace upanel {

BodySystem::BodySystem(const std::vector<Panel>& panels, double far_factor)
    : BodySystem(panels, far_factor,
                 std::vector<BoundaryCondition>(panels.size(), BoundaryCondition::kDirichlet)) {}

BodySystem::BodySystem(const std::vector<Panel>& panels, double far_factor,
                       const std::vector<BoundaryCondition>& conditions,
                       const std::vector<Vec3>& neumann_points)
    : conditions_(conditions) {
  const int n = static_cast<int>(panels.size());
  if (static_cast<int>(conditions_.size()) != n) {
    throw std::invalid_argument("BodySystem: " + std::to_string(conditions_.size()) +
                                " boundary conditions for " + std::to_string(n) + " panels");
  }
  if (!neumann_points.empty() && static_cast<int>(neumann_points.size()) != n) {
    throw std::invalid_argument("BodySystem: " + std::to_string(neumann_points.size()) +
                                " collocation points for " + std::to_string(n) + " panels");
  }
  doublet_.resize(n, n);
  source_.resize(n, n);
#pragma omp parallel for schedule(dynamic, 8)
  for (int i = 0; i < n; ++i) {
    if (conditions_[i] == BoundaryCondition::kNeumann) {
      const Vec3& x = neumann_points.empty() ? panels[i].centroid : neumann_points[i];
      // The vortex ring is exact at any distance (no far-field switch needed) and finite at its
      // own plane, where it induces a normal velocity only. A sheet has no source of its own,
      // so a source column j == i is never used with a nonzero strength; it is left zero.
      const Vec3& normal = panels[i].normal;
      for (int j = 0; j < n; ++j) {
        doublet_(i, j) = normal.dot(DoubletVelocity(panels[j], x));
        source_(i, j) = j == i ? 0.0 : normal.dot(SourceVelocity(panels[j], x, 0.0, far_factor));
      }
      continue;
    }
    const Vec3& x = panels[i].centroid;
    for (int j = 0; j < n; ++j) {
      const PanelPotentials p = PanelPotentialsAt(panels[j], x, i == j, far_factor);
      doublet_(i, j) = p.doublet;
      source_(i, j) = p.source;
    }
  }
  lu_.compute(doublet_);
}

Eigen::VectorXd BodySystem::Solve(const Eigen::VectorXd& b, const Eigen::MatrixXd& u,
                                  const std::vector<KuttaPair>& kutta) const {
  Eigen::VectorXd y = lu_.solve(b);
  const int m = static_cast<int>(kutta.size());
  if (m > 0) {
    const Eigen::MatrixXd z = lu_.solve(u);
    Eigen::MatrixXd small = Eigen::MatrixXd::Identity(m, m);
    Eigen::VectorXd ty(m);
    for (int k = 0; k < m; ++k) {
      if (kutta[k].lower >= 0) {
        small.row(k) += z.row(kutta[k].upper) - z.row(kutta[k].lower);
      } else {
        small.row(k) += z.row(kutta[k].upper);
      }
      ty(k) = kutta[k].Doublet(y);
    }
    y -= z * small.partialPivLu().solve(ty);
  }
  // Residual of the full system, as a check on the update.
  Eigen::VectorXd r = doublet_ * y - b;
  for (int k = 0; k < m; ++k) r += u.col(k) * kutta[k].Doublet(y);
  const double bn = b.norm();
  last_residual_ = bn > 0.0 ? r.norm() / bn : r.norm();
  return y;
}

}  // namespace upanel
