#include "solver/checkpoint/simulation_state_io.h"

#include <limits>

namespace upanel {

namespace {

// A tripwire, not a format: a field added to these structs must be written and read below (and
// the format version raised), or a resumed run would silently start from less than a step reads.
#if defined(__GLIBCXX__) && defined(__x86_64__)
static_assert(sizeof(MotionState) == 224, "MotionState changed: update simulation_state_io.cc");
static_assert(sizeof(Coefficients) == 112, "Coefficients changed: update simulation_state_io.cc");
static_assert(sizeof(WakeSheet) == 72, "WakeSheet changed: update simulation_state_io.cc");
static_assert(sizeof(SimulationState) == 600, "SimulationState changed: update simulation_state_io.cc");
#endif

constexpr int kMaxCount = std::numeric_limits<int>::max();

void WriteSheets(std::string_view key, const std::vector<WakeSheet>& sheets,
                 CheckpointTextWriter* out) {
  out->Key(key).Int(static_cast<long long>(sheets.size()));
  for (const WakeSheet& s : sheets) {
    out->Key("sheet").Int(static_cast<long long>(s.node_rows.size())).Int(static_cast<long long>(s.mu.size()));
    for (const std::vector<Vec3>& row : s.node_rows) out->Vectors("nodes", row);
    for (const std::vector<double>& row : s.mu) out->Reals("mu", row);
    out->Reals("age", s.age);
  }
}

std::vector<WakeSheet> ReadSheets(std::string_view key, CheckpointTextReader* in) {
  const long long n = in->Key(key).Int(0, kMaxCount, "a sheet count");
  in->End();
  std::vector<WakeSheet> sheets;
  for (long long i = 0; i < n; ++i) {
    WakeSheet s;
    in->Key("sheet");
    const long long node_rows = in->Int(0, kMaxCount, "a node-row count");
    const long long panel_rows = in->Int(0, kMaxCount, "a panel-row count");
    in->End();
    for (long long r = 0; r < node_rows; ++r) s.node_rows.push_back(in->Vectors3("nodes"));
    for (long long r = 0; r < panel_rows; ++r) s.mu.push_back(in->Reals("mu"));
    s.age = in->Reals("age");
    sheets.push_back(std::move(s));
  }
  return sheets;
}

}  // namespace

void WriteSimulationState(const SimulationState& s, CheckpointTextWriter* out) {
  out->Key("step").Int(s.step);
  out->Key("time_step").Real(s.time_step);
  const MotionState& m = s.motion;
  out->Key("motion.time").Real(m.time);
  out->Key("motion.origin_inertial").Vector(m.origin_inertial);
  out->Key("motion.euler").Vector(m.euler);
  out->Key("motion.euler_rates").Vector(m.euler_rates);
  out->Key("motion.body_to_inertial");
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out->Real(m.body_to_inertial(i, j));
  out->Key("motion.v0_body").Vector(m.v0_body);
  out->Key("motion.omega_body").Vector(m.omega_body);
  out->Key("motion.freestream_body").Vector(m.freestream_body);
  WriteSheets("wake", s.wake, out);
  out->Key("mu_history").Int(static_cast<long long>(s.mu_history.size()));
  for (const Eigen::VectorXd& mu : s.mu_history) out->Reals("mu_previous", mu);
  out->Reals("mu", s.mu);
  out->Reals("sigma", s.sigma);
  out->Reals("cp", s.cp);
  out->Vectors("velocity_body", s.velocity_body);
  const Coefficients& k = s.total;
  out->Key("total.force_body").Vector(k.force_body);
  out->Key("total.moment_body").Vector(k.moment_body);
  out->Key("total.CL_CD_CY").Real(k.CL).Real(k.CD).Real(k.CY);
  out->Key("total.Cl_Cm_Cn").Real(k.Cl).Real(k.Cm).Real(k.Cn);
  out->Key("total.alpha_beta").Real(k.alpha).Real(k.beta);
  WriteSheets("steady_wake", s.steady_wake, out);
  out->Reals("far_wake_gamma", s.far_wake_gamma);
  out->Reals("cp_upper", s.cp_upper);
  out->Reals("cp_lower", s.cp_lower);
  out->Key("sheet_phi_history").Int(static_cast<long long>(s.sheet_phi_history.size()));
  for (const std::vector<double>& phi : s.sheet_phi_history) out->Reals("sheet_phi_previous", phi);
}

SimulationState ReadSimulationState(CheckpointTextReader* in) {
  SimulationState s;
  s.step = static_cast<int>(in->Key("step").Int(0, kMaxCount, "a step count"));
  s.time_step = in->Key("time_step").Real();
  MotionState& m = s.motion;
  m.time = in->Key("motion.time").Real();
  m.origin_inertial = in->Key("motion.origin_inertial").Vector3();
  m.euler = in->Key("motion.euler").Vector3();
  m.euler_rates = in->Key("motion.euler_rates").Vector3();
  in->Key("motion.body_to_inertial");
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.body_to_inertial(i, j) = in->Real();
  m.v0_body = in->Key("motion.v0_body").Vector3();
  m.omega_body = in->Key("motion.omega_body").Vector3();
  m.freestream_body = in->Key("motion.freestream_body").Vector3();
  s.wake = ReadSheets("wake", in);
  const long long history = in->Key("mu_history").Int(0, 3, "a count of at most 3");
  in->End();
  for (long long i = 0; i < history; ++i) s.mu_history.push_back(in->RealVector("mu_previous"));
  s.mu = in->RealVector("mu");
  s.sigma = in->RealVector("sigma");
  s.cp = in->Reals("cp");
  s.velocity_body = in->Vectors3("velocity_body");
  Coefficients& k = s.total;
  k.force_body = in->Key("total.force_body").Vector3();
  k.moment_body = in->Key("total.moment_body").Vector3();
  in->Key("total.CL_CD_CY");
  k.CL = in->Real();
  k.CD = in->Real();
  k.CY = in->Real();
  in->Key("total.Cl_Cm_Cn");
  k.Cl = in->Real();
  k.Cm = in->Real();
  k.Cn = in->Real();
  in->Key("total.alpha_beta");
  k.alpha = in->Real();
  k.beta = in->Real();
  s.steady_wake = ReadSheets("steady_wake", in);
  s.far_wake_gamma = in->Reals("far_wake_gamma");
  s.cp_upper = in->Reals("cp_upper");
  s.cp_lower = in->Reals("cp_lower");
  const long long phi_history = in->Key("sheet_phi_history").Int(0, 3, "a count of at most 3");
  in->End();
  for (long long i = 0; i < phi_history; ++i) s.sheet_phi_history.push_back(in->Reals("sheet_phi_previous"));
  return s;
}

}  // namespace upanel
