#include "solver/two_d/simulation_2d.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "solver/linear_system/body_system.h"
#include "solver/loads/unsteady_bernoulli.h"

namespace upanel::two_d {

bool Simulation2DOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  if (!(chord > 0.0) || !std::isfinite(chord)) {
    return fail("Simulation2DOptions: chord must be positive and finite");
  }
  if (!(time_step >= 0.0) || !std::isfinite(time_step)) {
    return fail("Simulation2DOptions: time_step must be >= 0 (0 derives it) and finite");
  }
  if (steps < 0) return fail("Simulation2DOptions: steps must be >= 0");
  if (!(core_radius >= 0.0) || !std::isfinite(core_radius)) {
    return fail("Simulation2DOptions: core_radius must be >= 0 (0 derives it) and finite");
  }
  if (!std::isfinite(moment_reference_x)) {
    return fail("Simulation2DOptions: moment_reference_x must be finite");
  }
  if (!(far_wake_distance >= 10.0) || !std::isfinite(far_wake_distance)) {
    return fail("Simulation2DOptions: far_wake_distance must be >= 10 chords and finite");
  }
  return true;
}

std::string Simulation2DSummary::BriefReport() const {
  std::ostringstream s;
  const char* what = termination == Termination::kCompleted          ? "completed"
                     : termination == Termination::kNumericalFailure ? "numerical failure"
                                                                     : "running";
  s << "Simulation2D " << what << ": " << steps << " steps, t = " << simulated_time << " s, "
    << wake_vortices << " wake vortices, max residual " << max_relative_residual << ", "
    << wall_seconds << " s wall";
  if (!message.empty()) s << " (" << message << ")";
  return s.str();
}

namespace {

Simulation2DOptions Validated(const Simulation2DOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  return options;
}

double DerivedTimeStep(const Motion2DOptions& m, double chord) {
  double dt = chord / (40.0 * m.speed);
  double omega = 0.0;
  if (m.heave_amplitude != 0.0) omega = std::max(omega, m.heave_omega);
  if (m.pitch_amplitude != 0.0) omega = std::max(omega, m.pitch_omega);
  if (omega > 0.0) dt = std::min(dt, 2.0 * kPi / (64.0 * omega));
  return dt;
}

// Kutta-coupled system: A with the newest wake panel's column folded into the TE panels' columns
// (mu_w = mu_0 - mu_{N-1}).
Eigen::MatrixXd KuttaSystem(const Eigen::MatrixXd& a, const Eigen::VectorXd& wake_column) {
  Eigen::MatrixXd m = a;
  m.col(0) += wake_column;
  m.col(a.cols() - 1) -= wake_column;
  return m;
}

// Cp, loads and circulation shared by the steady and unsteady solutions.
void FillLoads(const Body2D& body, const BodyState2D& state, double speed, double moment_ref_x,
               const Eigen::VectorXd& sigma, const Eigen::VectorXd& mu,
               const Eigen::VectorXd& dmu_dt, Step2DResult* r) {
  const int n = body.size();
  const Eigen::VectorXd dmu_ds = body.SurfaceDerivative(mu);
  Eigen::VectorXd cp(n);
  for (int i = 0; i < n; ++i) {
    const Vec2 onset = state.OnsetVelocity(body.centres()[i]);
    const double vt = onset.dot(body.panels()[i].tangent) + dmu_ds[i];
    cp[i] = UnsteadyBernoulliCp(onset.squaredNorm(), vt * vt, dmu_dt[i], speed);
  }
  const BodyLoads2D loads = body.Integrate(cp, Vec2(moment_ref_x * body.chord(), 0.0));
  const Vec2 f = state.BodyToInertialDirection(loads.force_body);
  r->cd = f.x();
  r->cl = f.y();
  r->cm = loads.moment;
  r->bound_circulation = mu[0] - mu[n - 1];
  r->cp.assign(cp.data(), cp.data() + n);
  r->mu.assign(mu.data(), mu.data() + n);
  r->sigma.assign(sigma.data(), sigma.data() + n);
}

Eigen::VectorXd Sources(const Body2D& body, const BodyState2D& state) {
  Eigen::VectorXd sigma(body.size());
  for (int i = 0; i < body.size(); ++i) {
    sigma[i] = body.panels()[i].normal.dot(state.OnsetVelocity(body.centres()[i]));
  }
  return sigma;
}

// Steady Kutta problem for the body at the attitude of `state` (which must carry no rates).
Step2DResult SteadySolution(const Body2D& body, const BodyState2D& state, double speed,
                            double moment_ref_x) {
  const int n = body.size();
  const Vec2 wake_direction(std::cos(state.attitude), std::sin(state.attitude));
  Eigen::VectorXd wake_column(n);
  for (int i = 0; i < n; ++i) {
    wake_column[i] =
        SemiInfiniteDoubletPotential(body.trailing_edge(), wake_direction, body.centres()[i]);
  }
  const Eigen::MatrixXd m = KuttaSystem(body.DoubletInfluence(), wake_column);
  const Eigen::VectorXd sigma = Sources(body, state);
  const Eigen::VectorXd rhs = -(body.SourceInfluence() * sigma);
  const Eigen::VectorXd mu = m.partialPivLu().solve(rhs);
  Step2DResult r;
  r.alpha = state.attitude;
  r.relative_residual = (m * mu - rhs).norm() / std::max(rhs.norm(), 1e-300);
  FillLoads(body, state, speed, moment_ref_x, sigma, mu, Eigen::VectorXd::Zero(n), &r);
  r.wake_circulation = -r.bound_circulation;
  return r;
}

BodyState2D SteadyFlight(double alpha, double speed, double chord, double pivot_x) {
  BodyState2D s;
  s.attitude = alpha;
  s.pivot_body = Vec2(pivot_x * chord, 0.0);
  s.pivot_inertial = s.pivot_body;
  s.pivot_velocity_inertial = Vec2(-speed, 0.0);
  return s;
}

}  // namespace

Step2DResult Simulation2D::SolveSteady(const Airfoil& airfoil, double alpha,
                                       const Simulation2DOptions& options, double speed) {
  const Simulation2DOptions o = Validated(options);
  if (!(speed > 0.0) || !std::isfinite(speed) || !std::isfinite(alpha)) {
    throw std::invalid_argument("Simulation2D::SolveSteady: speed must be > 0, alpha finite");
  }
  const Body2D body(airfoil, o.chord);
  return SteadySolution(body, SteadyFlight(alpha, speed, o.chord, 0.0), speed,
                        o.moment_reference_x);
}

Simulation2D::Simulation2D(const Airfoil& airfoil, const Motion2DOptions& motion,
                           const Simulation2DOptions& options)
    : body_(airfoil, Validated(options).chord), motion_(motion, options.chord), options_(options) {
  const double speed = motion_.options().speed;
  dt_ = options_.time_step > 0.0 ? options_.time_step : DerivedTimeStep(motion, options_.chord);
  core_ = options_.core_radius > 0.0 ? options_.core_radius : speed * dt_;

  const double beta_m = motion_.MeanAttitude();
  const Vec2 step_length = speed * dt_ * Vec2(std::cos(beta_m), std::sin(beta_m));
  wake_sheet_end_ = body_.trailing_edge() + step_length;
  wake_sheet_centre_ = body_.trailing_edge() + 0.5 * step_length;
  const int n = body_.size();
  Eigen::VectorXd sheet_at_te(n);
  sheet_at_end_.resize(n);
  for (int i = 0; i < n; ++i) {
    const LinearDoubletPotential p =
        LinearDoubletSegmentPotential(wake_sheet_end_, body_.trailing_edge(), body_.centres()[i]);
    sheet_at_end_[i] = p.at_a;
    sheet_at_te[i] = p.at_b;
  }
  source_influence_ = body_.SourceInfluence();
  system_ = KuttaSystem(body_.DoubletInfluence(), sheet_at_te);
  lu_.compute(system_);
  // The bound of the 3-D body (body_system.h): beyond it a solve keeps fewer than four digits.
  const double condition = ConditionEstimate(lu_);
  if (condition > kMaxConditionEstimate) {
    char text[200];
    std::snprintf(text, sizeof text, "condition estimate %.3g (L1, from its LU factors) over the bound %.3g",
                  condition, kMaxConditionEstimate);
    throw std::invalid_argument(
        std::string("simulation 2-D: the airfoil's influence matrix is too ill-conditioned to "
                    "solve: ") + text +
        ", beyond which a solve keeps fewer than four digits of the doublets; look for panels "
        "that coincide (points given twice, a lower surface lying on the upper one) and mend "
        "the airfoil's coordinates");
  }

  state_ = motion_.At(0.0);
  sigma_ = Eigen::VectorXd::Zero(n);
  mu_ = Eigen::VectorXd::Zero(n);
  mu_prev_ = Eigen::VectorXd::Zero(n);
  mu_prev2_ = Eigen::VectorXd::Zero(n);
  if (!motion_.options().impulsive_start) {
    // Steady flight at the t = 0 attitude before the start: its starting vortex lies far behind.
    BodyState2D steady = state_;
    steady.attitude_rate = 0.0;
    steady.pivot_velocity_inertial = Vec2(-speed, 0.0);
    const Step2DResult s = SteadySolution(body_, steady, speed, options_.moment_reference_x);
    mu_ = Eigen::Map<const Eigen::VectorXd>(s.mu.data(), n);
    sigma_ = Eigen::Map<const Eigen::VectorXd>(s.sigma.data(), n);
    mu_wake_ = s.bound_circulation;
    mu_prev_ = mu_;
    smooth_history_ = 1;
    vortices_.push_back(state_.BodyToInertial(body_.trailing_edge()) +
                        Vec2(options_.far_wake_distance * options_.chord, 0.0));
    circulations_.push_back(-mu_wake_);
    chain_end_strength_ = mu_wake_;
  }
}

Eigen::VectorXd Simulation2D::ChainPotentialAtCentres(const Vec2& newest_end) const {
  const int n = body_.size();
  const int nv = static_cast<int>(vortices_.size());
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  if (nv == 0) return w;
  // Segment k runs from vortex k (downstream) to vortex k+1, or to `newest_end` for the newest,
  // with the cumulative circulation behind it as doublet strength.
  std::vector<Vec2> a(nv), b(nv);
  std::vector<double> m(nv);
  double strength = chain_end_strength_;
  for (int k = nv - 1; k >= 0; --k) {
    a[k] = state_.InertialToBody(vortices_[k]);
    m[k] = strength;
    strength += circulations_[k];
  }
  for (int k = 0; k < nv; ++k) b[k] = k + 1 < nv ? a[k + 1] : newest_end;
  for (int i = 0; i < n; ++i) {
    const Vec2 x = body_.centres()[i];
    double sum = 0.0;
    for (int k = 0; k < nv; ++k) {
      const Vec2 ra = x - a[k], rb = x - b[k];
      sum += m[k] * std::atan2(Cross2(rb, ra), rb.dot(ra));
    }
    w[i] = sum / (2.0 * kPi);
  }
  return w;
}

Step2DResult Simulation2D::Step() {
  if (failed_) return failed_result_;
  const auto start = std::chrono::steady_clock::now();
  if (step_ > 0 && options_.rollup) ConvectWake();
  ++step_;
  const int n = body_.size();
  const double speed = motion_.options().speed;
  state_ = motion_.At(step_ * dt_);

  sigma_ = Sources(body_, state_);
  // The first step of an impulsive start sheds the starting vortex, which left the TE at t = 0
  // as a concentrated vortex: a constant-strength newest panel reaching back to where the TE was
  // then (a one-off system) puts it there. Every later step uses the fixed linear sheet.
  const bool starting_step = step_ == 1 && motion_.options().impulsive_start;
  Eigen::MatrixXd starting_system;
  Eigen::VectorXd rhs;
  Vec2 shed_at;
  if (starting_step) {
    const Vec2 start_te = motion_.At(0.0).BodyToInertial(body_.trailing_edge());
    const Vec2 start_te_body = state_.InertialToBody(start_te);
    starting_system =
        KuttaSystem(body_.DoubletInfluence(),
                    body_.SegmentPotentialAtCentres(start_te_body, body_.trailing_edge()));
    rhs = -(source_influence_ * sigma_ + ChainPotentialAtCentres(start_te_body));
    mu_ = starting_system.partialPivLu().solve(rhs);
    shed_at = start_te;
  } else {
    rhs = -(source_influence_ * sigma_ + ChainPotentialAtCentres(wake_sheet_end_) +
            chain_end_strength_ * sheet_at_end_);
    mu_ = lu_.solve(rhs);
    shed_at = state_.BodyToInertial(wake_sheet_centre_);
  }
  const Eigen::MatrixXd& system = starting_step ? starting_system : system_;
  mu_wake_ = mu_[0] - mu_[n - 1];

  // The 3-D solver's backward difference (loads/unsteady_bernoulli.h), second order at most
  // here where 3-D goes to third. Measured with third order (tests/validation/
  // two_d_unsteady_test.cc): heave and pitch at k = 0.5 moved 0.03-0.04 points of |CL| closer
  // to Theodorsen (+1.48 -> +1.44 %, +1.34 -> +1.31 %), k = 0.1 unchanged, Wagner's worst
  // point (s = 1, just after the impulsive start) 0.474 -> 0.489 %: too little either way to
  // carry a third stored solution in the state. mu_prev_ = 0 on an impulsive start's first step.
  const int earlier = smooth_history_ >= 2 ? 2 : 1;
  Eigen::VectorXd dmu_dt(n);
  for (int i = 0; i < n; ++i) {
    const double samples[3] = {mu_[i], mu_prev_[i], earlier >= 2 ? mu_prev2_[i] : 0.0};
    dmu_dt[i] = BackwardDerivative(samples, earlier, 2, dt_);
  }
  mu_prev2_ = mu_prev_;
  mu_prev_ = mu_;
  smooth_history_ = std::min(smooth_history_ + 1, 2);

  Step2DResult r;
  r.step = step_;
  r.time = state_.time;
  r.alpha = state_.attitude;
  r.heave = state_.heave;
  r.relative_residual = (system * mu_ - rhs).norm() / std::max(rhs.norm(), 1e-300);
  FillLoads(body_, state_, speed, options_.moment_reference_x, sigma_, mu_, dmu_dt, &r);

  // Shed: the newest sheet's vorticity, mu_w(t_n) - mu_w(t_{n-1}), becomes one free vortex at
  // its centre.
  vortices_.push_back(shed_at);
  circulations_.push_back(-(mu_wake_ - chain_end_strength_));
  chain_end_strength_ = mu_wake_;
  double wake = 0.0;
  for (double g : circulations_) wake += g;
  r.wake_circulation = wake;

  summary_.steps = step_;
  summary_.simulated_time = state_.time;
  summary_.wake_vortices = static_cast<int>(vortices_.size());
  summary_.max_relative_residual = std::max(summary_.max_relative_residual, r.relative_residual);
  if (!mu_.allFinite() || !std::isfinite(r.cl) || !std::isfinite(r.cm)) {
    failed_ = true;
    failed_result_ = r;
    summary_.termination = Simulation2DSummary::Termination::kNumericalFailure;
    summary_.message = "non-finite doublet solution at step " + std::to_string(step_);
  }
  summary_.wall_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

Simulation2DSummary Simulation2D::Run(std::vector<Step2DResult>* history) {
  for (int k = 0; k < options_.steps && !failed_; ++k) {
    Step2DResult r = Step();
    if (history) history->push_back(std::move(r));
  }
  if (!failed_) summary_.termination = Simulation2DSummary::Termination::kCompleted;
  return summary_;
}

Simulation2DState Simulation2D::Checkpoint() const {
  Simulation2DState s;
  s.step = step_;
  s.time_step = dt_;
  s.body = state_;
  s.sigma = sigma_;
  s.mu = mu_;
  s.mu_wake = mu_wake_;
  s.mu_prev = mu_prev_;
  s.mu_prev2 = mu_prev2_;
  s.smooth_history = smooth_history_;
  s.vortices = vortices_;
  s.circulations = circulations_;
  s.chain_end_strength = chain_end_strength_;
  s.summary = summary_;
  return s;
}

void Simulation2D::Restore(const Simulation2DState& s) {
  auto fail = [](const std::string& m) {
    throw std::invalid_argument("Simulation2D::Restore: " + m);
  };
  const long n = body_.size();
  if (s.step < 0 || s.smooth_history < 0 || s.smooth_history > 2) fail("step or history out of range");
  if (s.time_step != dt_) fail("the state was advanced with another time step");
  if (s.sigma.size() != n || s.mu.size() != n || s.mu_prev.size() != n || s.mu_prev2.size() != n)
    fail("sigma, mu and the previous solutions need one value per panel");
  if (s.vortices.size() != s.circulations.size()) fail("one circulation per wake vortex");
  if (s.summary.termination == Simulation2DSummary::Termination::kNumericalFailure)
    fail("the state is of a failed run");
  step_ = s.step;
  state_ = s.body;
  sigma_ = s.sigma;
  mu_ = s.mu;
  mu_wake_ = s.mu_wake;
  mu_prev_ = s.mu_prev;
  mu_prev2_ = s.mu_prev2;
  smooth_history_ = s.smooth_history;
  vortices_ = s.vortices;
  circulations_ = s.circulations;
  chain_end_strength_ = s.chain_end_strength;
  summary_ = s.summary;
  failed_ = false;
}

void Simulation2D::ConvectWake() {
  const int nv = static_cast<int>(vortices_.size());
  std::vector<Vec2> xb(nv), v_inertial(nv);
  for (int k = 0; k < nv; ++k) xb[k] = state_.InertialToBody(vortices_[k]);
  for (int k = 0; k < nv; ++k) {
    Vec2 v = body_.InducedVelocity(xb[k], sigma_, mu_, mu_wake_, core_);
    for (int j = 0; j < nv; ++j) {
      if (j != k) v += VortexVelocity(xb[j], circulations_[j], core_, xb[k]);
    }
    v_inertial[k] = state_.BodyToInertialDirection(v);
  }
  for (int k = 0; k < nv; ++k) vortices_[k] += dt_ * v_inertial[k];
}

double Simulation2D::PerturbationPotential(const Vec2& x) const {
  double phi = 0.0;
  for (int j = 0; j < body_.size(); ++j) {
    phi += mu_[j] * DoubletPanelPotential(body_.panels()[j], x) +
           sigma_[j] * SourcePanelPotential(body_.panels()[j], x);
  }
  // After a step the newest vortex sits at the newest panel's far end, so the chain from it to
  // the trailing edge stands for that panel.
  const int nv = static_cast<int>(vortices_.size());
  double strength = chain_end_strength_;
  for (int k = nv - 1; k >= 0; --k) {
    const Vec2 a = state_.InertialToBody(vortices_[k]);
    const Vec2 b = k + 1 < nv ? state_.InertialToBody(vortices_[k + 1]) : body_.trailing_edge();
    phi += strength * DoubletSegmentPotential(a, b, x);
    strength += circulations_[k];
  }
  return phi;
}

Vec2 Simulation2D::PerturbationVelocity(const Vec2& x) const {
  Vec2 v = body_.InducedVelocity(x, sigma_, mu_, mu_wake_, core_);
  for (size_t k = 0; k < vortices_.size(); ++k) {
    v += VortexVelocity(state_.InertialToBody(vortices_[k]), circulations_[k], core_, x);
  }
  return v;
}

}  // namespace upanel::two_d
