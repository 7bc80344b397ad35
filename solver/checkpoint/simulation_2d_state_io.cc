#include "solver/checkpoint/simulation_2d_state_io.h"

#include <limits>

namespace upanel {

namespace {

using two_d::Simulation2DState;
using two_d::Simulation2DSummary;

// A tripwire, not a format: a field added to these structs must be written and read below (and
// the format version raised), or a resumed run would silently start from less than a step reads.
#if defined(__GLIBCXX__) && defined(__x86_64__)
static_assert(sizeof(two_d::BodyState2D) == 80, "BodyState2D changed: update simulation_2d_state_io.cc");
static_assert(sizeof(Simulation2DSummary) == 80, "Simulation2DSummary changed: update simulation_2d_state_io.cc");
static_assert(sizeof(Simulation2DState) == 320, "Simulation2DState changed: update simulation_2d_state_io.cc");
#endif

constexpr int kMaxCount = std::numeric_limits<int>::max();

const char* TerminationWord(Simulation2DSummary::Termination t) {
  switch (t) {
    case Simulation2DSummary::Termination::kRunning: return "running";
    case Simulation2DSummary::Termination::kCompleted: return "completed";
    case Simulation2DSummary::Termination::kNumericalFailure: return "failed";
  }
  return "running";
}

}  // namespace

void WriteSimulation2DState(const Simulation2DState& s, CheckpointTextWriter* out) {
  out->Key("step").Int(s.step);
  out->Key("time_step").Real(s.time_step);
  out->Key("body.time").Real(s.body.time);
  out->Key("body.attitude").Real(s.body.attitude);
  out->Key("body.attitude_rate").Real(s.body.attitude_rate);
  out->Key("body.heave").Real(s.body.heave);
  out->Key("body.pivot_body").Vector(s.body.pivot_body);
  out->Key("body.pivot_inertial").Vector(s.body.pivot_inertial);
  out->Key("body.pivot_velocity_inertial").Vector(s.body.pivot_velocity_inertial);
  out->Reals("sigma", s.sigma);
  out->Reals("mu", s.mu);
  out->Key("mu_wake").Real(s.mu_wake);
  out->Reals("mu_prev", s.mu_prev);
  out->Reals("mu_prev2", s.mu_prev2);
  out->Key("smooth_history").Int(s.smooth_history);
  out->Vectors("vortices", s.vortices);
  out->Reals("circulations", s.circulations);
  out->Key("chain_end_strength").Real(s.chain_end_strength);
  const Simulation2DSummary& m = s.summary;
  out->Key("summary.termination").Word(TerminationWord(m.termination));
  out->Key("summary.message").Text(m.message);
  out->Key("summary.steps").Int(m.steps);
  out->Key("summary.simulated_time").Real(m.simulated_time);
  out->Key("summary.wall_seconds").Real(m.wall_seconds);
  out->Key("summary.wake_vortices").Int(m.wake_vortices);
  out->Key("summary.max_relative_residual").Real(m.max_relative_residual);
}

Simulation2DState ReadSimulation2DState(CheckpointTextReader* in) {
  Simulation2DState s;
  s.step = static_cast<int>(in->Key("step").Int(0, kMaxCount, "a step count"));
  s.time_step = in->Key("time_step").Real();
  s.body.time = in->Key("body.time").Real();
  s.body.attitude = in->Key("body.attitude").Real();
  s.body.attitude_rate = in->Key("body.attitude_rate").Real();
  s.body.heave = in->Key("body.heave").Real();
  s.body.pivot_body = in->Key("body.pivot_body").Vector2();
  s.body.pivot_inertial = in->Key("body.pivot_inertial").Vector2();
  s.body.pivot_velocity_inertial = in->Key("body.pivot_velocity_inertial").Vector2();
  s.sigma = in->RealVector("sigma");
  s.mu = in->RealVector("mu");
  s.mu_wake = in->Key("mu_wake").Real();
  s.mu_prev = in->RealVector("mu_prev");
  s.mu_prev2 = in->RealVector("mu_prev2");
  s.smooth_history = static_cast<int>(in->Key("smooth_history").Int(0, 2, "0, 1 or 2"));
  s.vortices = in->Vectors2("vortices");
  s.circulations = in->Reals("circulations");
  s.chain_end_strength = in->Key("chain_end_strength").Real();
  Simulation2DSummary& m = s.summary;
  const std::string t = in->Key("summary.termination").Word("running, completed or failed");
  if (t == "running") {
    m.termination = Simulation2DSummary::Termination::kRunning;
  } else if (t == "completed") {
    m.termination = Simulation2DSummary::Termination::kCompleted;
  } else if (t == "failed") {
    m.termination = Simulation2DSummary::Termination::kNumericalFailure;
  } else {
    in->Fail("running, completed or failed in `summary.termination`", "`" + t + "`");
  }
  m.message = in->Key("summary.message").Text();
  m.steps = static_cast<int>(in->Key("summary.steps").Int(0, kMaxCount, "a step count"));
  m.simulated_time = in->Key("summary.simulated_time").Real();
  m.wall_seconds = in->Key("summary.wall_seconds").Real();
  m.wake_vortices = static_cast<int>(in->Key("summary.wake_vortices").Int(0, kMaxCount, "a count"));
  m.max_relative_residual = in->Key("summary.max_relative_residual").Real();
  in->End();
  return s;
}

}  // namespace upanel
