// BodySystem: the influence matrices of Eq. 16 for the body panels and the solve of each step.
// Owned by Simulation; built once per geometry (body frame, so it never changes with the motion),
// or per rigid group with coupling blocks rebuilt as the groups move (the grouped constructor).
//
// Each panel's row is one of two boundary conditions (BoundaryCondition), in one linear system:
// - Dirichlet (a thick body, Katz & Maskew Eq. 16): the perturbation potential at the collocation
//   point just inside panel i is zero,
//     sum_j D_ij mu_j + sum_j S_ij sigma_j + sum_w D_iw mu_w = 0,
//   D the doublet and S the source potential influence (kernels' signs), mu_w the wake doublets.
// - Neumann (a thin doublet sheet, the mixed formulation of VSAERO and PMARC for zero-thickness
//   surfaces): the normal velocity at panel i's collocation point (SheetLattice) equals the
//   transpiration v_N,
//     sum_j D_ij mu_j + sum_j S_ij sigma_j + sum_w D_iw mu_w = v_N - n_i . v_onset(x_i),
//   with D_ij = n_i . (velocity of a unit doublet on panel j: its vortex ring, no core) and S_ij
//   = n_i . (velocity of a unit source on panel j); a sheet carries no source (sigma = 0).
// The right-hand side b is the caller's; its rows follow the same kinds.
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

// The largest condition estimate of the body matrix a run accepts (Simulation refuses more, as
// Simulation2D does for its airfoil). The doublets of a solve carry a relative error up to about
// the condition number times the unit round-off (1.1e-16): 1e12 leaves four digits, what the loads
// need, and no sound mesh comes near it: measured in session 13, the gallery's cases at full
// resolution reach 374 (the aircraft; thin delta sheets 217), every 3-D system the test suite
// builds at most 1.2e4, its 2-D airfoils (Kutta-augmented, 400 panels) 1.9e5. Coincident panels
// (a body given twice, a face duplicated) make D singular: estimates of 1e17 and beyond.
inline constexpr double kMaxConditionEstimate = 1e12;

// The L1 condition number of a factored matrix, estimated from its LU factors (Eigen's rcond,
// Hager-Higham: a few O(N^2) solves, no inverse): 1 / rcond, infinite when the factors are
// singular (rcond zero or not a number).
double ConditionEstimate(const Eigen::PartialPivLU<Eigen::MatrixXd>& lu);

struct KuttaPair {
  int upper = 0, lower = 0;  // lower -1: a sheet edge, whose newest wake doublet is mu[upper]
  // The edge's Kutta doublet: mu[upper] - mu[lower], or mu[upper] on a sheet edge.
  double Doublet(const Eigen::VectorXd& mu) const { return mu(upper) - (lower >= 0 ? mu(lower) : 0.0); }
};

enum class BoundaryCondition { kDirichlet, kNeumann };

class BodySystem {
 public:
  // Every panel Dirichlet.
  BodySystem(const std::vector<Panel>& panels_body, double far_factor);
  // One condition per panel (conditions.size() == panels_body.size()); Neumann rows at the
  // centroids, or at `neumann_points_body` (one per panel, read on Neumann rows) when given.
  BodySystem(const std::vector<Panel>& panels_body, double far_factor,
             const std::vector<BoundaryCondition>& conditions,
             const std::vector<Vec3>& neumann_points_body = {});

  // Panels in rigid groups that move relative to each other (components on different frames,
  // simulation.h): group[i] names panel i's group. `panels` and `neumann_points` are each in its
  // group's own frame, where a group's own block never changes: each group's block is built and
  // factored once, as a BodySystem of its own. Place() puts every group into one frame and
  // rebuilds the coupling blocks between groups; Solve() then runs GMRES on the whole system,
  // preconditioned by the groups' own solves (with their own Kutta updates), so a step costs the
  // coupling blocks' influences and a few mat-vecs instead of an O(N^3) factorisation. With one
  // group this is the plain system.
  BodySystem(const std::vector<Panel>& panels, double far_factor,
             const std::vector<BoundaryCondition>& conditions,
             const std::vector<Vec3>& neumann_points, const std::vector<int>& group);
  // The groups placed in one frame (panels and Neumann points in it): the coupling blocks anew.
  void Place(const std::vector<Panel>& panels, const std::vector<Vec3>& neumann_points);
  // S sigma, the source part of the right-hand side.
  Eigen::VectorXd SourceProduct(const Eigen::VectorXd& sigma) const { return source_ * sigma; }
  bool Grouped() const { return !groups_.empty(); }
  // GMRES iterations of the last grouped Solve.
  int last_iterations() const { return last_iterations_; }

  // Solves for the body doublets given the right-hand side b = -(S sigma + D_w mu_w) and the
  // newest row's influence U (column k: the potential -- or, in a Neumann row, the normal velocity
  // -- at every collocation point of a unit doublet on newest panel k, whose strength is
  // mu[upper_k] - mu[lower_k], or mu[upper_k] on a sheet edge).
  Eigen::VectorXd Solve(const Eigen::VectorXd& b, const Eigen::MatrixXd& newest_row_influence,
                        const std::vector<KuttaPair>& kutta) const;

  const Eigen::MatrixXd& doublet_matrix() const { return doublet_; }
  const Eigen::MatrixXd& source_matrix() const { return source_; }
  const std::vector<BoundaryCondition>& conditions() const { return conditions_; }
  bool Neumann(int panel) const { return conditions_[panel] == BoundaryCondition::kNeumann; }
  int size() const { return static_cast<int>(doublet_.rows()); }
  // Residual |(D + U T) mu - b| / |b| of the last Solve.
  double last_relative_residual() const { return last_residual_; }
  // The estimated L1 condition number of the factored D, 1 / rcond (ConditionEstimate); for a
  // grouped system the worst group's (each group's block is what is factored). Infinite for a
  // singular D.
  double condition_estimate() const { return condition_estimate_; }

 private:
  // One row's influence coefficients (doublet, source) of panel j at row i's collocation point.
  static void Entry(const std::vector<Panel>& panels, const std::vector<Vec3>& neumann_points,
                    BoundaryCondition condition, double far_factor, int i, int j, double* doublet,
                    double* source);
  Eigen::VectorXd SolveGrouped(const Eigen::VectorXd& b, const Eigen::MatrixXd& u,
                               const std::vector<KuttaPair>& kutta) const;

  Eigen::MatrixXd doublet_, source_;
  std::vector<BoundaryCondition> conditions_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  double condition_estimate_ = 1.0;
  mutable double last_residual_ = 0.0;
  mutable int last_iterations_ = 0;
  // Grouped systems: each group's panel indices, its own system and where each panel sits in it.
  double far_factor_ = 0.0;
  std::vector<int> group_;
  std::vector<std::vector<int>> groups_;
  std::vector<BodySystem> group_systems_;
  std::vector<int> local_;
};

}  // namespace upanel
