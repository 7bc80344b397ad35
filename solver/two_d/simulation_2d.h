// Simulation2D: the Katz & Maskew (1988) time-stepping source-doublet panel method for an airfoil
// (the paper's "classical two-dimensional case"), with a point-vortex wake.
//
// Method (conventions in panel_kernels_2d.h, frames and motion in motion_2d.h):
//   * Body: N constant-strength source + doublet line panels. Sources are known, Eq. 14,
//     sigma_i = -n_i.(V0 + Omega x r_i) = n_i.v_onset; the doublets follow from the Dirichlet
//     condition "perturbation potential zero inside the airfoil" at the N panel centres (inner
//     side). With that choice mu = phi on the outer surface.
//   * Kutta: the newest wake element is a doublet sheet from the trailing edge whose strength at
//     the TE is mu_w = mu_upper - mu_lower (panels 0 and N-1). It has a FIXED SHAPE IN THE BODY
//     FRAME: straight from the TE along the mean flight-path direction (cos beta_m, sin beta_m) in
//     body axes, beta_m = alpha0 + pitch_mean, one step's travel V dt long, its doublet varying
//     linearly from mu_w(t_n) at the TE to mu_w(t_{n-1}) at its far end, where it joins the older
//     wake. (So the vorticity shed during the step is spread over the distance the TE travelled,
//     as in the continuous wake; lumping it into a point vortex next to the TE makes the indicial
//     lift depend at O(1) on where that vortex is put, however small the step.) Because its
//     geometry never changes, substituting the Kutta condition gives one constant matrix
//     M = A + a_w (e_0 - e_{N-1})^T that is factored once (Eigen PartialPivLU) and reused; the
//     far-end strength, known, goes to the right-hand side. The one exception is the first step of
//     an impulsive start (below).
//   * Wake: after each solve the newest sheet is converted into a point vortex at its centre whose
//     circulation is the change of the wake doublet, G = -(mu_w(t_n) - mu_w(t_{n-1})); so the
//     bound circulation (mu_w, about +y) + the sum of the wake circulations = 0 (Kelvin) at every
//     step, by this bookkeeping; CheckCirculation2D checks it on the velocity field. For the potential the body sees (the Dirichlet condition needs a single-valued
//     potential inside the body and phi -> 0 at infinity) the vortices are joined into a chain of
//     constant doublet segments, sheet end -> newest -> ... -> oldest vortex, each segment's
//     strength the cumulative circulation behind it; velocity for velocity this is the same as the
//     point vortices.
//   * Impulsive start: the body is at rest before t = 0 and moves from t = 0+; the wake starts
//     empty. The starting vortex leaves the TE at t = 0 as a concentrated vortex, so the first step
//     solves once with a constant-strength newest panel reaching back to where the TE was at t = 0
//     and sheds the first vortex there. Without impulsive_start the body has flown steadily at the
//     t = 0 attitude before t = 0: the initial doublets are the steady solution's and the wake is
//     its starting vortex, far_wake_distance chords behind the TE.
//   * Wake vortices move with the local perturbation velocity (body sources and doublets + all
//     other vortices), i.e. in the inertial frame in which the fluid is at rest at infinity,
//     forward Euler over one step. Core: Vatistas n = 2, v_theta = G r / (2 pi sqrt(r^4 + rc^4)),
//     on the wake vortices and on the body doublets' equivalent node vortices; default radius
//     rc = V dt, the spacing of freshly shed vortices. With rollup = false the wake is frozen: the
//     vortices stay where they were shed (fixed in the inertial frame), the linear-theory wake.
//   * Pressure, unsteady Bernoulli in the body frame: Cp = (|v_onset|^2 - |v|^2)/V^2
//     - (2/V^2) d(mu)/dt, v = (v_onset.t + d(mu)/ds) t the surface velocity relative to the body,
//     d(mu)/dt at the fixed panel by the second-order backward difference (first order on the first
//     two steps; on the first step of an impulsive start it is mu(t_1)/dt, the start's added-mass
//     impulse spread over one step).
//   * Loads: CL = F_Z/(1/2 rho V^2 c) (up, normal to the flight path -X), CD = F_X/(1/2 rho V^2 c)
//     (along the flight path, positive opposing the motion), Cm about (moment_reference_x c, 0) in
//     body axes, nose-up positive, over 1/2 rho V^2 c^2; all from the pressure integral.
//
// What one Step() does, in order:
//   1. Convect the wake from t_{n-1} to t_n with the velocity field of the previous solution
//      (skipped on the first step and when rollup is false).
//   2. Advance time, t_n = n dt, and place the body (Motion2D::At).
//   3. Sources from the onset flow; the wake chain's potential at the panel centres.
//   4. Solve M mu = -(B sigma + wake potential) with the stored factorisation; mu_w from Kutta.
//   5. d(mu)/dt, Cp, CL, CD, Cm.
//   6. Shed: the newest sheet becomes a free vortex at its centre.
// After Step() returns, the wake (WakeVortices) and the solution describe the same instant t_n;
// field queries (PerturbationPotential/Velocity) see the newest sheet as its released vortex,
// which differs from the solve's wake only within about V dt of the TE.
//
// The default time step gives V dt = c/40 and at least 64 steps per oscillation period. (Tying
// V dt to the TE panel length, as 3-D codes do, would give thousands of steps per chord with the
// cosine-spaced sections of Airfoil::Naca4; in the validation cases the lift changes by under 1 %
// between V dt = c/20 and c/80.)
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "solver/geometry/airfoil.h"
#include "solver/two_d/body_2d.h"
#include "solver/two_d/motion_2d.h"

namespace upanel::two_d {

struct Simulation2DOptions {
  double chord = 1.0;        // [m]
  double time_step = 0.0;    // [s]; 0 -> derived (see the file comment)
  int steps = 100;           // steps Run() takes
  bool rollup = true;        // false: frozen wake (vortices stay where they were shed)
  double core_radius = 0.0;  // Vatistas n = 2 core radius [m]; 0 -> V dt
  double moment_reference_x = 0.25;  // [chords from the LE], on the chord line
  // Non-impulsive start only: distance of the steady starting vortex behind the TE [chords].
  double far_wake_distance = 1.0e4;

  bool IsValid(std::string* error) const;
};

// One step's solution at time t_n (or a steady solution, step 0). Per-panel vectors in panel
// order (Selig order of the airfoil); circulations about +y in m^2/s.
struct Step2DResult {
  int step = 0;
  double time = 0.0;     // [s]
  double alpha = 0.0;    // geometric incidence alpha0 + theta(t) [rad]
  double heave = 0.0;    // Z of the pivot [m]
  double cl = 0.0, cd = 0.0, cm = 0.0;
  double bound_circulation = 0.0;  // mu_upper - mu_lower = the newest wake doublet
  double wake_circulation = 0.0;   // sum of the free wake vortices (steady: the one at infinity)
  double relative_residual = 0.0;  // |M mu - rhs| / |rhs| of the step's solve
  std::vector<double> cp, mu, sigma;  // mu [m^2/s], sigma [m/s] (Eq. 14)
};

struct Simulation2DSummary {
  enum class Termination { kRunning, kCompleted, kNumericalFailure };
  Termination termination = Termination::kRunning;
  std::string message;
  int steps = 0;
  double simulated_time = 0.0;     // [s]
  double wall_seconds = 0.0;       // spent inside Step()
  int wake_vortices = 0;
  double max_relative_residual = 0.0;
  std::string BriefReport() const;
};

// Everything Step() reads besides the airfoil, motion and options, so that a run can be copied
// and continued (Simulation2D::Checkpoint / Restore), bit-identically.
struct Simulation2DState {
  int step = 0;
  double time_step = 0.0;           // [s], checked on Restore
  BodyState2D body;                 // placement of the last solve
  Eigen::VectorXd sigma, mu;        // [m/s], [m^2/s]
  double mu_wake = 0.0;             // the trailing-edge wake doublet (Kutta: mu_upper - mu_lower)
  Eigen::VectorXd mu_prev, mu_prev2;  // previous solutions, for d(mu)/dt
  int smooth_history = 0;           // how many of them continue smoothly
  std::vector<Vec2> vortices;       // wake, oldest first, inertial [m]
  std::vector<double> circulations;  // about +y [m^2/s]
  double chain_end_strength = 0.0;  // wake doublet where the chain meets the body
  Simulation2DSummary summary;
};

class Simulation2D {
 public:
  // Throws std::invalid_argument when the options are not valid or the airfoil cannot be panelled.
  Simulation2D(const Airfoil& airfoil, const Motion2DOptions& motion,
               const Simulation2DOptions& options);

  // Advances one time step (contract above). After a numerical failure (a non-finite solution)
  // it returns the failed step's result and Summary() says so; later calls do nothing new.
  Step2DResult Step();
  // Takes options.steps steps, or stops at a numerical failure; appends to `history` if given.
  Simulation2DSummary Run(std::vector<Step2DResult>* history = nullptr);
  const Simulation2DSummary& Summary() const { return summary_; }
  // A copy of the state, and continuing from one made by a Simulation2D with the same airfoil,
  // motion and options. Restore throws std::invalid_argument for a state that does not fit or
  // comes from a run that failed.
  Simulation2DState Checkpoint() const;
  void Restore(const Simulation2DState& state);

  // The steady solution at incidence `alpha` with a straight semi-infinite wake along the flight
  // path (the steady Kutta problem), at flight speed `speed`. Uses chord and moment_reference_x
  // of `options`. Throws std::invalid_argument like the constructor.
  static Step2DResult SolveSteady(const Airfoil& airfoil, double alpha,
                                  const Simulation2DOptions& options, double speed = 1.0);

  const Body2D& body() const { return body_; }
  const std::vector<Vec2>& PanelCentres() const { return body_.centres(); }  // body axes
  const std::vector<Vec2>& WakeVortices() const { return vortices_; }        // inertial axes
  const std::vector<double>& WakeCirculations() const { return circulations_; }
  const BodyState2D& State() const { return state_; }
  const Eigen::VectorXd& mu() const { return mu_; }          // of the last solve [m^2/s]
  const Eigen::VectorXd& sigma() const { return sigma_; }    // [m/s]
  double wake_doublet() const { return mu_wake_; }           // at the trailing edge [m^2/s]
  double time_step() const { return dt_; }
  double core_radius() const { return core_; }
  int step_count() const { return step_; }

  // Perturbation (inertial fluid) potential and velocity at a point given in body axes, from the
  // current solution and wake; the velocity has body-axis components.
  double PerturbationPotential(const Vec2& x_body) const;
  Vec2 PerturbationVelocity(const Vec2& x_body) const;

 private:
  void ConvectWake();
  // Wake-chain potential at the panel centres; `newest_end` is where the chain meets the body's
  // wake (the newest panel's far end during a solve).
  Eigen::VectorXd ChainPotentialAtCentres(const Vec2& newest_end) const;

  Body2D body_;
  Motion2D motion_;
  Simulation2DOptions options_;
  double dt_ = 0.0, core_ = 0.0;
  // The newest wake sheet, body axes: from the TE to wake_sheet_end_ (one step's travel along the
  // mean flight path); its potential at the centres per unit doublet at its far end.
  Vec2 wake_sheet_end_ = Vec2::Zero(), wake_sheet_centre_ = Vec2::Zero();
  Eigen::VectorXd sheet_at_end_;
  Eigen::MatrixXd source_influence_, system_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;

  // Wake, oldest first; inertial positions; circulations about +y.
  std::vector<Vec2> vortices_;
  std::vector<double> circulations_;
  double chain_end_strength_ = 0.0;  // wake doublet of the last solve (cumulative circulation)

  // State of the last solve, for the next convection and for field queries.
  int step_ = 0;
  BodyState2D state_;
  Eigen::VectorXd sigma_, mu_;
  double mu_wake_ = 0.0;
  // Previous doublet solutions for d(mu)/dt; `smooth_history_` of them continue smoothly.
  Eigen::VectorXd mu_prev_, mu_prev2_;
  int smooth_history_ = 0;
  bool failed_ = false;
  Step2DResult failed_result_;
  Simulation2DSummary summary_;
};

}  // namespace upanel::two_d
