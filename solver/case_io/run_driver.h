// RunCase: runs a loaded Case and writes its outputs into a folder. Library code: it prints
// nothing and never exits; progress goes to a callback (the CLI draws its progress line from it)
// and the outcome comes back as a RunSummary.
//
// Order, so that a case that cannot run leaves the output folder untouched:
//   0. Estimate memory and time (EstimateResources) and refuse what exceeds RunOptions::limits.
//   1. Build the solver (Simulation or two_d::Simulation2D); it resolves every derived default.
//      A case the solver rejects throws CaseError, and nothing has been written.
//   2. Create the folder (and its parents) if missing; write case.yaml, the fully resolved case
//      (derived reference values, time step and core radius read back from the solver), so that
//      `upanel run DIR/case.yaml` repeats the run exactly; then summary.json with
//      "termination": "running", which stays until step 6 replaces it.
//   3. Step; after every completed step its row goes to history.csv, section loads to
//      sections_history.csv every outputs.sections_every steps (both under their real names,
//      growing row by row and flushed after each step: StreamedFile), on_progress is called, and
//      every simulation.checkpoint_every steps (but not after the last) DIR/checkpoint is
//      written (RunCheckpoint). A non-physical state ends the run early: the rows so far stay
//      valid, and so they do when the process is killed.
//   4. On completion only: sections.csv, chordwise.csv and rotor_chordwise.csv of the last step,
//      when asked for.
//   5. On completion only: CheckCirculation (CheckCirculation2D) on the last step's solution.
//   6. summary.json: how the run ended and why, sizes, times, final coefficients, residuals, the
//      circulation check and the checkpoints written; then DIR/checkpoint is removed (an ended
//      run has nothing to continue).
// A resumed run (RunOptions::resume) skips step 2, cuts history.csv and sections_history.csv back
// to the checkpoint and goes on from step 3 at the checkpoint's step: its tables end up byte for
// byte as those of a run that was never stopped, with the same threads.
// Every file but the two growing tables is written as DIR/.NAME.tmp and renamed when complete
// (AtomicFile). I/O failures throw std::runtime_error; the temporary files are then removed. A
// checkpoint that does not fit the case throws CheckpointError before anything is changed.
//
// Files: the names and every table's columns (name, unit, meaning) are the output schema,
// output_schema.h; each table starts with '#' comment lines (the run, its reference values and
// axes, then one line per column from the schema) and its header row. Numbers in the tables have
// ten significant digits (%.10g); summary.json has full precision (json_text.h).
//   history.csv        one row per completed step: kHistory3DColumns, then CL_wind[NAME] per
//                      component and revolutions when the motion has a rotation or coning law;
//                      2-D runs kHistory2DColumns
//   sections.csv, sections_history.csv   kSectionColumns, then r_over_R in a case with a rotor
//   chordwise.csv      kChordwiseColumns (2-D: the airfoil's surface Cp)
//   spanwise.csv       kSpanwiseColumns: outputs.spanwise_stations, both sides of every wing's
//                      strips at body x stations (CutAcrossSpan, solver/loads/spanwise_cut.h)
//   rotor_chordwise.csv  kRotorChordwiseColumns: outputs.rotor_stations, every blade, Cp on the
//                      local section speed (BladeChordwise, solver/loads/blade_chordwise.h)
//   wake_vortices.csv  kWakeVortexColumns (2-D)
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "solver/case_io/case_file.h"
#include "solver/case_io/resource_estimate.h"
#include "solver/checkpoint/run_checkpoint.h"
#include "solver/simulation/snapshot.h"

namespace upanel {

struct RunProgress {
  int step = 0;            // steps completed
  int steps = 0;           // steps asked for
  int wake_elements = 0;   // wake panels (3-D) or wake vortices (2-D)
  double elapsed_s = 0.0;  // wall time since the first step began
};

struct RunOptions {
  std::string out_dir;
  // Called after every completed step; may be empty.
  std::function<void(const RunProgress&)> on_progress;
  // 3-D runs: subscribed to the Simulation (each gets every step's snapshot); not owned. A
  // resumed run's observers see the steps after the checkpoint only.
  std::vector<SimulationObserver*> observers;
  // Not null: continue the run in out_dir from this checkpoint (PrepareResume, resume_point.h,
  // reads and checks it; the case must be out_dir/case.yaml's) instead of starting it: case.yaml
  // and summary.json's "running" are kept, history.csv (and sections_history.csv) are cut back
  // to the checkpoint's step and grow from there. Not owned.
  const RunCheckpoint* resume = nullptr;
  // Checked before the solver is built (EstimateResources, resource_estimate.h): a case whose
  // estimate exceeds the memory limit, or the run-time bound unless it is 0 (`--force`), throws
  // CaseError and nothing is written.
  ResourceLimits limits;
};

enum class RunTermination { kCompleted, kNonPhysical };

// The circulation check of the last step (solver/simulation/circulation_check.h): the Kutta
// condition and Kelvin's theorem measured on the computed velocity field by loop integrals, apart
// from the wake's bookkeeping (which satisfies Kelvin by construction, so it checks nothing).
struct RunCirculationCheck {
  bool done = false;       // false: the run did not complete, so nothing was checked
  int edges = 0;           // shedding edges (2-D: the trailing edge)
  int edges_checked = 0;   // those whose wake reaches far enough behind the edge for the loops
  double scale = 0.0;      // the largest |mu_upper - mu_lower| of the checked edges [m^2/s]
  // Relative to scale, the largest over the checked edges of
  double kutta_error = 0.0;   //   the field's bound circulation against mu_upper - mu_lower
  double kelvin_error = 0.0;  //   bound + shed circulation, in the field
  double closed_error = 0.0;  //   the circulation around the body and its whole wake
};

struct RunSummary {
  RunTermination termination = RunTermination::kCompleted;
  std::string message;                 // why the run stopped early
  std::string case_name;
  CaseMode mode = CaseMode::k3D;
  int steps_requested = 0;
  int steps = 0;                       // steps completed (rows in history.csv)
  int panels = 0;
  int wake_elements = 0;               // wake panels (3-D) or wake vortices (2-D) at the end
  double time_step = 0.0;              // [s], resolved
  double motion_period = 0.0;          // [s], Case::MotionPeriod (0: none)
  double wall_time = 0.0;              // [s], building the solver and stepping (this process)
  int resumed_from_step = -1;          // the checkpoint's step of a resumed run, else -1
  int checkpoints = 0;                 // checkpoints written (simulation.checkpoint_every)
  double checkpoint_time = 0.0;        // [s] spent writing them
  ReferenceValues reference;           // resolved; 2-D: chord and speed, point on the chord
  double max_linear_residual = 0.0;
  RunCirculationCheck circulation;
  // The last completed step's coefficients, named as in history.csv; empty if none completed.
  std::vector<std::pair<std::string, double>> final_coefficients;
  std::vector<std::string> files;      // written into out_dir, in order
  // The case's transpiration patches and their mass-flow balance (Case::NetTranspirationFlow);
  // empty without patches.
  std::vector<TranspirationPatch> transpiration;
  double net_transpiration_flow = 0.0;  // [m^3/s]
  bool transpiration_closes = true;

  // One line: "completed 120 steps ..." or "stopped at step 41: <message>".
  std::string BriefReport() const;
};

RunSummary RunCase(const Case& c, const RunOptions& options);

}  // namespace upanel
