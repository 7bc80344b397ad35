// BodySystem: the influence matrices of Eq. 16 for the body panels and the solve of each step.
// Owned by Simulation; built once per geometry (body frame, so it never changes with the motion).
//
// The Dirichlet condition at each collocation point (just inside panel i) is
//   sum_j D_ij mu_j + sum_j S_ij sigma_j + sum_w D_iw mu_w = 0,
// D the doublet and S the source potential influence (kernels' signs), mu_w the wake doublets.
// The newest wake row is not frozen: its doublets equal mu_upper - mu_lower (Kutta), which adds
// U T to the matrix, U (N x m) the newest row's influence and T (m x N) the +1/-1 Kutta pattern.
//
// Why a low-rank update rather than a fixed-shape first wake row: the newest row spans from the
// trailing edge now to where it was one step ago, so in pitch, heave, coning and rotor motion its
// shape in the body frame changes every step, and freezing it would misplace the shed vorticity.
// D is LU-factored once; each step the Woodbury identity
//   (D + U T)^-1 b = y - Z (I + T Z)^-1 T y,  y = D^-1 b,  Z = D^-1 U,
// costs O(N^2 m) (m shedding edges, about sqrt(N)) instead of O(N^3) for a refactorisation.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "solver/geometry/panel.h"

namespace upanel {

struct KuttaPair {
  int upper = 0, lower = 0;
};

class BodySystem {
 public:
  BodySystem(const std::vector<Panel>& panels_body, double far_factor);

  // Solves for the body doublets given the right-hand side b = -(S sigma + D_w mu_w) and the
  // newest row's influence U (column k: the potential at every collocation point of a unit doublet
  // on newest panel k, whose strength is mu[upper_k] - mu[lower_k]).
  Eigen::VectorXd Solve(const Eigen::VectorXd& b, const Eigen::MatrixXd& newest_row_influence,
                        const std::vector<KuttaPair>& kutta) const;

  const Eigen::MatrixXd& doublet_matrix() const { return doublet_; }
  const Eigen::MatrixXd& source_matrix() const { return source_; }
  int size() const { return static_cast<int>(doublet_.rows()); }
  // Residual |(D + U T) mu - b| / |b| of the last Solve.
  double last_relative_residual() const { return last_residual_; }

 private:
  Eigen::MatrixXd doublet_, source_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  mutable double last_residual_ = 0.0;
};

}  // namespace upanel
