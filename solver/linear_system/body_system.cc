#include "solver/linear_system/body_system.h"

#include <algorithm>
#include <cmath>
#include <limits>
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
    for (int j = 0; j < n; ++j)
      Entry(panels, neumann_points, conditions_[i], far_factor, i, j, &doublet_(i, j), &source_(i, j));
  }
  lu_.compute(doublet_);
  condition_estimate_ = ConditionEstimate(lu_);
}

double ConditionEstimate(const Eigen::PartialPivLU<Eigen::MatrixXd>& lu) {
  if (lu.rows() == 0) return 1.0;
  const double rcond = lu.rcond();
  // A NaN (a zero pivot's inf/inf) counts as singular as much as a zero does.
  return rcond > 0.0 ? 1.0 / rcond : std::numeric_limits<double>::infinity();
}

void BodySystem::Entry(const std::vector<Panel>& panels, const std::vector<Vec3>& neumann_points,
                       BoundaryCondition condition, double far_factor, int i, int j,
                       double* doublet, double* source) {
  if (condition == BoundaryCondition::kNeumann) {
    const Vec3& x = neumann_points.empty() ? panels[i].centroid : neumann_points[i];
    // The vortex ring is exact at any distance (no far-field switch needed) and finite at its
    // own plane, where it induces a normal velocity only. A sheet has no source of its own,
    // so a source column j == i is never used with a nonzero strength; it is left zero.
    const Vec3& normal = panels[i].normal;
    *doublet = normal.dot(DoubletVelocity(panels[j], x));
    *source = j == i ? 0.0 : normal.dot(SourceVelocity(panels[j], x, 0.0, far_factor));
    return;
  }
  const PanelPotentials p = PanelPotentialsAt(panels[j], panels[i].centroid, i == j, far_factor);
  *doublet = p.doublet;
  *source = p.source;
}

BodySystem::BodySystem(const std::vector<Panel>& panels, double far_factor,
                       const std::vector<BoundaryCondition>& conditions,
                       const std::vector<Vec3>& neumann_points, const std::vector<int>& group)
    : conditions_(conditions), far_factor_(far_factor), group_(group) {
  const int n = static_cast<int>(panels.size());
  if (static_cast<int>(group.size()) != n || static_cast<int>(conditions.size()) != n ||
      (!neumann_points.empty() && static_cast<int>(neumann_points.size()) != n)) {
    throw std::invalid_argument("BodySystem: one group, condition (and Neumann point) per panel");
  }
  int groups = 0;
  for (int g : group) groups = std::max(groups, g + 1);
  groups_.assign(groups, {});
  local_.assign(n, 0);
  for (int i = 0; i < n; ++i) {
    local_[i] = static_cast<int>(groups_[group[i]].size());
    groups_[group[i]].push_back(i);
  }
  groups_.erase(std::remove_if(groups_.begin(), groups_.end(),
                               [](const std::vector<int>& g) { return g.empty(); }),
                groups_.end());
  for (size_t g = 0; g < groups_.size(); ++g)
    for (int i : groups_[g]) group_[i] = static_cast<int>(g);
  doublet_ = Eigen::MatrixXd::Zero(n, n);
  source_ = Eigen::MatrixXd::Zero(n, n);
  for (const std::vector<int>& members : groups_) {
    std::vector<Panel> own;
    std::vector<BoundaryCondition> own_conditions;
    std::vector<Vec3> own_points;
    for (int i : members) {
      own.push_back(panels[i]);
      own_conditions.push_back(conditions[i]);
      if (!neumann_points.empty()) own_points.push_back(neumann_points[i]);
    }
    group_systems_.emplace_back(own, far_factor, own_conditions, own_points);
    const BodySystem& sub = group_systems_.back();
    for (size_t a = 0; a < members.size(); ++a) {
      for (size_t b = 0; b < members.size(); ++b) {
        doublet_(members[a], members[b]) = sub.doublet_(a, b);
        source_(members[a], members[b]) = sub.source_(a, b);
      }
    }
  }
  for (const BodySystem& sub : group_systems_)
    condition_estimate_ = std::max(condition_estimate_, sub.condition_estimate_);
  Place(panels, neumann_points);
}

void BodySystem::Place(const std::vector<Panel>& panels, const std::vector<Vec3>& neumann_points) {
  const int n = static_cast<int>(doublet_.rows());
#pragma omp parallel for schedule(dynamic, 8)
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (group_[i] == group_[j]) continue;  // a group's own block does not change
      Entry(panels, neumann_points, conditions_[i], far_factor_, i, j, &doublet_(i, j), &source_(i, j));
    }
  }
}

Eigen::VectorXd BodySystem::SolveGrouped(const Eigen::VectorXd& b, const Eigen::MatrixXd& u,
                                         const std::vector<KuttaPair>& kutta) const {
  const int n = static_cast<int>(b.size());
  const int m = static_cast<int>(kutta.size());
  // Each group's own Kutta edges (by the upper panel's group) and its rows of U on them.
  const int groups = static_cast<int>(groups_.size());
  std::vector<std::vector<int>> edges(groups);
  for (int k = 0; k < m; ++k) edges[group_[kutta[k].upper]].push_back(k);
  std::vector<Eigen::MatrixXd> u_own(groups);
  std::vector<std::vector<KuttaPair>> kutta_own(groups);
  for (int g = 0; g < groups; ++g) {
    u_own[g].resize(static_cast<int>(groups_[g].size()), static_cast<int>(edges[g].size()));
    for (size_t c = 0; c < edges[g].size(); ++c) {
      const KuttaPair& p = kutta[edges[g][c]];
      kutta_own[g].push_back({local_[p.upper], p.lower >= 0 ? local_[p.lower] : -1});
      for (size_t r = 0; r < groups_[g].size(); ++r) u_own[g](r, c) = u(groups_[g][r], edges[g][c]);
    }
  }
  auto kutta_of = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd t(m);
    for (int k = 0; k < m; ++k) t(k) = kutta[k].Doublet(x);
    return t;
  };
  auto apply = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    Eigen::VectorXd y = doublet_ * x;
    if (m > 0) y += u * kutta_of(x);
    return y;
  };
  // The groups' own systems with their own Kutta updates: exact for the diagonal blocks.
  auto precondition = [&](const Eigen::VectorXd& r) -> Eigen::VectorXd {
    Eigen::VectorXd z(n);
    for (int g = 0; g < groups; ++g) {
      Eigen::VectorXd rg(static_cast<int>(groups_[g].size()));
      for (size_t a = 0; a < groups_[g].size(); ++a) rg(a) = r(groups_[g][a]);
      const Eigen::VectorXd zg = group_systems_[g].Solve(rg, u_own[g], kutta_own[g]);
      for (size_t a = 0; a < groups_[g].size(); ++a) z(groups_[g][a]) = zg(a);
    }
    return z;
  };
  // Right-preconditioned GMRES (Saad), restarted every 60 iterations, to a relative residual of
  // 1e-13: A M^-1 y = b, x = M^-1 y.
  const double bn = b.norm();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  last_iterations_ = 0;
  if (bn == 0.0) {
    last_residual_ = 0.0;
    return x;
  }
  const int restart = 60, max_iterations = 600;
  const double tolerance = 1e-13 * bn;
  Eigen::VectorXd r = b;
  while (last_iterations_ < max_iterations) {
    const double beta = r.norm();
    if (beta <= tolerance) break;
    std::vector<Eigen::VectorXd> v = {r / beta};
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(restart + 1, restart);
    Eigen::VectorXd cs = Eigen::VectorXd::Zero(restart), sn = Eigen::VectorXd::Zero(restart);
    Eigen::VectorXd e = Eigen::VectorXd::Zero(restart + 1);
    e(0) = beta;
    int j = 0;  // columns built
    while (j < restart && last_iterations_ < max_iterations) {
      Eigen::VectorXd w = apply(precondition(v[j]));
      for (int i = 0; i <= j; ++i) {  // modified Gram-Schmidt
        h(i, j) = w.dot(v[i]);
        w -= h(i, j) * v[i];
      }
      const double w_norm = w.norm();
      h(j + 1, j) = w_norm;
      for (int i = 0; i < j; ++i) {  // the earlier Givens rotations
        const double t = cs(i) * h(i, j) + sn(i) * h(i + 1, j);
        h(i + 1, j) = -sn(i) * h(i, j) + cs(i) * h(i + 1, j);
        h(i, j) = t;
      }
      const double d = std::hypot(h(j, j), h(j + 1, j));
      cs(j) = h(j, j) / d;
      sn(j) = h(j + 1, j) / d;
      h(j, j) = d;
      h(j + 1, j) = 0.0;
      e(j + 1) = -sn(j) * e(j);
      e(j) = cs(j) * e(j);
      ++j;
      ++last_iterations_;
      if (std::abs(e(j)) <= tolerance || w_norm == 0.0) break;  // e(j): the residual estimate
      v.push_back(w / w_norm);
    }
    // y = H^-1 e over the j columns built; x += M^-1 (V y).
    const Eigen::VectorXd y =
        h.topLeftCorner(j, j).triangularView<Eigen::Upper>().solve(e.head(j));
    Eigen::VectorXd update = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < j; ++i) update += y(i) * v[i];
    x += precondition(update);
    r = b - apply(x);
  }
  last_residual_ = (apply(x) - b).norm() / bn;
  return x;
}

Eigen::VectorXd BodySystem::Solve(const Eigen::VectorXd& b, const Eigen::MatrixXd& u,
                                  const std::vector<KuttaPair>& kutta) const {
  if (Grouped()) return SolveGrouped(b, u, kutta);
  Eigen::VectorXd y = lu_.solve(b);
  const int m = static_cast<int>(kutta.size());
  if (m > 0) {
    // The columns are independent solves: two fixed halves, one per thread where there are
    // two, so the result does not depend on the thread count.
    Eigen::MatrixXd z(static_cast<int>(u.rows()), m);
    const int half = m / 2;
#pragma omp parallel for schedule(static, 1)
    for (int part = 0; part < 2; ++part) {
      const int first = part == 0 ? 0 : half, count = part == 0 ? half : m - half;
      if (count > 0) z.middleCols(first, count) = lu_.solve(u.middleCols(first, count));
    }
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
