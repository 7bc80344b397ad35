#include "solver/linear_system/body_system.h"

#include "solver/kernels/panel_kernels.h"

namespace upanel {

BodySystem::BodySystem(const std::vector<Panel>& panels, double far_factor) {
  const int n = static_cast<int>(panels.size());
  doublet_.resize(n, n);
  source_.resize(n, n);
#pragma omp parallel for schedule(dynamic, 8)
  for (int i = 0; i < n; ++i) {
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
      small.row(k) += z.row(kutta[k].upper) - z.row(kutta[k].lower);
      ty(k) = y(kutta[k].upper) - y(kutta[k].lower);
    }
    y -= z * small.partialPivLu().solve(ty);
  }
  // Residual of the full system, as a check on the update.
  Eigen::VectorXd r = doublet_ * y - b;
  for (int k = 0; k < m; ++k) r += u.col(k) * (y(kutta[k].upper) - y(kutta[k].lower));
  const double bn = b.norm();
  last_residual_ = bn > 0.0 ? r.norm() / bn : r.norm();
  return y;
}

}  // namespace upanel
