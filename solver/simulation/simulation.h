// Simulation: the time-stepping panel method of Katz & Maskew (1988) for one body and its wakes.
// Options in (SimulationOptions), one StepResult per step out, a SimulationSummary at the end.
// Called by the case runner (tools/cli) and by tests; it never prints or exits.
//
// What one Step() does, in this order (t_n = n dt, the body at rest before t = 0):
//   1. Motion: G1(t_n), G2(t_n) -> body placement, v0_body, omega_body (Eqs. 1, 2, 9, 17).
//   2. Shed: every shedding line gets a new wake node row at its current (inertial) position;
//      the newest panel row spans from there to the row convected last step (one step's travel).
//   3. Right-hand side: sigma = n.v_onset - v_N (Eq. 14 with transpiration, Eq. 11b) and the
//      frozen wake's doublet potential at every collocation point (Eq. 16); on the Neumann rows
//      of thin sheets (body_system.h) the onset's and the frozen wake's normal velocity at the
//      sheet's tangency points (SheetLattice) instead. The newest row's
//      doublet varies linearly from mu_upper - mu_lower at the edge (unknown) to last step's value
//      at its far end (known), as in the 2-D mode: the vorticity shed during the step is spread
//      over the stretch the edge travelled, not lumped. Away from the row it is integrated by
//      Gauss-Legendre on its parts [0, f] (2 to 16 points, to 1e-7); near it as sub-rows of
//      constant strength, vortices at the midpoints of equal sub-intervals, as many as the row
//      is long in trailing-edge panel lengths (4 to 32; WakeOptions::newest_row_*). Lumping it in one vortex halfway (the constant
//      row used before) made the unsteady lift first order in dt: AR 20 heave at k 0.3, 40 steps
//      per cycle, midspan |cl| 2.6 % above its dt -> 0 value; now 0.25 %.
//   4. Solve: the factored body matrix with the newest row as a low-rank Kutta update
//      (see BodySystem); the newest row's doublet = mu_upper - mu_lower, then frozen: the wake is
//      closed doublet rings, so Kelvin holds by construction (CheckCirculation checks the field).
//      On an open base's rim (SheddingLine::open_base) the doublet is mu_upper plus a known
//      constant, the onset's cross-flow potential at the edge, taken to the right-hand side
//      (ApplyKuttaOffsets); the base's panels then carry no source (Sources).
//      The newest row's far end then moves to `wake.newest_row_fraction` of its length (0.5:
//      the shed vorticity of the step sits at the middle of the stretch it was shed over).
//   5. Loads: surface velocity, unsteady Bernoulli (Eq. 19), Cp, forces and moments; on a sheet
//      the pressure jump dCp from the mean velocity of its sides (SurfaceLoads).
//   6. Observers get a snapshot.
//   7. Convect: every wake node moves by its local velocity times dt (Eq. 12), induced by the
//      body and the whole wake (rollup) or by the freestream only (frozen wake); nodes kept out
//      of thick bodies and off thin sheets (SurfaceProximity; a leading-edge sheet's a standoff
//      off the wing, its newest row's far end from step 2 on too); truncation.
// A mirrored body in symmetric motion (MirrorSymmetry) has its doublets, shed doublets and wake
// nodes made exactly symmetric after each solve and convection; so has a rotor of identical,
// equally spaced blades alone on a still body, cyclically (CyclicSymmetry).
// Components with their own motion (Component::frame, a rotor's hub rotation on the body's G1/G2)
// are placed, driven and loaded in their own frames: onset velocity, sources, tangency, dmu/dt at
// the panel fixed in its frame, and surface velocities are per frame; forces and moments are
// summed in body axes. When every panel is in one frame (a wing; a rotor alone) the body matrix
// is factored once, in that frame. When panels of several frames move relative to each other (a
// rotor beside a fuselage) each frame's block is built and factored once in its own frame and
// only the coupling blocks between frames are rebuilt at each time level; the solve is GMRES
// preconditioned by the frames' own solves (BodySystem's grouped form). The Kutta update, the
// wake and the loads are unchanged by it.
// A non-physical state (NaN, a wake node moving more than a reference chord in a step) ends the
// run: Step() returns ok = false with a message and Run() stops, leaving earlier results valid.
// What a step reads besides mesh, motion and options is one SimulationState: State() copies it,
// Restore() (or the four-argument constructor) continues from it, bit-identically.
#pragma once

#include <chrono>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "solver/geometry/mesh.h"
#include "solver/geometry/mesh_topology.h"
#include "solver/geometry/panel.h"
#include "solver/geometry/sheet_lattice.h"
#include "solver/influence/influence_evaluator.h"
#include "solver/kinematics/motion.h"
#include "solver/linear_system/body_system.h"
#include "solver/loads/spanwise_cut.h"
#include "solver/loads/surface_loads.h"
#include "solver/loads/trefftz_drag.h"
#include "solver/simulation/simulation_state.h"
#include "solver/simulation/snapshot.h"
#include "solver/wake/vortex_cylinder.h"
#include "solver/wake/wake.h"
#include "solver/simulation/cyclic_symmetry.h"
#include "solver/simulation/mirror_symmetry.h"

namespace upanel {

class SurfaceProximity;

struct WakeOptions {
  bool rollup = true;            // false: frozen wake (nodes move with the freestream only)
  int max_rows = 0;              // keep at most this many panel rows per sheet (0: no limit)
  // Vatistas n=2 core [m]; 0 -> 0.1 x the mean chordwise panel length at the shedding edges, or
  // with a separation line (a leading-edge sheet) 0.4 x the mean shed row (edge speed x dt).
  double core_radius = 0.0;
  // The core's growth with a filament's age (VortexCore): rc^2 = core_radius^2 +
  // 4 x 1.25643 x core_growth_viscosity x age, the apparent viscosity nu_t = delta nu [m^2/s].
  // 0: every filament keeps core_radius.
  double core_growth_viscosity = 0.0;
  // Where the vorticity shed during a step is lumped once the step is solved, as a fraction of
  // the step's travel behind the edge: 0.5 at the middle of the stretch it was shed over; 1.0
  // at its far end (the plain old-edge-to-new-edge row), which is first order in dt.
  double newest_row_fraction = 0.5;
  // The newest row's linear doublet (Simulation, Step 3). Away from the row Gauss-Legendre along
  // it to 1e-7 (newest_row_gauss; false: the near rule everywhere, the rule before). Near it the
  // midpoint rule on constant sub-rows, newest_row_sub_rows per trailing-edge panel length of
  // the row (4 to 32 x that many), or with newest_row_graded Gauss-Legendre on intervals graded
  // towards the point, to 1e-7: converged, but not yet the default (below).
  bool newest_row_gauss = true;
  double newest_row_sub_rows = 1.0;
  bool newest_row_graded = false;
  // Rotors (components on a rotating ComponentFrame): the wake beyond the modelled rows is closed
  // by a semi-infinite vortex cylinder (VortexCylinder) that starts just below the oldest rows
  // (their mean depth plus its edge core, a tenth of its radius), at the radius of their
  // outermost nodes (the contracted tip vortex), with the
  // strength momentum theory gives the rotor's present thrust: inner velocity 2 v_i,
  // v_i = sqrt(T / (2 rho A)), A the disk. Its velocity is added to the convection of the wake's
  // nodes (the paper's prescribed far-wake downwash on the wake): it carries the starting vortex
  // out of the rotor plane before the next blade arrives, and lets a truncated wake descend as a
  // long one. Once max_revolutions has truncated the wake, the cylinder (its strength relaxed
  // over a revolution of steps) is also the body's onset (sources, tangency, surface velocity; not its time
  // derivative), so the blades feel the inflow of the dropped rows. kAuto: for
  // each rotor whose hub sees an onset (flight, wind) below 5 % of its tip speed (hover); an
  // axial cylinder is not a forward-flight wake.
  enum class FarWake { kAuto, kOff };
  FarWake far_wake = FarWake::kAuto;
  // Rotors: keep at most this many revolutions of each rotor's wake rows (0: no limit); the
  // far-wake cylinder stands for the rest.
  double max_revolutions = 0.0;
  // Near-surface treatment of a free wake (SurfaceProximity), for the nodes of rows 2 and older: a
  // node closer than standoff x sqrt(panel area) to the body takes its velocity that far off the
  // surface, and a node convected into a thick body or that close to it is put back there. 0: off.
  double surface_standoff = 0.5;
  // The standoff on the panels of a thin wing that sheds from a separation line (a delta's
  // leading edges), in the same units, used while surface_standoff is not 0. Its own setting
  // because the leading-edge vortex lies close over its own sheet at low incidence, where the
  // standoff moves it. On the AR 1 delta at 5 deg (three meshes, 6 x 8 / 8 x 10 / 12 x 15 a side
  // at V dt / c 1/15, 1/20, 1/30) CL is 0.1355 / 0.1381 / 0.1389 with 0.25, Polhamus' theory
  // 0.1395 and the experiment 0.126, but 0.1436 / 0.1479 / 0.1447 with 0.5; 0.1 stops on the
  // coarsest and finest (a node flung off at steps 6 and 16); at 20 deg 0.25 and 0.5 agree within
  // 0.6 % on each. Not 0.25 by default: on 12 x 10 a side at 1/40 (gallery 16's finer run) 0.25
  // and 0.3 make CL at 20 deg limit-cycle over three steps (0.69-0.77, 0.65-0.81), 0.35 leaves
  // a 0.5 % ripple and 0.5 is steady (0.742), while at 5 deg that mesh gives 0.1369 with 0.25 and
  // 0.1449 with 0.35. So 0.5, as elsewhere, until the near-sheet treatment is mended.
  double separation_standoff = 0.5;
  // How a thick (Dirichlet) surface feels the frozen rows of the wake: by the rows' doublet
  // potential (the paper's method), or by their cored velocity as part of its onset (in its
  // sources, its surface velocity, and in Bernoulli the rate -v_onset . v of that field frozen
  // in the air). Off the sheet both are the same flow (Green's identity on the surface). Why
  // the velocity: a blade that runs through a sheet (a rotor's next blade through its
  // predecessor's, an advancing blade through its own in forward flight; rows longer than the
  // chord, so no node need be inside it) puts the potential's jump, the sheet's whole strength,
  // between neighbouring collocation points, and the Kutta condition made spikes of shed
  // circulation of it, then a non-physical stop; a cored sheet's velocity is continuous
  // through the blade. Why not every row so: where the two parts meet, the row they split at
  // is a vortex of the whole shed strength, felt half by potential and half through the
  // sources, and near the surface that costs the sources' discretisation error (an AR 6 wing
  // split at its own row 3, 0.75 chord behind it: CL -2.0, -1.7, -1.3 % on 10, 20, 40
  // chordwise panels; split at 6, 12, 24 rows -0.66, -0.20, -0.05 %).
  // potential_rows: another surface's wake is felt by potential in its newest n rows, by
  // velocity beyond (0: all by potential). own_potential_chords: a surface's own wake by
  // potential while it is younger than this many reference chords of travel at the reference
  // speed, by velocity when older (0: all by potential). "Surface": a component closed on its
  // own, or an assembly joined at its junctions. Lines whose wake edge follows a body path (a
  // root on a fuselage) or leaves an open base stay potential for every surface (their sheet's
  // edge is on the body). Thin sheets (Neumann rows) feel every frozen row by velocity anyway.
  // Free wakes only: a frozen wake (rollup: false) is felt by potential, every row.
  int potential_rows = 1;
  double own_potential_chords = 10.0;
  // On a thick body that wakes' root edges run along (a fuselage with wings joined to it:
  // SheddingLine::start_path, end_path), the frozen rows' potential is the mean over n x n
  // points of each of its panels (bilinear in its corners) instead of the value at the centroid
  // (1). Why: a root edge lies on that surface, so each sheet's potential jump meets it along
  // the path line; as the starting vortex's foot passes, the centroid of each panel beside the
  // path feels the jump within a step, and the body's lift see-sawed with the period of its
  // axial panels (gallery 04, 0.3 m panels at 0.1 m a step: three steps). Measured on that
  // aircraft after 80 steps (the largest second difference of CL over V t / c 0.4-1.5 / CL):
  // centroid 0.0896 / 0.5526, 2 x 2 points 0.0381 / 0.5539, 3 x 3 0.0053 / 0.5539, 4 x 4
  // 0.0078 / 0.5539; with 28 around 0.0587 / 0.5568 and, 3 x 3, 0.0068 / 0.5576; 40 axial
  // 0.0781 / 0.5519 and 0.0056 / 0.5537. Only that body's panels with a wake node within two
  // of their diameters (the mean of the others is their centroid's value to O(h^2); with every
  // panel of the body 4 x 4 gave 0.5540): averaged on every thick panel, the wing's own sheet
  // next to its trailing edge moved its lift by -2 % (O(h): -1 % on twice the chordwise
  // panels). Cost on that aircraft, 100 steps with the tree: 11.2 s against 8.7 s at the centroid.
  int junction_potential_points = 3;
};

struct SimulationOptions {
  double time_step = 0.0;        // [s]; 0 -> a shed row as long as a mean chordwise bound panel
  int steps = 100;
  ReferenceValues reference;     // zero entries are derived from the mesh and motion
  WakeOptions wake;
  double far_field_factor = 5.0; // point singularities beyond this many panel diameters
  // The wake potential, rollup and field velocities: direct or tree, and the tree's accuracy.
  // Its far_field_factor is not used: the one above serves the body and the wake alike.
  InfluenceOptions influence;
  // A wake node moving further in a step than this many times the larger of the reference chord
  // and twice the fastest body point's travel (a rotor tip may travel a chord a step) stops the run.
  double max_node_step_chords = 1.0;
  // Compressibility of the loads. kPrandtlGlauert divides each panel's Cp by sqrt(1 - M^2), M its
  // onset speed (its frame's V0 + Omega x r, as Bernoulli's kinematic part: a blade section's
  // Omega r in hover) over speed_of_sound: the linearised subsonic correction of the local
  // pressures, as strip methods apply it to a rotor's sections. The doublet solution and the wake
  // stay incompressible. A step where some panel's M reaches 0.9, beyond which the correction
  // means nothing, stops as non-physical.
  enum class Compressibility { kNone, kPrandtlGlauert };
  Compressibility compressibility = Compressibility::kNone;
  double speed_of_sound = 340.29;  // [m/s], ISA sea level

  bool IsValid(std::string* error) const;
};

struct StepTimings {
  double rhs = 0.0, solve = 0.0, loads = 0.0, rollup = 0.0;  // [s]
};

struct StepResult {
  bool ok = true;
  std::string message;           // why the step failed, when !ok
  int step = 0;
  double time = 0.0;
  MotionState state;
  Coefficients total;
  std::vector<Coefficients> components;
  int wake_panels = 0;
  double linear_residual = 0.0;  // |A mu - b| / |b| of the full (Kutta-coupled) system
  double max_bound_circulation = 0.0;
  // Far field: the Trefftz-plane induced drag and lift of the present Kutta doublets on the
  // shedding lines, projected along the wind (trefftz_drag.h says which wake that is). Zero
  // when a component rotates relative to the body (a rotor's wake does not trail downstream).
  TrefftzLoads trefftz;
  StepTimings timings;
};

enum class Termination { kCompleted, kNonPhysical };

struct SimulationSummary {
  Termination termination = Termination::kCompleted;
  std::string message;
  int steps = 0;
  double wall_time = 0.0;        // [s]
  int panels = 0, wake_panels = 0;
  double max_linear_residual = 0.0;
  StepResult last;
  std::string BriefReport() const;
};

class Simulation {
 public:
  // Validates the options, resolves every default, builds and factors the body system.
  // Throws std::invalid_argument for invalid options or an unusable motion, MeshError (from
  // CheckMesh) for a mesh with zero-area or inverted panels, inconsistent normals or open bodies,
  // and std::invalid_argument for a body matrix whose condition estimate exceeds
  // kMaxConditionEstimate (body_system.h), naming the component or pair of components that
  // reaches it and what to change.
  Simulation(Mesh mesh, Motion motion, SimulationOptions options);
  // The same, then continues from `state` (see Restore).
  Simulation(Mesh mesh, Motion motion, SimulationOptions options, const SimulationState& state);
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  StepResult Step();
  // The steady solution for the motion state at time t (a translating body): each shedding edge
  // trails one straight panel along the local relative wind, `wake_length` long [m; 0 -> 200
  // reference spans], with mu = mu_upper - mu_lower, and Cp without a dmu/dt term. Leaves the
  // time-stepping state (step, wake, mu history) untouched; the latest-results accessors, the
  // body placement and InducedVelocity describe the steady solution until the next Step().
  StepResult SolveSteady(double t = 0.0, double wake_length = 0.0);
  // Everything a later Step() reads (see SimulationState); a copy.
  SimulationState State() const;
  // Continues from a state made by State() of a Simulation with the same mesh, motion and
  // options: the following steps are bit-identical to those of the Simulation it came from.
  // Throws std::invalid_argument when the state does not fit (time step, panel count, sheets).
  void Restore(const SimulationState& state);
  // Runs options().steps steps (or until a non-physical state); `on_step` may be null. Observers
  // get OnFinish with the summary at the end.
  SimulationSummary Run(const std::function<void(const StepResult&)>& on_step = nullptr);

  void AddObserver(SimulationObserver* observer) { observers_.push_back(observer); }

  const SimulationOptions& options() const { return options_; }  // defaults resolved
  const Mesh& mesh() const { return mesh_; }
  // The Kutta doublet of every shedding edge for the doublets mu, line by line: mu_upper -
  // mu_lower, plus on an open base's rim the region's potential (SheddingLine::open_base; the
  // offsets of the latest step). The newest wake row's, the steady trailing wake's, the Trefftz
  // trace's and the Kelvin check's (circulation_check.h).
  std::vector<std::vector<double>> KuttaDoublets(const Eigen::VectorXd& mu) const;
  const Motion& motion() const { return motion_; }
  const Wake& wake() const { return wake_; }
  // The wake the latest solution goes with (InducedVelocity's): wake() after a Step(), the
  // straight trailing wake after SolveSteady.
  const Wake& field_wake() const { return steady_ ? steady_wake_ : wake_; }
  VortexCore WakeCore() const;
  // The near-surface treatment of the wake at the body's present placement, null when off;
  // `treated` flags the nodes it applies to (rows 2 and older), in Wake::Nodes order.
  std::unique_ptr<SurfaceProximity> Proximity(std::vector<char>* treated) const;
  // Per wake node (Wake::Nodes order): the body path it follows, 2 l for shedding line l's
  // start_path and 2 l + 1 for its end_path (every row of that column, the edge row included: it
  // becomes the newest row's far end as it convects), or -1; empty when no line has a path. A
  // shedding base's column from the rim node a path ends on gets that path + 2 L (L lines):
  // Attached puts such a node on the line behind the path's end only, never on the chain (on the
  // body's side it would fold the base's sheet onto it).
  // Attached moves *x to the nearest point of that path placed with the body state `body`; past
  // the path's last node, onto the line through it along body x. False (leaving *x) for a path of
  // fewer than two nodes.
  std::vector<int> AttachedEdgeNodes() const;
  bool Attached(int path, const MotionState& body, Vec3* x) const;
  // The path (2 l, 2 l + 1 as above) whose chain ends at mesh node `node`, or -1.
  int PathEndingAt(int node) const;
  const std::vector<Panel>& panels_body() const { return panels_body_; }
  const BodySystem& system() const { return system_; }
  int step() const { return step_; }

  // Results of the latest step (or steady solution).
  const MotionState& motion_state() const { return state_; }  // the body placement they are for
  const Eigen::VectorXd& mu() const { return mu_; }
  const Eigen::VectorXd& sigma() const { return sigma_; }
  const std::vector<double>& cp() const { return cp_; }
  // Per panel, the Cp of each side of a sheet (SurfaceLoads::SheetSides; a thick panel's cp on
  // both); empty when the mesh has no sheet.
  const std::vector<double>& cp_upper() const { return cp_upper_; }
  const std::vector<double>& cp_lower() const { return cp_lower_; }
  const std::vector<Vec3>& surface_velocity_body() const { return velocity_; }
  std::vector<SectionLoad> SectionLoads() const;
  std::vector<ChordwiseCut> Chordwise(const std::vector<double>& stations) const;
  // The Cp on both sides across the span at body x `x_station` [m] (SpanwiseCut), one cut per
  // component whose strips reach it.
  std::vector<SpanwiseCut> Spanwise(double x_station) const;
  SimulationSnapshot Snapshot() const;

  // Velocity at inertial points [m/s, inertial axes]: the inertial freestream plus what the body
  // and the wake of the latest solution induce (after SolveSteady, its straight trailing wake).
  std::vector<Vec3> InducedVelocity(const std::vector<Vec3>& x_inertial) const;
  // Perturbation potential at inertial points [m^2/s]: the body's doublets and sources and the
  // whole wake's doublets of the latest solution (the far-wake cylinders carry no potential
  // here). Inside a thick body it is zero (the Dirichlet condition), so a closed body's interior
  // reads 0 to the discretisation's accuracy.
  std::vector<double> PerturbationPotential(const std::vector<Vec3>& x_inertial) const;
  // Whether each inertial point lies inside a closed (thick) body of the present placement: the
  // unit doublets of the Dirichlet panels sum to -1 inside a closed surface and 0 outside (their
  // solid angle over -4 pi); a point is inside below -1/2. Thin sheets enclose nothing.
  std::vector<bool> InsideBody(const std::vector<Vec3>& x_inertial) const;
  // Velocity at inertial points of the far-wake cylinders the body feels (WakeOptions::far_wake:
  // a hovering rotor's, once max_revolutions has dropped rows; at the relaxed strength), zero
  // where there are none [m/s, inertial]. With InducedVelocity, the whole field the blades see.
  std::vector<Vec3> FarWakeVelocity(const std::vector<Vec3>& x_inertial) const;

 private:
  void ResolveDefaults();
  // Marks the thick panels of bodies that wake root edges run along (panel_mean_potential_).
  void FindPanelMeanPotential();
  // Per panel: a candidate with a wake node within `diameters` of its diameters of its centroid.
  std::vector<char> PanelsNearTheWake(const std::vector<char>& candidates, double diameters) const;
  void CheckConditioning() const;  // throws when the body system is singular to working precision
  std::vector<Vec3> EdgeNodes(int line) const;  // inertial positions of a line's nodes now
  int NewestRowPieces() const;  // sub-rows of the linear newest row this step (see Step 3)
  // The newest row's unit influences at the collocation points (columns of the Kutta update)
  // and its previous-row part moved to the right-hand side b.
  void NewestRowColumns(const std::vector<Panel>& newest, const std::vector<Vec3>& collocation,
                        Eigen::MatrixXd* u, Eigen::VectorXd* b) const;
  // sigma of every panel for the frames' states (FrameStates).
  // `external` (may be empty): per panel, a velocity added to the onset (FarWakeOnBody).
  Eigen::VectorXd Sources(const std::vector<MotionState>& frames,
                          const std::vector<Vec3>& external = {}) const;
  // b_i += v_N - n_i . v_onset on the Neumann rows (thin sheets), for the frames' states.
  void AddSheetOnset(const std::vector<MotionState>& frames, Eigen::VectorXd* b,
                     const std::vector<Vec3>& external = {}) const;
  // WakeOptions::potential_rows: the thick panels grouped by the closed surface they bound (a
  // component alone, or an assembly), each with the first row of every line that it feels by
  // velocity (past the line's oldest row: none, all by potential). Empty when no surface feels
  // any row by velocity.
  struct VelocityRows {
    std::vector<int> panels;
    std::vector<int> first_rows;
  };
  std::vector<VelocityRows> VelocityRowGroups() const;
  // Per panel, in its frame's axes: at a thick panel's centroid, the velocity of the rows that
  // its group gives (zero on sheets); empty when there are none. Once per step, with the
  // groups the step's AddFrozenWake takes too.
  std::vector<Vec3> OldRowsOnBody(const std::vector<VelocityRows>& groups) const;
  // b -= the frozen wake's influence: its potential on Dirichlet rows (each group's rows by
  // potential only; empty groups: every row), its normal velocity on Neumann rows
  // (collocation points inertial).
  void AddFrozenWake(const std::vector<Vec3>& collocation, const std::vector<VelocityRows>& groups,
                     Eigen::VectorXd* b) const;
  // Row `row`'s influence of a unit doublet on a wake panel: its potential at the row's
  // collocation point x (Dirichlet) or its velocity along the row's normal there (Neumann).
  // x, normal and the wake panel in one frame.
  double RowInfluence(const Panel& wake_panel, int row, const Vec3& collocation,
                      const Vec3& normal) const;
  // Each row's collocation point in the frame of `panels` (panels_body_ or panels_inertial_).
  std::vector<Vec3> CollocationPoints(bool inertial) const;
  // The sheets' centroids [inertial], in neumann_ order.
  std::vector<Vec3> SheetPoints() const;
  // Per panel (filled on sheets only, empty without sheets): the mean velocity of the two sides
  // at the centroid, relative to the body [m/s, body axes], for the sheet's pressure jump, from
  // the field's velocity at SheetPoints() (InducedVelocity: inertial, with the freestream).
  std::vector<Vec3> SheetVelocities(std::span<const Vec3> field_at_sheet_points) const;
  // The mean of the two sides' perturbation potentials at each sheet centroid, in neumann_ order
  // [m^2/s]: PerturbationPotential a hair above and below the centroid (1e-6 of the panel's
  // size along its normal), averaged, which is the principal value without the kernels having
  // to decide which side a point on the panel is on.
  std::vector<double> SheetPotentials() const;
  // cp_upper_ and cp_lower_ from this solution (Compute's velocity_ and dmu_dt, and the rate of
  // SheetPotentials following the panel from sheet_phi_history_; dt 0: a steady solution).
  void ComputeSheetSides(const std::vector<Vec3>& onset, const std::vector<double>& dmu_dt,
                         double dt);
  void IntegrateLoads(StepResult* r);  // total and per-component coefficients of cp_
  // state_, the frames' states, nodes_inertial_, panels_inertial_; with relative motion also the
  // placement in the body frame and the body system rebuilt for it.
  void PlaceBody(const MotionState& state);
  // Frame 0 is the body; every distinct moving ComponentFrame of the mesh one more. Fills
  // panel_frame_, node_frame_, component_frame_ and relative_motion_. Throws std::invalid_argument
  // for an invalid frame or a node shared by components that move differently.
  void AssignFrames();
  std::vector<MotionState> FrameStates(const MotionState& body) const;
  const MotionState& PanelState(int panel) const { return frame_states_[panel_frame_[panel]]; }
  std::vector<Vec3> OnsetAtCentroids() const;  // per panel, in its frame's axes (state_'s time)
  // Per panel, the outward normal velocity the loads see: the transpiration, and on an open
  // base's panels the onset's normal part (the flow passes through them).
  std::vector<double> NormalVelocities(const std::vector<Vec3>& onset) const;
  // Sets kutta_offset_ for the frames' states and takes U c off the right-hand side.
  void ApplyKuttaOffsets(const std::vector<MotionState>& frames, const Eigen::MatrixXd& u,
                         Eigen::VectorXd* b);
  std::vector<MotionState> ComponentStates() const;  // per component, its frame's state now
  std::vector<int> EdgesPerLine() const;
  // A set of components turning on one ComponentFrame (a rotor): what the far-wake closure and
  // the truncation by revolutions need.
  struct RotatingGroup {
    int frame = 0;
    std::vector<int> components, lines;
    double radius = 0.0;  // largest distance of its nodes from the axis [m]
    bool far_wake = false;
  };
  void FindRotatingGroups();
  // The far-wake cylinder's strength for a rotating group's thrust in step r (momentum theory),
  // and the cylinder of that strength under the group's oldest wake rows now (inertial).
  double FarWakeGamma(const RotatingGroup& group, const StepResult& r) const;
  VortexCylinder FarWakeCylinder(const RotatingGroup& group, double gamma) const;
  // Per panel, in its frame's axes: the far-wake cylinders' velocity (strengths of the latest
  // step) at its centroid, or at its collocation point; empty when no cylinder acts.
  std::vector<Vec3> FarWakeOnBody(bool at_collocation) const;
  std::vector<VortexCylinder> FeltFarWakes() const;  // the cylinders FarWakeOnBody sums
  // SimulationOptions::compressibility on cp_ (onset: per panel, as loads_.Compute had it); false
  // with r->message when a panel's onset Mach number is 0.9 or more.
  bool CorrectForCompressibility(const std::vector<Vec3>& onset, StepResult* r);
  std::vector<int> MaxRowsPerLine() const;
  // The convection's last part on thin sheets: a wake node (rows 1 to last_row) whose step from
  // `before` to `after` would pass through a sheet, relative to it (its frame now and at t_next),
  // stops a standoff off it on its own side (SurfaceProximity::KeptOnSide); a separation sheet's
  // node is also held a standoff off it (KeptOff).
  void KeepOffSheets(const std::vector<Vec3>& before, double t_next, std::vector<Vec3>* after,
                     int last_row = std::numeric_limits<int>::max()) const;
  // The wake nodes (Wake::Nodes order, inertial) made mirror-symmetric about the plane y = 0 of
  // the body placed at `body` (symmetry_), or cyclic about the rotor's hub axis (cyclic_); one
  // of the two must be set.
  void Symmetrize(const MotionState& body, std::vector<Vec3>* nodes) const;

  Mesh mesh_;
  Motion motion_;
  SimulationOptions options_;
  MeshTopology topology_;
  std::vector<Panel> panels_body_;
  SheetLattice lattice_;  // where the sheets' Neumann rows are applied
  BodySystem system_;
  SurfaceLoads loads_;
  Wake wake_;
  // SolveSteady's straight trailing wake while its solution is the latest (steady_), else unused.
  Wake steady_wake_;
  bool steady_ = false;
  std::vector<KuttaPair> kutta_;
  // Per Kutta edge, a constant added to its shed doublet (an open base's rim; ApplyKuttaOffsets),
  // and per panel whether it is an open base's (empty when none is).
  std::vector<double> kutta_offset_;
  std::vector<char> open_panel_;
  // Per shedding line, an open base's axis (SheddingLine::open_base; unused on other lines).
  struct OpenBaseAxis {
    Vec3 centre = Vec3::Zero(), normal = Vec3::Zero();  // body frame
  };
  std::vector<OpenBaseAxis> open_base_axis_;
  std::vector<int> neumann_, dirichlet_;  // the rows of each kind, in order
  std::vector<SimulationObserver*> observers_;
  std::unique_ptr<InfluenceEvaluator> influence_;  // wake potential, rollup and field velocities
  // Component frames (ComponentFrame): frames_[0] is the body's own; a panel or node belongs to
  // its component's frame. With panels in more than one frame (relative_motion_) the relative
  // geometry changes with time, so the body system is rebuilt for the placement at every time
  // level (PlaceBody: its coupling blocks); with one frame (a wing, or a rotor alone) it is
  // factored once in that frame, as for a rigid body.
  std::vector<ComponentFrame> frames_;
  std::vector<int> panel_frame_, node_frame_, component_frame_;
  bool moving_frames_ = false;    // some panels move relative to the body
  bool relative_motion_ = false;  // panels in more than one frame
  std::vector<RotatingGroup> rotating_;
  std::vector<double> far_wake_gamma_;  // per rotating group, as the body sees it (state)
  // A symmetric body in symmetric motion (MirrorSymmetry): its wake is kept mirror-symmetric.
  std::optional<MirrorSymmetry> symmetry_;
  // A rotor alone on a still body (CyclicSymmetry): its blades' solutions and wakes kept cyclic.
  std::optional<CyclicSymmetry> cyclic_;
  bool separates_ = false;  // some shedding line is a separation line (SheddingLine::separation)
  // Per panel, the near-surface standoff (WakeOptions::surface_standoff or separation_standoff).
  std::vector<double> panel_standoff_;
  // Per panel: whether it feels the frozen wake's potential as a panel mean
  // (WakeOptions::junction_potential_points); empty when no panel does.
  std::vector<char> panel_mean_potential_;
  double max_body_speed_ = 0.0;   // the fastest body point at t = 0 [m/s] (the node-step limit)

  // The state (SimulationState) in working form; the body's inertial geometry follows state_.
  int step_ = 0;
  MotionState state_;
  std::vector<MotionState> frame_states_;  // per frame, at state_'s time (frame 0: state_)
  std::vector<Vec3> nodes_inertial_;
  std::vector<Panel> panels_in_body_;      // with moving frames: the panels placed in the body frame
  std::vector<Panel> panels_inertial_;
  Eigen::VectorXd mu_, sigma_;
  std::vector<Eigen::VectorXd> mu_history_;  // previous three steps, newest last
  std::vector<double> cp_;
  std::vector<double> cp_upper_, cp_lower_;  // empty without sheets
  // SheetPotentials of the previous three steps, newest last (empty without sheets).
  std::vector<std::vector<double>> sheet_phi_history_;
  std::vector<Vec3> velocity_;
  Coefficients total_;
};

}  // namespace upanel
