#include "solver/case_io/run_driver.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <span>
#include <sstream>
#include <stdexcept>

#include <omp.h>

#include "solver/case_io/atomic_file.h"
#include "solver/case_io/csv_row.h"
#include "solver/case_io/streamed_file.h"
#include "solver/checkpoint/checkpoint_error.h"
#include "solver/checkpoint/fnv1a64.h"
#include "solver/case_io/json_text.h"
#include "solver/case_io/output_schema.h"
#include "solver/case_io/csv_table.h"
#include "solver/case_io/field_writer.h"
#include "solver/simulation/field_probes.h"
#include "solver/simulation/flow_field.h"
#include "solver/loads/blade_chordwise.h"
#include "solver/loads/rotor_loads.h"
#include "solver/simulation/circulation_check.h"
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

// The tables' number format, also for the numbers in their comment lines and the brief report.
std::string F(double v) { return FormatCsvNumber(v); }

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
  // The first file of every run: the case with every default the solver resolved filled in
  // (ResolvedCaseText).
  void WriteCase(const std::string& text) const {
    auto f = Open(output_files::kCase);
    f->stream() << text;
    Commit(f.get());
  }
  // A table that grows row by row under its name: created, or on a resume cut back to where the
  // checkpoint left it (`resume` not null).
  std::unique_ptr<StreamedFile> Stream(const std::string& name, const RunCheckpoint* resume) const {
    if (!resume) return std::make_unique<StreamedFile>(dir_, name);
    for (const auto& [stream, mark] : resume->streams) {
      if (stream == name) return std::make_unique<StreamedFile>(dir_, name, mark, CheckpointPath());
    }
    throw CheckpointError(CheckpointPath() + ": no `stream " + name + "` line, which this case writes");
  }
  void Close(StreamedFile* f) const {
    f->Close();
    files_->push_back(f->name());
  }
  std::string CheckpointPath() const { return (fs::path(dir_) / kCheckpointFile).string(); }
  // A run that starts afresh in a folder drops an earlier run's checkpoint first, so that a kill
  // before its own first one leaves nothing that would resume the earlier run.
  void RemoveCheckpoint() const {
    std::error_code ec;
    fs::remove(CheckpointPath(), ec);
  }
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  std::vector<std::string>* files_;
};

std::string ResolvedCaseText(const Case& resolved) {
  std::ostringstream text;
  WriteResolvedCase(resolved, text);
  return text.str();
}

// The checkpoints of one run: OUT/checkpoint after every `every`-th step (not after the last:
// a finished run has nothing to continue), written through an AtomicFile, so a run killed
// while writing one keeps the one before.
class Checkpoints {
 public:
  Checkpoints(const OutputFolder& folder, int every, int steps, bool two_d, const std::string& case_text)
      : folder_(folder), every_(every), steps_(steps) {
    header_.upanel_version = UPANEL_VERSION;
    header_.case_hash = Fnv1a64::ToHex(Fnv1a64::Of(case_text));
    header_.two_d = two_d;
    header_.threads = omp_get_max_threads();
  }
  bool Due(int step) const { return every_ > 0 && step % every_ == 0 && step < steps_; }
  // `streams`: the files growing during the run, as they are now (every row of `step` flushed);
  // `state()` copies the solver's state (timed with the rest, as part of a checkpoint's cost).
  template <class MakeState>
  void Write(int step, double max_linear_residual, const std::vector<const StreamedFile*>& streams,
             const MakeState& state,
             std::vector<RunCheckpoint::PotentialHistory> potential_histories = {}) {
    const Clock::time_point t0 = Clock::now();
    RunCheckpoint c;
    c.header = header_;
    c.steps = step;
    c.max_linear_residual = max_linear_residual;
    for (const StreamedFile* f : streams) c.streams.emplace_back(f->name(), f->mark());
    c.state = state();
    c.potential_histories = std::move(potential_histories);
    AtomicFile f(folder_.dir(), kCheckpointFile);
    f.stream() << RunCheckpointText(c);
    f.Commit();
    ++written_;
    seconds_ += Since(t0);
  }
  // Once the run has ended (summary.json says how): the checkpoint can only repeat it.
  void Remove() const { folder_.RemoveCheckpoint(); }
  int written() const { return written_; }
  double seconds() const { return seconds_; }

 private:
  const OutputFolder& folder_;
  int every_, steps_;
  RunCheckpointHeader header_;
  int written_ = 0;
  double seconds_ = 0.0;
};

// A table's head: the title line "# upanel VERSION TITLE", the `notes` (the run's reference
// values, axes and conventions), one "# NAME [UNIT]: MEANING" line per column, the header row.
void WriteTableHead(std::ostream& out, const CsvRow& row, const std::string& title,
                    std::span<const OutputColumn> columns, const std::vector<std::string>& notes = {}) {
  out << "# upanel " << UPANEL_VERSION << " " << title << "\n";
  for (const std::string& note : notes) out << "# " << note << "\n";
  WriteColumnComments(out, columns);
  row.WriteHeader(out);
}

// Samples the probes when the simulation's observers are called (Simulation::Step's step 6).
// The flow fields too: on the steps they are written (every `fields_every`-th and the last)
// and, for their dphi/dt, the potential on the three steps before.
class ProbeObserver : public SimulationObserver {
 public:
  explicit ProbeObserver(const Simulation* sim) : sim_(sim) {}
  void OnStep(const SimulationSnapshot& /*snapshot*/) override {
    if (probes) samples = probes->Sample(*sim_, dt);
    const int step = sim_->step();
    field_samples.clear();
    if (fields.empty()) return;
    if (FieldDue(step)) {
      for (FieldProbes& f : fields) field_samples.push_back(f.Sample(*sim_, dt));
      return;
    }
    for (int ahead = 1; ahead <= 3; ++ahead) {
      if (FieldDue(step + ahead)) {
        for (FieldProbes& f : fields) f.Advance(*sim_);
        return;
      }
    }
  }
  bool FieldDue(int step) const {
    return step >= 1 && step <= steps && ((fields_every > 0 && step % fields_every == 0) || step == steps);
  }
  FieldProbes* probes = nullptr;
  double dt = 0.0;
  std::vector<ProbeSample> samples;
  std::vector<FieldProbes> fields;
  int fields_every = 0, steps = 0;
  std::vector<std::vector<ProbeSample>> field_samples;  // this step's, when due

 private:
  const Simulation* sim_;
};

// `vorticity`: the row has a vorticity_1_s column (a field's line).
void WriteProbeRows(std::ostream& out, CsvRow& row, int step, double time,
                    const std::vector<ProbeSample>& samples, bool vorticity = false) {
  for (size_t i = 0; i < samples.size(); ++i) {
    const ProbeSample& p = samples[i];
    row.Set(columns::kStep, step);
    row.Set(columns::kTime, time);
    row.Set(columns::kProbe, static_cast<double>(i));
    row.Set(columns::kProbeX, p.x_inertial.x());
    row.Set(columns::kProbeY, p.x_inertial.y());
    row.Set(columns::kProbeZ, p.x_inertial.z());
    row.Set(columns::kProbeInside, p.inside ? 1.0 : 0.0);
    row.Set(columns::kProbeU, p.v_inertial.x());
    row.Set(columns::kProbeV, p.v_inertial.y());
    row.Set(columns::kProbeW, p.v_inertial.z());
    row.Set(columns::kProbeURel, p.v_rel_body.x());
    row.Set(columns::kProbeVRel, p.v_rel_body.y());
    row.Set(columns::kProbeWRel, p.v_rel_body.z());
    // Seventeen digits: a resumed run reads its dphi/dt history back from here, bit for bit.
    char phi[40];
    std::snprintf(phi, sizeof(phi), "%.17g", p.phi);
    row.SetText(columns::kProbePhi, phi);
    row.Set(columns::kProbeCp, p.cp);
    if (vorticity) row.Set("vorticity_1_s", p.vorticity);
    row.Write(out);
  }
}

// The flow fields of one step: a .vti per field (and a .csv per line) in OUT/vtk/fields, then
// the collection OUT/vtk/run_fields.pvd rewritten with them.
void WriteFields(const std::string& out_dir, const Case& c, const std::vector<FieldGrid>& grids,
                 const MotionState& state, int step, double time,
                 const std::vector<std::vector<ProbeSample>>& samples, std::vector<FieldFile>* files) {
  const fs::path vtk = fs::path(out_dir) / "vtk";
  const fs::path folder = vtk / "fields";
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw std::runtime_error(folder.string() + ": cannot be created: " + ec.message());
  char number[16];
  std::snprintf(number, sizeof(number), "%06d", step);
  for (size_t f = 0; f < grids.size(); ++f) {
    const FieldSpec& spec = c.outputs.fields[f];
    const FieldGrid& g = grids[f];
    const Vec3 corner = spec.body_frame ? state.ToInertial(g.corner) : g.corner;
    const Mat3 axes = spec.body_frame ? Mat3(state.body_to_inertial * g.axes) : g.axes;
    const std::string stem = spec.name + "_" + number;
    AtomicFile vti(folder.string(), stem + ".vti");
    WriteFieldVti(vti.stream(), g, corner, axes, samples[f]);
    vti.Commit();
    files->push_back({time, static_cast<int>(f), "fields/" + stem + ".vti"});
    if (spec.kind == FieldSpec::Kind::kLine) {
      AtomicFile csv(folder.string(), stem + ".csv");
      CsvRow row(kProbeColumns, {"vorticity_1_s"});
      WriteTableHead(csv.stream(), row,
                     "flow along the line '" + spec.name + "' of case '" + c.name + "' at step " +
                         std::to_string(step) + " (probe: the point's index from `from`)",
                     kProbeColumns, {"vorticity_1_s [1/s]: |curl v|, central differences"});
      WriteProbeRows(csv.stream(), row, step, time, samples[f], true);
      csv.Commit();
    }
  }
  AtomicFile pvd(vtk.string(), "run_fields.pvd");
  WriteFieldCollection(pvd.stream(), *files);
  pvd.Commit();
}

// The probes' potentials of the last three steps in probes.csv (newest first), for a resumed run.
std::deque<std::vector<double>> ReadProbeHistory(const std::string& path, size_t probes) {
  const CsvTable t = CsvTable::Read(path);
  const std::vector<double> step = t.NumericColumn(columns::kStep.name);
  const std::vector<double> index = t.NumericColumn(columns::kProbe.name);
  const std::vector<double> phi = t.NumericColumn(columns::kProbePhi.name);
  std::deque<std::vector<double>> history;
  for (int r = t.rows() - 1; r >= 0 && history.size() <= 3; --r) {
    if (history.empty() || (r + 1 < t.rows() && step[r] != step[r + 1])) {
      history.push_back(std::vector<double>(probes, 0.0));
    }
    const size_t i = static_cast<size_t>(index[r]);
    if (i < probes) history.back()[i] = phi[r];
  }
  if (history.size() > 3) history.pop_back();
  return history;
}

// One row per spanwise strip, the same columns in sections.csv and sections_history.csv.
// `rotor_radius`: per component, its rotor's R for a blade, 0 off blades; empty in a case without
// a rotor, whose tables have no r_over_R column.
void WriteSectionRows(std::ostream& out, CsvRow& row, int step, double time,
                      const std::vector<SectionLoad>& s, const std::vector<std::string>& names,
                      const std::vector<double>& rotor_radius) {
  using namespace columns;
  for (const SectionLoad& l : s) {
    if (!rotor_radius.empty()) {
      const double radius = rotor_radius[l.component];
      row.Set(kROverR, radius > 0.0 ? l.span_station / radius : std::nan(""));
    }
    row.Set(kStep, step);
    row.Set(kTime, time);
    row.SetText(kComponent, names[l.component]);
    row.Set(kSpanStation, l.span_station);
    row.Set(kSectionChord, l.chord);
    row.Set(kLocalSpeed, l.local_speed);
    row.Set(kSectionCl, l.cl);
    row.Set(kSectionCd, l.cd);
    row.Set(kSectionCm, l.cm);
    row.Set(kSectionClRef, l.cl_ref);
    row.Write(out);
  }
}

void WriteSectionHeader(std::ostream& out, const CsvRow& row, const Case& c) {
  std::vector<OutputColumn> columns(kSectionColumns.begin(), kSectionColumns.end());
  std::vector<std::string> notes;
  if (c.FirstRotor()) {
    columns.push_back(columns::kROverR);
    notes.push_back("rotor blades: span_station_m is the strip's distance from the rotor axis, "
                    "cl and cd are on its local speed (Omega r in hover), cl_ref on V_ref");
  }
  WriteTableHead(out, row, "section loads of case '" + c.name + "', one row per spanwise strip",
                 columns, notes);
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

// null when nothing was checked (the run stopped early; the errors: no edge had its loops), so
// that a missing check never reads as a zero error.
Json CirculationJson(const RunCirculationCheck& c) {
  if (!c.done) return nullptr;
  const bool any = c.edges_checked > 0;
  return {{"edges", c.edges},
          {"edges_checked", c.edges_checked},
          {"scale_m2_s", any ? Json(c.scale) : Json(nullptr)},
          {"kutta_error", any ? Json(c.kutta_error) : Json(nullptr)},
          {"kelvin_error", any ? Json(c.kelvin_error) : Json(nullptr)},
          {"closed_error", any ? Json(c.closed_error) : Json(nullptr)}};
}

// `running`: the summary a run starts with, replaced by the final one when it ends.
Json SummaryJson(const RunSummary& s, double final_time, bool any_step, bool running = false) {
  Json j;
  j["upanel_version"] = UPANEL_VERSION;
  j["case"] = s.case_name;
  j["mode"] = s.mode == CaseMode::k3D ? "3d" : "2d";
  j["termination"] = running ? "running"
                     : s.termination == RunTermination::kCompleted ? "completed" : "non-physical";
  j["message"] = s.message;
  j["panels"] = s.panels;
  j[s.mode == CaseMode::k3D ? "wake_panels" : "wake_vortices"] = s.wake_elements;
  j["steps"] = s.steps;
  j["steps_requested"] = s.steps_requested;
  j["time_step_s"] = s.time_step;
  j["motion_period_s"] = s.motion_period > 0.0 ? Json(s.motion_period) : Json(nullptr);
  j["final_time_s"] = any_step ? Json(final_time) : Json(nullptr);
  j["wall_time_s"] = s.wall_time;
  j["resumed_from_step"] = s.resumed_from_step >= 0 ? Json(s.resumed_from_step) : Json(nullptr);
  j["checkpoints"] = {{"written", s.checkpoints}, {"wall_time_s", s.checkpoint_time}};
  const ReferenceValues& r = s.reference;
  j["reference"] = {{"area_m2", r.area},
                    {"chord_m", r.chord},
                    {"span_m", r.span},
                    {"speed_m_s", r.speed},
                    {"point_m", Json::array({r.point_body.x(), r.point_body.y(), r.point_body.z()})}};
  Json& coefficients = j["final_coefficients"] = Json::object();
  for (const auto& [name, value] : s.final_coefficients) coefficients[name] = value;
  j["max_linear_residual"] = s.max_linear_residual;
  j["circulation_check"] = CirculationJson(s.circulation);
  if (!s.transpiration.empty()) {
    Json patches = Json::array();
    for (const TranspirationPatch& p : s.transpiration) {
      patches.push_back({{"name", p.name},
                         {"panels", p.panels.size()},
                         {"area_m2", p.area},
                         {"normal_velocity_m_s", p.normal_velocity},
                         {"flow_m3_s", p.flow}});
    }
    j["transpiration"] = {{"patches", patches},
                          {"net_flow_m3_s", s.net_transpiration_flow},
                          {"closes", s.transpiration_closes}};
  }
  j["files"] = s.files;
  return j;
}

void FinishSummary(const OutputFolder& folder, RunSummary* s, double final_time, bool any_step) {
  s->files.push_back(output_files::kSummary);  // listed in itself
  auto f = folder.Open(output_files::kSummary);
  f->stream() << JsonText(SummaryJson(*s, final_time, any_step));
  f->Commit();
}

// At the start of a run, after case.yaml: "termination": "running" until FinishSummary.
void StartSummary(const OutputFolder& folder, const RunSummary& s) {
  auto f = folder.Open(output_files::kSummary);
  f->stream() << JsonText(SummaryJson(s, 0.0, false, true));
  f->Commit();
}

// --- 3-D ------------------------------------------------------------------------------------

// A rotor of the case and its blades' component indices (mesh order), for RotorLoads.
struct RotorBlades {
  std::string name;
  std::vector<int> blades;
  RotorGeometry geometry;
};

std::vector<RotorBlades> Rotors(const Case& c) {
  std::vector<RotorBlades> out;
  const std::vector<std::string> names = c.ComponentNames();
  for (const CaseComponent& comp : c.components) {
    const CaseRotor* rotor = std::get_if<CaseRotor>(&comp);
    if (!rotor) continue;
    RotorBlades r;
    r.name = rotor->name;
    for (int k = 1; k <= rotor->blades; ++k) {
      const auto it = std::find(names.begin(), names.end(), rotor->name + ".blade" + std::to_string(k));
      if (it != names.end()) r.blades.push_back(static_cast<int>(it - names.begin()));
    }
    r.geometry.hub_body = rotor->hub;
    r.geometry.axis_body = rotor->axis;
    r.geometry.omega = rotor->direction == RotorDirection::kCcw ? rotor->omega : -rotor->omega;
    r.geometry.radius = rotor->radius;
    out.push_back(std::move(r));
  }
  return out;
}

// Per component, the R of the rotor it is a blade of, 0 off blades; empty without rotors.
std::vector<double> BladeRadii(const Case& c, const std::vector<RotorBlades>& rotors) {
  if (rotors.empty()) return {};
  std::vector<double> radius(c.ComponentNames().size(), 0.0);
  for (const RotorBlades& r : rotors)
    for (int b : r.blades) radius[b] = r.geometry.radius;
  return radius;
}

// rotor_chordwise.csv: every blade of every rotor at each of outputs.rotor_stations (r/R of its
// own rotor), in rotor, station, blade order.
void WriteRotorChordwise(std::ostream& out, const Case& c, const Simulation& sim,
                         const std::vector<RotorBlades>& rotors,
                         const std::vector<std::string>& names, const StepResult& last) {
  using namespace columns;
  CsvRow row(kRotorChordwiseColumns);
  WriteTableHead(
      out, row,
      "chordwise Cp of the rotor blades of case '" + c.name + "' at the last step, at r/R asked for",
      kRotorChordwiseColumns,
      {"cp_local is on the section's local speed local_speed_m_s (the onset at the quarter chord "
       "less its spanwise part: Omega r in hover), as rotor experiments tabulate it, not on the "
       "tip speed V_ref = " + F(sim.options().reference.speed) + " m/s of chordwise.csv",
       "each station is linear in r between the two strip centres that bracket it (strip_inner_m, "
       "strip_outer_m), panel by panel; outside the first and last strip centres that strip alone"});
  const std::vector<SectionLoad> sections = sim.SectionLoads();
  for (const RotorBlades& rotor : rotors) {
    for (double station : c.outputs.rotor_stations) {
      for (int b : rotor.blades) {
        const BladeStationCut cut = BladeChordwise(sim.mesh(), sim.panels_body(), sim.cp(), sections,
                                                   sim.options().reference.speed, b,
                                                   rotor.geometry.radius, station);
        for (const ChordwisePoint& p : cut.points) {
          row.Set(kStep, last.step);
          row.Set(kTime, last.time);
          row.SetText(kComponent, names[b]);
          row.Set(kROverR, station);
          row.Set(kRadius, cut.radius);
          row.Set(kStripInner, cut.inner_station);
          row.Set(kStripOuter, cut.outer_station);
          row.Set(kOuterWeight, cut.outer_weight);
          row.Set(kStationSpeed, cut.local_speed);
          row.SetText(kSurface, p.sheet ? "sheet" : p.upper ? "upper" : "lower");
          row.Set(kXOverC, p.x_over_c);
          row.Set(kCpLocal, p.cp);
          row.Write(out);
        }
      }
    }
  }
}

// The history's columns: the schema's, one CL_wind[NAME] per component, revolutions when asked,
// then per rotor CT, CQ, CP and FM and per blade CT (rotor_loads.h).
CsvRow HistoryRow3D(const Case& c) {
  std::vector<std::string> extra;
  const std::vector<std::string> names = c.ComponentNames();
  for (const std::string& name : names) extra.push_back(ComponentCLColumn(name));
  if (c.RotationDominated()) extra.push_back(columns::kRevolutions.name);
  for (const RotorBlades& r : Rotors(c)) {
    for (const OutputColumn* col : {&columns::kRotorCT, &columns::kRotorCQ, &columns::kRotorCP, &columns::kRotorFM})
      extra.push_back(RotorColumn(*col, r.name));
    for (int b : r.blades) extra.push_back(RotorColumn(columns::kRotorCT, names[b]));
  }
  return CsvRow(kHistory3DColumns, extra);
}

void WriteHistoryHeader3D(std::ostream& out, const CsvRow& row, const Case& c,
                          const SimulationOptions& so) {
  const ReferenceValues& r = so.reference;
  std::vector<OutputColumn> columns(kHistory3DColumns.begin(), kHistory3DColumns.end());
  columns.push_back(columns::kComponentCL);
  if (c.RotationDominated()) columns.push_back(columns::kRevolutions);
  if (!Rotors(c).empty()) {
    for (const OutputColumn& col : {columns::kRotorCT, columns::kRotorCQ, columns::kRotorCP, columns::kRotorFM})
      columns.push_back(col);
  }
  WriteTableHead(
      out, row, "history of case '" + c.name + "' (3-D), one row per completed time step", columns,
      {"reference: area S = " + F(r.area) + " m^2, chord c = " + F(r.chord) + " m, span b = " +
           F(r.span) + " m, speed V_ref = " + F(r.speed) + " m/s, moment point " +
           Vec3Text(r.point_body) + " m (body axes); time step " + F(so.time_step) + " s",
       "axes: body x aft, y starboard, z up; the inertial frame coincides with the body frame at "
       "t = 0; rates are Euler-angle rates, R = Rz(psi) Ry(theta) Rx(phi)",
       "coefficients on q = rho V_ref^2 / 2 and S (moments also on b or c), moments about the "
       "reference point with conventional flight-mechanics signs; wind axes from the relative "
       "wind w at the reference point, which coincide with body axes at alpha = beta = 0 when the "
       "point does not move relative to the air (hover)"});
}

// `rotors`: Rotors(c), found once per run rather than per row.
void WriteHistoryRow3D(std::ostream& out, CsvRow& row, const Case& c, const ReferenceValues& ref,
                       const std::vector<std::string>& names,
                       const std::vector<RotorBlades>& rotors, const StepResult& r) {
  using namespace columns;
  const MotionState& s = r.state;
  const Coefficients& k = r.total;
  row.Set(kStep, r.step);
  row.Set(kTime, r.time);
  row.Set(kVtOverC, ref.speed * r.time / ref.chord);
  row.Set(kX0, s.origin_inertial.x());
  row.Set(kY0, s.origin_inertial.y());
  row.Set(kZ0, s.origin_inertial.z());
  row.Set(kPhi, s.euler(0) * kRadToDeg);
  row.Set(kTheta, s.euler(1) * kRadToDeg);
  row.Set(kPsi, s.euler(2) * kRadToDeg);
  row.Set(kPhiRate, s.euler_rates(0) * kRadToDeg);
  row.Set(kThetaRate, s.euler_rates(1) * kRadToDeg);
  row.Set(kPsiRate, s.euler_rates(2) * kRadToDeg);
  row.Set(kAlpha, k.alpha * kRadToDeg);
  row.Set(kBeta, k.beta * kRadToDeg);
  row.Set(kCLWind, k.CL);
  row.Set(kCDWind, k.CD);
  row.Set(kCDiTrefftz, r.trefftz.CDi);
  row.Set(kCLTrefftz, r.trefftz.CL);
  row.Set(kCYWind, k.CY);
  row.Set(kCXBody, k.force_body.x());
  row.Set(kCYBody, k.force_body.y());
  row.Set(kCZBody, k.force_body.z());
  row.Set(kClRoll, k.Cl);
  row.Set(kCmPitch, k.Cm);
  row.Set(kCnYaw, k.Cn);
  row.Set(kWakePanels, r.wake_panels);
  row.Set(kLinearResidual, r.linear_residual);
  for (size_t i = 0; i < names.size(); ++i) row.Set(ComponentCLColumn(names[i]), r.components.at(i).CL);
  if (c.RotationDominated()) row.Set(kRevolutions, c.RevolutionRate() * r.time / (2.0 * kPi));
  for (const RotorBlades& rotor : rotors) {
    std::vector<Coefficients> blades;
    for (int b : rotor.blades) blades.push_back(r.components.at(b));
    const RotorCoefficients k = RotorLoads(blades, ref, rotor.geometry);
    row.Set(RotorColumn(kRotorCT, rotor.name), k.CT);
    row.Set(RotorColumn(kRotorCQ, rotor.name), k.CQ);
    row.Set(RotorColumn(kRotorCP, rotor.name), k.CP);
    row.Set(RotorColumn(kRotorFM, rotor.name), k.FM);
    for (int b : rotor.blades)
      row.Set(RotorColumn(kRotorCT, names[b]), RotorLoads({r.components.at(b)}, ref, rotor.geometry).CT);
  }
  row.Write(out);
}

std::vector<std::pair<std::string, double>> Final3D(const StepResult& r,
                                                    const std::vector<std::string>& names) {
  const Coefficients& k = r.total;
  using namespace columns;
  std::vector<std::pair<std::string, double>> f = {
      {kCLWind.name, k.CL},           {kCDWind.name, k.CD},
      {kCDiTrefftz.name, r.trefftz.CDi}, {kCLTrefftz.name, r.trefftz.CL}, {kCYWind.name, k.CY},
      {kCXBody.name, k.force_body.x()}, {kCYBody.name, k.force_body.y()}, {kCZBody.name, k.force_body.z()},
      {kClRoll.name, k.Cl},           {kCmPitch.name, k.Cm},        {kCnYaw.name, k.Cn},
      {kAlpha.name, k.alpha * kRadToDeg}, {kBeta.name, k.beta * kRadToDeg}};
  for (size_t i = 0; i < r.components.size() && i < names.size(); ++i) {
    f.push_back({ComponentCLColumn(names[i]), r.components[i].CL});
  }
  return f;
}

// spanwise.csv: per station asked for, every wing whose strips reach it, a row per strip and side.
void WriteSpanwise(std::ostream& out, const Case& c, const Simulation& sim,
                   const std::vector<std::string>& names, const StepResult& last) {
  using namespace columns;
  CsvRow row(kSpanwiseColumns);
  WriteTableHead(out, row,
                 "spanwise Cp of case '" + c.name +
                     "' at the last step: both sides of each strip at body x stations",
                 kSpanwiseColumns,
                 {"each side linear in x/c between the panel centres that bracket the station; on "
                  "a thin sheet its two sides (upper: the side its normal points to)"});
  for (double station : c.outputs.spanwise_stations) {
    for (const SpanwiseCut& cut : sim.Spanwise(station)) {
      for (const SpanwisePoint& p : cut.points) {
        for (const bool upper : {true, false}) {
          row.Set(kStep, last.step);
          row.Set(kTime, last.time);
          row.SetText(kComponent, names[cut.component]);
          row.Set(kXStation, station);
          row.Set(kSpanStation, p.y);
          row.Set(kEtaLocal, p.eta);
          row.Set(kSemispan, p.y >= 0.0 ? cut.semispan_right : cut.semispan_left);
          row.Set(kStationXOverC, p.x_over_c);
          row.SetText(kSurface, upper ? "upper" : "lower");
          row.Set(kCp, upper ? p.cp_upper : p.cp_lower);
          row.Write(out);
        }
      }
    }
  }
}

// One row of chordwise.csv; 2-D runs write their airfoil's surface Cp with the same columns.
void WriteChordwiseRow(std::ostream& out, CsvRow& row, int step, double time,
                       const std::string& component, double station, double strip_station,
                       const char* surface, double x_over_c, double cp) {
  using namespace columns;
  row.Set(kStep, step);
  row.Set(kTime, time);
  row.SetText(kComponent, component);
  row.Set(kStation, station);
  row.Set(kStripStation, strip_station);
  row.SetText(kSurface, surface);
  row.Set(kXOverC, x_over_c);
  row.Set(kCp, cp);
  row.Write(out);
}

// A resumed run restores `sim` from the checkpoint's state (of type State; `wrong_kind` says
// what the other kind is); a fresh one creates the folder, drops a stale checkpoint, writes the
// resolved case and the "running" summary.
template <typename State, typename Sim>
void BeginRun(const RunCheckpoint* resume, const OutputFolder& folder, const std::string& out_dir,
              const std::string& case_text, const char* wrong_kind, Sim* sim, RunSummary* s) {
  if (!resume) {
    CreateFolder(out_dir);
    folder.RemoveCheckpoint();
    folder.WriteCase(case_text);
    StartSummary(folder, *s);
    return;
  }
  const State* state = std::get_if<State>(&resume->state);
  if (!state) throw CheckpointError(folder.CheckpointPath() + ": " + wrong_kind);
  try {
    sim->Restore(*state);
  } catch (const std::invalid_argument& e) {
    throw CheckpointError(folder.CheckpointPath() + ": does not fit the case: " + e.what());
  }
  s->resumed_from_step = resume->steps;
  s->files.push_back(output_files::kCase);  // written by the run that started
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
  s.motion_period = c.MotionPeriod();
  s.reference = so.reference;
  s.transpiration = c.transpiration_patches;
  s.net_transpiration_flow = c.NetTranspirationFlow();
  s.transpiration_closes = c.TranspirationCloses();
  const std::vector<std::string> names = c.ComponentNames();

  Case resolved = c;
  resolved.reference.area = so.reference.area;
  resolved.reference.chord = so.reference.chord;
  resolved.reference.span = so.reference.span;
  resolved.reference.speed = so.reference.speed;
  resolved.simulation.time_step = so.time_step;
  resolved.simulation.core_radius = so.wake.core_radius;
  const std::string case_text = ResolvedCaseText(resolved);

  const RunCheckpoint* resume = opt.resume;
  const OutputFolder folder(opt.out_dir, &s.files);
  BeginRun<SimulationState>(resume, folder, opt.out_dir, case_text, "a 2-D state, for a 3-D case",
                            sim.get(), &s);
  CsvRow history_row = HistoryRow3D(c);
  const std::vector<RotorBlades> rotors = Rotors(c);
  const std::vector<double> blade_radius = BladeRadii(c, rotors);
  CsvRow section_row(kSectionColumns,
                     blade_radius.empty() ? std::vector<std::string>{}
                                          : std::vector<std::string>{columns::kROverR.name});
  const int every = c.outputs.sections_every;
  std::unique_ptr<StreamedFile> history = folder.Stream(output_files::kHistory, resume);
  std::unique_ptr<StreamedFile> sections_history;
  if (every > 0) sections_history = folder.Stream(output_files::kSectionsHistory, resume);
  if (!resume) {
    WriteHistoryHeader3D(history->buffer(), history_row, c, so);
    history->Flush();
    if (sections_history) {
      WriteSectionHeader(sections_history->buffer(), section_row, c);
      sections_history->Flush();
    }
  }
  std::vector<const StreamedFile*> streams = {history.get()};
  if (sections_history) streams.push_back(sections_history.get());
  // Probes: sampled by an observer, while the step's solution and its wake are of one instant.
  std::unique_ptr<FieldProbes> probes;
  std::unique_ptr<StreamedFile> probe_file;
  CsvRow probe_row(kProbeColumns);
  ProbeObserver probe_observer(sim.get());
  if (!c.outputs.probes.empty()) {
    probes = std::make_unique<FieldProbes>(ProbeOptions{c.outputs.probes, c.outputs.probes_body_frame});
    probe_file = folder.Stream(output_files::kProbes, resume);
    if (!resume) {
      WriteTableHead(probe_file->buffer(), probe_row,
                     "probes of case '" + c.name + "' every step, " +
                         (c.outputs.probes_body_frame ? "fixed in the body" : "fixed in the inertial frame"),
                     kProbeColumns, {"V_ref " + FormatCsvNumber(so.reference.speed) + " m/s"});
      probe_file->Flush();
    } else {
      probes->SetHistory(ReadProbeHistory((fs::path(opt.out_dir) / output_files::kProbes).string(),
                                          c.outputs.probes.size()),
                         sim->step());
    }
    streams.push_back(probe_file.get());
    probe_observer.probes = probes.get();
    probe_observer.dt = so.time_step;
    sim->AddObserver(&probe_observer);
  }
  std::vector<FieldGrid> grids;
  std::vector<FieldFile> field_files;
  if (!c.outputs.fields.empty()) {
    for (const FieldSpec& spec : c.outputs.fields) {
      grids.push_back(MakeFieldGrid(spec));
      // The vorticity's central differences over half the grid's spacing.
      probe_observer.fields.emplace_back(
          ProbeOptions{grids.back().points, spec.body_frame, 0.5 * grids.back().SmallestSpacing()});
    }
    probe_observer.fields_every = c.outputs.fields_every;
    probe_observer.steps = so.steps;
    probe_observer.dt = so.time_step;
    if (resume) {  // the collection's entries up to the checkpoint's step
      // and the fields' potential history, where the checkpoint has one for each of them
      if (resume->potential_histories.size() == probe_observer.fields.size()) {
        for (size_t k = 0; k < probe_observer.fields.size(); ++k) {
          const RunCheckpoint::PotentialHistory& h = resume->potential_histories[k];
          bool fits = true;
          for (const std::vector<double>& phi : h.newest_first)
            fits = fits && phi.size() == grids[k].points.size();
          if (fits)
            probe_observer.fields[k].SetHistory({h.newest_first.begin(), h.newest_first.end()},
                                                h.step);
        }
      }
      for (const FieldFile& f :
           ReadFieldCollection((fs::path(opt.out_dir) / "vtk" / "run_fields.pvd").string())) {
        if (FieldFileStep(f.file) <= sim->step()) field_files.push_back(f);
      }
    }
    if (!probes) sim->AddObserver(&probe_observer);
  }
  Checkpoints checkpoints(folder, c.simulation.checkpoint_every, so.steps, false, case_text);
  for (SimulationObserver* o : opt.observers) sim->AddObserver(o);

  // Simulation::Run's loop, from the step the simulation is at (0, or the checkpoint's).
  StepResult last;
  bool any_step = false;
  const Clock::time_point stepping = Clock::now();
  SimulationSummary ss;
  ss.panels = c.mesh.PanelCount();
  ss.steps = sim->step();
  if (resume) ss.max_linear_residual = resume->max_linear_residual;
  for (int i = sim->step(); i < so.steps; ++i) {
    StepResult r = sim->Step();
    ss.max_linear_residual = std::max(ss.max_linear_residual, r.linear_residual);
    if (!r.ok) {
      ss.termination = Termination::kNonPhysical;
      ss.message = r.message;
      ss.last = r;
      break;
    }
    ss.steps = r.step;
    WriteHistoryRow3D(history->buffer(), history_row, c, so.reference, names, rotors, r);
    history->Flush();
    if (probes) {
      WriteProbeRows(probe_file->buffer(), probe_row, r.step, r.time, probe_observer.samples);
      probe_file->Flush();
    }
    if (!probe_observer.field_samples.empty()) {
      WriteFields(opt.out_dir, c, grids, sim->motion_state(), r.step, r.time,
                  probe_observer.field_samples, &field_files);
    }
    if (every > 0 && r.step % every == 0) {
      WriteSectionRows(sections_history->buffer(), section_row, r.step, r.time, sim->SectionLoads(),
                       names, blade_radius);
      sections_history->Flush();
    }
    if (checkpoints.Due(r.step)) {
      std::vector<RunCheckpoint::PotentialHistory> potentials;
      for (const FieldProbes& f : probe_observer.fields)
        potentials.push_back({f.history_step(), {f.history().begin(), f.history().end()}});
      checkpoints.Write(r.step, ss.max_linear_residual, streams, [&] { return sim->State(); },
                        std::move(potentials));
    }
    if (opt.on_progress) opt.on_progress({r.step, so.steps, r.wake_panels, Since(stepping)});
    last = std::move(r);
    any_step = true;
  }
  if (ss.termination == Termination::kCompleted) ss.last = last;
  ss.wake_panels = sim->wake().PanelCount();
  ss.wall_time = Since(stepping);
  for (SimulationObserver* o : opt.observers) o->OnFinish(ss);
  folder.Close(history.get());
  if (sections_history) folder.Close(sections_history.get());
  if (probe_file) folder.Close(probe_file.get());
  if (!field_files.empty()) s.files.push_back("vtk/run_fields.pvd");
  s.checkpoints = checkpoints.written();
  s.checkpoint_time = checkpoints.seconds();

  s.termination = ss.termination == Termination::kCompleted ? RunTermination::kCompleted
                                                            : RunTermination::kNonPhysical;
  s.message = ss.message;
  s.steps = ss.steps;
  s.wake_elements = ss.wake_panels;
  s.max_linear_residual = ss.max_linear_residual;
  if (any_step) s.final_coefficients = Final3D(last, names);

  if (s.termination == RunTermination::kCompleted && any_step) {
    if (c.outputs.sections) {
      auto f = folder.Open(output_files::kSections);
      WriteSectionHeader(f->stream(), section_row, c);
      WriteSectionRows(f->stream(), section_row, last.step, last.time, sim->SectionLoads(), names,
                       blade_radius);
      folder.Commit(f.get());
    }
    if (!c.outputs.chordwise_stations.empty()) {
      auto f = folder.Open(output_files::kChordwise);
      std::ostream& out = f->stream();
      CsvRow row(kChordwiseColumns);
      WriteTableHead(out, row,
                     "chordwise Cp of case '" + c.name +
                         "' at the last step, on the strip nearest each station asked for",
                     kChordwiseColumns);
      for (double station : c.outputs.chordwise_stations) {
        for (const ChordwiseCut& cut : sim->Chordwise({station})) {
          for (const ChordwisePoint& p : cut.points) {
            WriteChordwiseRow(out, row, last.step, last.time, names[cut.component], station,
                              cut.span_station, p.sheet ? "sheet" : p.upper ? "upper" : "lower",
                              p.x_over_c, p.cp);
          }
        }
      }
      folder.Commit(f.get());
    }
    if (!c.outputs.spanwise_stations.empty()) {
      auto f = folder.Open(output_files::kSpanwise);
      WriteSpanwise(f->stream(), c, *sim, names, last);
      folder.Commit(f.get());
    }
    if (!c.outputs.rotor_stations.empty()) {
      auto f = folder.Open(output_files::kRotorChordwise);
      WriteRotorChordwise(f->stream(), c, *sim, rotors, names, last);
      folder.Commit(f.get());
    }
    const CirculationCheck check = CheckCirculation(*sim);
    s.circulation = {true,
                     static_cast<int>(check.edges.size()),
                     check.checked,
                     check.scale,
                     check.kutta_error,
                     check.kelvin_error,
                     check.closed_error};
  }
  s.wall_time = Since(start);
  FinishSummary(folder, &s, last.time, any_step);
  checkpoints.Remove();
  return s;
}

// --- 2-D ------------------------------------------------------------------------------------

void WriteHistoryHeader2D(std::ostream& out, const CsvRow& row, const Case& c, double dt) {
  const two_d::Simulation2DOptions& so = c.simulation_2d;
  WriteTableHead(
      out, row, "history of case '" + c.name + "' (2-D), one row per completed time step",
      kHistory2DColumns,
      {"reference: chord c = " + F(so.chord) + " m, speed V = " + F(c.motion_2d.speed) +
           " m/s, moment point x = " + F(so.moment_reference_x) + " c on the chord line; time step " +
           F(dt) + " s",
       "axes: body x aft along the chord, z up; the airfoil flies along -X; coefficients on "
       "q = rho V^2 / 2 and c, per unit span"});
}

void WriteHistoryRow2D(std::ostream& out, CsvRow& row, double speed, double chord,
                       const two_d::Step2DResult& r) {
  using namespace columns;
  row.Set(kStep, r.step);
  row.Set(kTime, r.time);
  row.Set(kVtOverC2D, speed * r.time / chord);
  row.Set(kAlpha2D, r.alpha * kRadToDeg);
  row.Set(kHeave, r.heave);
  row.Set(kCL, r.cl);
  row.Set(kCD, r.cd);
  row.Set(kCm, r.cm);
  row.Set(kBoundCirculation, r.bound_circulation);
  row.Set(kWakeCirculation, r.wake_circulation);
  row.Write(out);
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
  s.motion_period = c.MotionPeriod();
  s.reference.chord = chord;
  s.reference.area = chord;  // per unit span
  s.reference.speed = speed;
  s.reference.point_body = Vec3(c.reference.point_x * chord, 0.0, 0.0);

  Case resolved = c;
  resolved.simulation.time_step = dt;
  resolved.simulation.core_radius = sim->core_radius();
  const std::string case_text = ResolvedCaseText(resolved);

  const RunCheckpoint* resume = opt.resume;
  const OutputFolder folder(opt.out_dir, &s.files);
  BeginRun<two_d::Simulation2DState>(resume, folder, opt.out_dir, case_text,
                                     "a 3-D state, for a 2-D case", sim.get(), &s);
  if (resume) s.steps = resume->steps;
  std::unique_ptr<StreamedFile> history = folder.Stream(output_files::kHistory, resume);
  CsvRow history_row(kHistory2DColumns);
  if (!resume) {
    WriteHistoryHeader2D(history->buffer(), history_row, c, dt);
    history->Flush();
  }
  Checkpoints checkpoints(folder, c.simulation.checkpoint_every, s.steps_requested, true, case_text);

  two_d::Step2DResult last;
  bool any_step = false;
  const Clock::time_point stepping = Clock::now();
  for (int i = sim->step_count(); i < s.steps_requested; ++i) {
    two_d::Step2DResult r = sim->Step();
    if (sim->Summary().termination == two_d::Simulation2DSummary::Termination::kNumericalFailure) {
      s.termination = RunTermination::kNonPhysical;
      s.message = sim->Summary().message;
      break;
    }
    WriteHistoryRow2D(history->buffer(), history_row, speed, chord, r);
    history->Flush();
    last = std::move(r);
    any_step = true;
    s.steps = last.step;
    if (checkpoints.Due(last.step)) {
      checkpoints.Write(last.step, sim->Summary().max_relative_residual, {history.get()},
                        [&] { return sim->Checkpoint(); });
    }
    if (opt.on_progress) {
      opt.on_progress({last.step, s.steps_requested, static_cast<int>(sim->WakeVortices().size()),
                       Since(stepping)});
    }
  }
  folder.Close(history.get());
  s.checkpoints = checkpoints.written();
  s.checkpoint_time = checkpoints.seconds();
  if (any_step && s.termination == RunTermination::kCompleted) {
    // The last step's surface Cp (the 2-D counterpart of chordwise.csv) and wake vortices.
    auto f = folder.Open(output_files::kChordwise);
    std::ostream& cp = f->stream();
    CsvRow cp_row(kChordwiseColumns);
    WriteTableHead(cp, cp_row,
                   "surface Cp of 2-D case '" + c.name +
                       "' at the last step: component airfoil, station 0; x_over_c along the "
                       "chord; Cp on V",
                   kChordwiseColumns);
    const std::vector<Vec2>& centres = sim->PanelCentres();
    const size_t n = centres.size();
    for (size_t i = 0; i < n; ++i) {
      // Panels run in Selig order, upper TE -> LE -> lower TE.
      WriteChordwiseRow(cp, cp_row, last.step, last.time, "airfoil", 0.0, 0.0, i < n / 2 ? "upper" : "lower",
                        centres[i].x() / chord, last.cp[i]);
    }
    folder.Commit(f.get());
    auto w = folder.Open(output_files::kWakeVortices);
    std::ostream& wv = w->stream();
    CsvRow wake_row(kWakeVortexColumns);
    WriteTableHead(wv, wake_row,
                   "wake vortices of 2-D case '" + c.name +
                       "' at the last step, inertial axes, in shedding order (oldest first)",
                   kWakeVortexColumns);
    const std::vector<Vec2>& xv = sim->WakeVortices();
    const std::vector<double>& gv = sim->WakeCirculations();
    for (size_t i = 0; i < xv.size(); ++i) {
      wake_row.Set(columns::kWakeX, xv[i].x());
      wake_row.Set(columns::kWakeZ, xv[i].y());
      wake_row.Set(columns::kWakeVortexCirculation, i < gv.size() ? gv[i] : 0.0);
      wake_row.Write(wv);
    }
    folder.Commit(w.get());
    const CirculationCheck2D check = CheckCirculation2D(*sim);
    const bool checked = check.crossing >= 0;
    s.circulation = {true,
                     1,
                     checked ? 1 : 0,
                     std::abs(check.bound),
                     check.kutta_error,
                     check.kelvin_error,
                     check.closed_error};
  }
  const two_d::Simulation2DSummary& ss = sim->Summary();
  s.wake_elements = static_cast<int>(sim->WakeVortices().size());
  s.max_linear_residual = ss.max_relative_residual;
  if (any_step) {
    using namespace columns;
    s.final_coefficients = {{kCL.name, last.cl},
                            {kCD.name, last.cd},
                            {kCm.name, last.cm},
                            {kAlpha2D.name, last.alpha * kRadToDeg},
                            {kBoundCirculation.name, last.bound_circulation},
                            {kWakeCirculation.name, last.wake_circulation}};
  }
  s.wall_time = Since(start);
  FinishSummary(folder, &s, last.time, any_step);
  checkpoints.Remove();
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
  CheckResources(c, EstimateResources(c), options.limits);
  return c.mode == CaseMode::k3D ? Run3D(c, options) : Run2D(c, options);
}

}  // namespace upanel
