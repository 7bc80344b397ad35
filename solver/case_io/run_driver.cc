#include "solver/case_io/run_driver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "solver/case_io/atomic_file.h"
#include "solver/simulation/simulation.h"
#include "solver/two_d/simulation_2d.h"

namespace upanel {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr double kRadToDeg = 180.0 / kPi;

double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Every number in the CSV files: ten significant digits.
std::string F(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string JsonNumber(double v) { return std::isfinite(v) ? F(v) : "null"; }

std::string JsonString(const std::string& s) {
  std::string q = "\"";
  for (char ch : s) {
    switch (ch) {
      case '"': q += "\\\""; break;
      case '\\': q += "\\\\"; break;
      case '\n': q += "\\n"; break;
      case '\t': q += "\\t"; break;
      default:
        if (static_cast<unsigned char>(ch) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", ch);
          q += buf;
        } else {
          q += ch;
        }
    }
  }
  return q + "\"";
}

void CreateFolder(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw std::runtime_error(dir + ": cannot create the output folder" +
                             (ec ? ": " + ec.message() : std::string()));
  }
}

// Files land in the folder one at a time, each listed in the summary once committed.
class OutputFolder {
 public:
  OutputFolder(std::string dir, std::vector<std::string>* files)
      : dir_(std::move(dir)), files_(files) {}
  std::unique_ptr<AtomicFile> Open(const std::string& name) const {
    return std::make_unique<AtomicFile>(dir_, name);
  }
  void Commit(AtomicFile* f) const {
    f->Commit();
    files_->push_back(f->name());
  }
  // The first file of every run: the case with every default the solver resolved filled in.
  void WriteCase(const Case& resolved) const {
    auto f = Open("case.yaml");
    WriteResolvedCase(resolved, f->stream());
    Commit(f.get());
  }

 private:
  std::string dir_;
  std::vector<std::string>* files_;
};

const char kSectionColumns[] =
    "step,time_s,component,span_station_m,chord_m,local_speed_m_s,cl,cd,cm_c4,cl_ref\n";

void WriteSectionRows(std::ostream& out, int step, double time, const std::vector<SectionLoad>& s,
                      const std::vector<std::string>& names) {
  for (const SectionLoad& l : s) {
    out << step << ',' << F(time) << ',' << names[l.component] << ',' << F(l.span_station) << ','
        << F(l.chord) << ',' << F(l.local_speed) << ',' << F(l.cl) << ',' << F(l.cd) << ','
        << F(l.cm) << ',' << F(l.cl_ref) << '\n';
  }
}

void WriteSectionHeader(std::ostream& out, const Case& c) {
  out << "# upanel " << UPANEL_VERSION << " section loads of case '" << c.name
      << "', one row per spanwise strip\n"
      << "# cl, cd: section lift and drag on the local onset speed and chord; cm_c4: about the "
         "quarter chord, nose up positive; cl_ref: section lift L' / (q_ref c)\n"
      << kSectionColumns;
}

std::string Vec3Text(const Vec3& v) {
  std::string s(1, '[');
  s += F(v.x());
  s += ", ";
  s += F(v.y());
  s += ", ";
  s += F(v.z());
  return s += ']';
}

void WriteSummaryJson(std::ostream& out, const RunSummary& s, const std::string& final_time) {
  out << "{\n";
  out << "  \"upanel_version\": " << JsonString(UPANEL_VERSION) << ",\n";
  out << "  \"case\": " << JsonString(s.case_name) << ",\n";
  out << "  \"mode\": " << JsonString(s.mode == CaseMode::k3D ? "3d" : "2d") << ",\n";
  out << "  \"termination\": "
      << JsonString(s.termination == RunTermination::kCompleted ? "completed" : "non-physical")
      << ",\n";
  out << "  \"message\": " << JsonString(s.message) << ",\n";
  out << "  \"panels\": " << s.panels << ",\n";
  out << "  \"" << (s.mode == CaseMode::k3D ? "wake_panels" : "wake_vortices")
      << "\": " << s.wake_elements << ",\n";
  out << "  \"steps\": " << s.steps << ",\n";
  out << "  \"steps_requested\": " << s.steps_requested << ",\n";
  out << "  \"time_step_s\": " << JsonNumber(s.time_step) << ",\n";
  out << "  \"final_time_s\": " << final_time << ",\n";
  out << "  \"wall_time_s\": " << JsonNumber(s.wall_time) << ",\n";
  const ReferenceValues& r = s.reference;
  out << "  \"reference\": {\"area_m2\": " << JsonNumber(r.area)
      << ", \"chord_m\": " << JsonNumber(r.chord) << ", \"span_m\": " << JsonNumber(r.span)
      << ", \"speed_m_s\": " << JsonNumber(r.speed) << ", \"point_m\": [" << JsonNumber(r.point_body.x())
      << ", " << JsonNumber(r.point_body.y()) << ", " << JsonNumber(r.point_body.z()) << "]},\n";
  out << "  \"final_coefficients\": {";
  for (size_t i = 0; i < s.final_coefficients.size(); ++i) {
    out << (i ? ", " : "") << JsonString(s.final_coefficients[i].first) << ": "
        << JsonNumber(s.final_coefficients[i].second);
  }
  out << "},\n";
  out << "  \"max_linear_residual\": " << JsonNumber(s.max_linear_residual) << ",\n";
  out << "  \"max_kelvin_residual\": " << JsonNumber(s.max_kelvin_residual) << ",\n";
  out << "  \"files\": [";
  for (size_t i = 0; i < s.files.size(); ++i) out << (i ? ", " : "") << JsonString(s.files[i]);
  out << "]\n}\n";
}

void FinishSummary(const OutputFolder& folder, RunSummary* s, double final_time, bool any_step) {
  s->files.push_back("summary.json");  // listed in itself
  auto f = folder.Open("summary.json");
  WriteSummaryJson(f->stream(), *s, any_step ? JsonNumber(final_time) : "null");
  f->Commit();
}

// --- 3-D ------------------------------------------------------------------------------------

void WriteHistoryHeader3D(std::ostream& out, const Case& c, const SimulationOptions& so) {
  const ReferenceValues& r = so.reference;
  out << "# upanel " << UPANEL_VERSION << " history of case '" << c.name
      << "' (3-D), one row per completed time step\n";
  out << "# reference: area S = " << F(r.area) << " m^2, chord c = " << F(r.chord)
      << " m, span b = " << F(r.span) << " m, speed V_ref = " << F(r.speed)
      << " m/s, moment point " << Vec3Text(r.point_body) << " m (body axes); time step "
      << F(so.time_step) << " s\n";
  out << "# axes: body x aft, y starboard, z up; the inertial frame coincides with the body frame "
         "at t = 0; x0_m, y0_m, z0_m: the body origin in inertial axes; phi, theta, psi: Euler "
         "angles, R = Rz(psi) Ry(theta) Rx(phi), theta > 0 nose up; rates are Euler-angle rates\n";
  out << "# force_body: (CX, CY, CZ) = F_body / (q S), q = rho V_ref^2 / 2\n";
  out << "# wind axes from the relative wind w at the reference point (alpha = atan2(w_z, w_x), "
         "beta = asin(w_y/|w|)): CD along w, CL along (w x y_body) normalised (up for small "
         "alpha), CY_wind = CL_dir x CD_dir (starboard); when the reference point does not move "
         "relative to the air (hover), wind axes coincide with body axes at alpha = beta = 0\n";
  out << "# moments about the reference point, conventional flight-mechanics signs: Cl (roll) = "
         "-M_x / (q S b): right wing down positive; Cm (pitch) = +M_y / (q S c): nose up "
         "positive; Cn (yaw) = -M_z / (q S b): nose right positive\n";
  out << "# Vt_over_c = V_ref t / c; linear_residual = |A mu - b| / |b|; kelvin_residual = max "
         "|bound + shed circulation| over shedding edges [m^2/s]; CL_wind[NAME]: one component on "
         "the same reference values";
  if (c.RotationDominated()) out << "; revolutions = rotation angle / 360 deg";
  out << "\n";
  out << "step,time_s,Vt_over_c,x0_m,y0_m,z0_m,phi_deg,theta_deg,psi_deg,phi_rate_deg_s,"
         "theta_rate_deg_s,psi_rate_deg_s,alpha_deg,beta_deg,CL_wind,CD_wind,CY_wind,CX_body,"
         "CY_body,CZ_body,Cl_roll,Cm_pitch,Cn_yaw,wake_panels,linear_residual,kelvin_residual";
  for (const std::string& name : c.ComponentNames()) out << ",CL_wind[" << name << "]";
  if (c.RotationDominated()) out << ",revolutions";
  out << "\n";
}

void WriteHistoryRow3D(std::ostream& out, const Case& c, const ReferenceValues& ref,
                       const StepResult& r) {
  const MotionState& s = r.state;
  const Coefficients& k = r.total;
  out << r.step << ',' << F(r.time) << ',' << F(ref.speed * r.time / ref.chord);
  for (int i = 0; i < 3; ++i) out << ',' << F(s.origin_inertial(i));
  for (int i = 0; i < 3; ++i) out << ',' << F(s.euler(i) * kRadToDeg);
  for (int i = 0; i < 3; ++i) out << ',' << F(s.euler_rates(i) * kRadToDeg);
  out << ',' << F(k.alpha * kRadToDeg) << ',' << F(k.beta * kRadToDeg) << ',' << F(k.CL) << ','
      << F(k.CD) << ',' << F(k.CY);
  for (int i = 0; i < 3; ++i) out << ',' << F(k.force_body(i));
  out << ',' << F(k.Cl) << ',' << F(k.Cm) << ',' << F(k.Cn) << ',' << r.wake_panels << ','
      << F(r.linear_residual) << ',' << F(r.kelvin_residual);
  for (const Coefficients& comp : r.components) out << ',' << F(comp.CL);
  if (c.RotationDominated()) out << ',' << F(c.RevolutionRate() * r.time / (2.0 * kPi));
  out << '\n';
}

std::vector<std::pair<std::string, double>> Final3D(const StepResult& r,
                                                    const std::vector<std::string>& names) {
  const Coefficients& k = r.total;
  std::vector<std::pair<std::string, double>> f = {
      {"CL_wind", k.CL},           {"CD_wind", k.CD},         {"CY_wind", k.CY},
      {"CX_body", k.force_body.x()}, {"CY_body", k.force_body.y()}, {"CZ_body", k.force_body.z()},
      {"Cl_roll", k.Cl},           {"Cm_pitch", k.Cm},        {"Cn_yaw", k.Cn},
      {"alpha_deg", k.alpha * kRadToDeg}, {"beta_deg", k.beta * kRadToDeg}};
  for (size_t i = 0; i < r.components.size() && i < names.size(); ++i) {
    f.push_back({"CL_wind[" + names[i] + "]", r.components[i].CL});
  }
  return f;
}

RunSummary Run3D(const Case& c, const RunOptions& opt) {
  const Clock::time_point start = Clock::now();
  std::unique_ptr<Simulation> sim;
  try {
    sim = std::make_unique<Simulation>(c.mesh, Motion(c.motion_options), c.simulation_options);
  } catch (const std::invalid_argument& e) {
    throw CaseError(c.path + ": " + e.what());
  }
  const SimulationOptions& so = sim->options();
  RunSummary s;
  s.case_name = c.name;
  s.mode = CaseMode::k3D;
  s.steps_requested = so.steps;
  s.panels = c.mesh.PanelCount();
  s.time_step = so.time_step;
  s.reference = so.reference;
  const std::vector<std::string> names = c.ComponentNames();

  Case resolved = c;
  resolved.reference.area = so.reference.area;
  resolved.reference.chord = so.reference.chord;
  resolved.reference.span = so.reference.span;
  resolved.reference.speed = so.reference.speed;
  resolved.simulation.time_step = so.time_step;
  resolved.simulation.core_radius = so.wake.core_radius;

  CreateFolder(opt.out_dir);
  const OutputFolder folder(opt.out_dir, &s.files);
  folder.WriteCase(resolved);
  auto history = folder.Open("history.csv");
  WriteHistoryHeader3D(history->stream(), c, so);
  history->stream().flush();
  std::unique_ptr<AtomicFile> sections_history;
  const int every = c.outputs.sections_every;
  if (every > 0) {
    sections_history = folder.Open("sections_history.csv");
    WriteSectionHeader(sections_history->stream(), c);
  }
  for (SimulationObserver* o : opt.observers) sim->AddObserver(o);

  StepResult last;
  bool any_step = false;
  const Clock::time_point stepping = Clock::now();
  const SimulationSummary ss = sim->Run([&](const StepResult& r) {
    WriteHistoryRow3D(history->stream(), c, so.reference, r);
    history->stream().flush();
    if (every > 0 && r.step % every == 0) {
      WriteSectionRows(sections_history->stream(), r.step, r.time, sim->SectionLoads(), names);
    }
    last = r;
    any_step = true;
    if (opt.on_progress) opt.on_progress({r.step, so.steps, r.wake_panels, Since(stepping)});
  });
  folder.Commit(history.get());
  if (sections_history) folder.Commit(sections_history.get());

  s.termination = ss.termination == Termination::kCompleted ? RunTermination::kCompleted
                                                            : RunTermination::kNonPhysical;
  s.message = ss.message;
  s.steps = ss.steps;
  s.wake_elements = ss.wake_panels;
  s.max_linear_residual = ss.max_linear_residual;
  s.max_kelvin_residual = ss.max_kelvin_residual;
  if (any_step) s.final_coefficients = Final3D(last, names);

  if (s.termination == RunTermination::kCompleted && any_step) {
    if (c.outputs.sections) {
      auto f = folder.Open("sections.csv");
      WriteSectionHeader(f->stream(), c);
      WriteSectionRows(f->stream(), last.step, last.time, sim->SectionLoads(), names);
      folder.Commit(f.get());
    }
    if (!c.outputs.chordwise_stations.empty()) {
      auto f = folder.Open("chordwise.csv");
      std::ostream& out = f->stream();
      out << "# upanel " << UPANEL_VERSION << " chordwise Cp of case '" << c.name
          << "' at the last step, on the strip nearest each station asked for\n"
          << "# station_m: the span station asked for; strip_station_m: the strip's centre; "
             "x_over_c: panel centroid along the local chord; Cp on V_ref\n"
          << "step,time_s,component,station_m,strip_station_m,surface,x_over_c,cp\n";
      for (double station : c.outputs.chordwise_stations) {
        for (const ChordwiseCut& cut : sim->Chordwise({station})) {
          for (const ChordwisePoint& p : cut.points) {
            out << last.step << ',' << F(last.time) << ',' << names[cut.component] << ','
                << F(station) << ',' << F(cut.span_station) << ','
                << (p.upper ? "upper" : "lower") << ',' << F(p.x_over_c) << ',' << F(p.cp)
                << '\n';
          }
        }
      }
      folder.Commit(f.get());
    }
  }
  s.wall_time = Since(start);
  FinishSummary(folder, &s, last.time, any_step);
  return s;
}

// --- 2-D ------------------------------------------------------------------------------------

void WriteHistoryHeader2D(std::ostream& out, const Case& c, double dt) {
  const two_d::Simulation2DOptions& so = c.simulation_2d;
  out << "# upanel " << UPANEL_VERSION << " history of case '" << c.name
      << "' (2-D), one row per completed time step\n";
  out << "# reference: chord c = " << F(so.chord) << " m, speed V = " << F(c.motion_2d.speed)
      << " m/s, moment point x = " << F(so.moment_reference_x)
      << " c on the chord line; time step " << F(dt) << " s\n";
  out << "# axes: body x aft along the chord, z up; the airfoil flies along -X; alpha_deg = "
         "alpha0 + theta(t), nose up positive; heave_m: the pivot's Z, up positive\n";
  out << "# CL = F_Z / (q c), normal to the flight path, up; CD = F_X / (q c), along the flight "
         "path, opposing the motion; Cm about the moment point over q c^2, nose up positive; "
         "q = rho V^2 / 2; Vt_over_c = V t / c\n";
  out << "# bound_circulation = mu_upper - mu_lower, wake_circulation = the sum of the wake "
         "vortices, both about +y [m^2/s] (Kelvin: their sum is 0)\n";
  out << "step,time_s,Vt_over_c,alpha_deg,heave_m,CL,CD,Cm,bound_circulation,wake_circulation\n";
}

RunSummary Run2D(const Case& c, const RunOptions& opt) {
  const Clock::time_point start = Clock::now();
  std::unique_ptr<two_d::Simulation2D> sim;
  try {
    sim = std::make_unique<two_d::Simulation2D>(c.airfoil_2d, c.motion_2d, c.simulation_2d);
  } catch (const std::invalid_argument& e) {
    throw CaseError(c.path + ": " + e.what());
  }
  const double dt = sim->time_step();
  const double chord = c.simulation_2d.chord, speed = c.motion_2d.speed;
  RunSummary s;
  s.case_name = c.name;
  s.mode = CaseMode::k2D;
  s.steps_requested = c.simulation_2d.steps;
  s.panels = sim->body().size();
  s.time_step = dt;
  s.reference.chord = chord;
  s.reference.area = chord;  // per unit span
  s.reference.speed = speed;
  s.reference.point_body = Vec3(c.reference.point_x * chord, 0.0, 0.0);

  Case resolved = c;
  resolved.simulation.time_step = dt;
  resolved.simulation.core_radius = sim->core_radius();

  CreateFolder(opt.out_dir);
  const OutputFolder folder(opt.out_dir, &s.files);
  folder.WriteCase(resolved);
  auto history = folder.Open("history.csv");
  std::ostream& out = history->stream();
  WriteHistoryHeader2D(out, c, dt);
  out.flush();

  two_d::Step2DResult last;
  bool any_step = false;
  const Clock::time_point stepping = Clock::now();
  for (int i = 0; i < s.steps_requested; ++i) {
    two_d::Step2DResult r = sim->Step();
    if (sim->Summary().termination == two_d::Simulation2DSummary::Termination::kNumericalFailure) {
      s.termination = RunTermination::kNonPhysical;
      s.message = sim->Summary().message;
      break;
    }
    out << r.step << ',' << F(r.time) << ',' << F(speed * r.time / chord) << ','
        << F(r.alpha * kRadToDeg) << ',' << F(r.heave) << ',' << F(r.cl) << ',' << F(r.cd) << ','
        << F(r.cm) << ',' << F(r.bound_circulation) << ',' << F(r.wake_circulation) << '\n';
    out.flush();
    last = std::move(r);
    any_step = true;
    s.steps = last.step;
    if (opt.on_progress) {
      opt.on_progress({last.step, s.steps_requested, static_cast<int>(sim->WakeVortices().size()),
                       Since(stepping)});
    }
  }
  folder.Commit(history.get());
  if (any_step && s.termination == RunTermination::kCompleted) {
    // The last step's surface Cp (the 2-D counterpart of chordwise.csv) and wake vortices.
    auto f = folder.Open("chordwise.csv");
    std::ostream& cp = f->stream();
    cp << "# upanel " << UPANEL_VERSION << " surface Cp of 2-D case '" << c.name
       << "' at the last step; x_over_c: panel centre along the chord from the LE; Cp on V\n"
       << "step,time_s,component,station_m,strip_station_m,surface,x_over_c,cp\n";
    const std::vector<Vec2>& centres = sim->PanelCentres();
    const size_t n = centres.size();
    for (size_t i = 0; i < n; ++i) {
      // Panels run in Selig order, upper TE -> LE -> lower TE.
      cp << last.step << ',' << F(last.time) << ",airfoil,0,0," << (i < n / 2 ? "upper" : "lower")
         << ',' << F(centres[i].x() / chord) << ',' << F(last.cp[i]) << '\n';
    }
    folder.Commit(f.get());
    auto w = folder.Open("wake_vortices.csv");
    std::ostream& wv = w->stream();
    wv << "# upanel " << UPANEL_VERSION << " wake vortices of 2-D case '" << c.name
       << "' at the last step, inertial axes, in shedding order (oldest first)\n"
       << "x_m,z_m,circulation_m2_s\n";
    const std::vector<Vec2>& xv = sim->WakeVortices();
    const std::vector<double>& gv = sim->WakeCirculations();
    for (size_t i = 0; i < xv.size(); ++i) {
      wv << F(xv[i].x()) << ',' << F(xv[i].y()) << ',' << F(i < gv.size() ? gv[i] : 0.0) << '\n';
    }
    folder.Commit(w.get());
  }
  const two_d::Simulation2DSummary& ss = sim->Summary();
  s.wake_elements = static_cast<int>(sim->WakeVortices().size());
  s.max_linear_residual = ss.max_relative_residual;
  s.max_kelvin_residual = ss.max_kelvin_error;
  if (any_step) {
    s.final_coefficients = {{"CL", last.cl},
                            {"CD", last.cd},
                            {"Cm", last.cm},
                            {"alpha_deg", last.alpha * kRadToDeg},
                            {"bound_circulation", last.bound_circulation},
                            {"wake_circulation", last.wake_circulation}};
  }
  s.wall_time = Since(start);
  FinishSummary(folder, &s, last.time, any_step);
  return s;
}

}  // namespace

std::string RunSummary::BriefReport() const {
  std::ostringstream o;
  if (termination == RunTermination::kCompleted) {
    o << "completed " << steps << " steps";
  } else {
    o << "stopped after " << steps << " of " << steps_requested << " steps (non-physical: "
      << message << ")";
  }
  o << ", " << panels << " panels, " << wake_elements
    << (mode == CaseMode::k3D ? " wake panels, " : " wake vortices, ") << F(wall_time) << " s";
  const int shown = std::min<int>(3, static_cast<int>(final_coefficients.size()));
  for (int i = 0; i < shown; ++i) {
    o << (i ? " " : "; ") << final_coefficients[i].first << " " << F(final_coefficients[i].second);
  }
  return o.str();
}

RunSummary RunCase(const Case& c, const RunOptions& options) {
  if (options.out_dir.empty()) throw std::invalid_argument("RunCase: out_dir is empty");
  return c.mode == CaseMode::k3D ? Run3D(c, options) : Run2D(c, options);
}

}  // namespace upanel
