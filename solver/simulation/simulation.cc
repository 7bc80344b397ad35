#include "solver/simulation/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "solver/geometry/mesh_check.h"
#include "solver/kernels/gauss_legendre.h"
#include "solver/kernels/panel_kernels.h"
#include "solver/loads/unsteady_bernoulli.h"
#include "solver/wake/surface_proximity.h"
#include "solver/simulation/cyclic_symmetry.h"
#include "solver/simulation/mirror_symmetry.h"

namespace upanel {

namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

Mesh Validated(Mesh mesh) {
  if (mesh.panels.empty()) throw std::invalid_argument("simulation: the mesh has no panels");
  CheckMesh(mesh);  // throws MeshError naming the component, panel and what is wrong
  if (!mesh.transpiration.empty() && mesh.transpiration.size() != mesh.panels.size()) {
    throw std::invalid_argument("simulation: transpiration has " +
                                std::to_string(mesh.transpiration.size()) + " values for " +
                                std::to_string(mesh.panels.size()) + " panels");
  }
  return mesh;
}

// Dirichlet rows for thick components, Neumann rows for thin sheets (mesh.h, body_system.h).
std::vector<BoundaryCondition> Conditions(const Mesh& mesh) {
  std::vector<BoundaryCondition> out;
  for (bool sheet : mesh.SheetPanels())
    out.push_back(sheet ? BoundaryCondition::kNeumann : BoundaryCondition::kDirichlet);
  return out;
}

// The chordwise length of the panels on either side of shedding edge k [m]: the mean of the
// upper and lower panels' area over the edge length, the upper one alone on a sheet edge.
double EdgePanelLength(const std::vector<Panel>& panels, const KuttaPair& pair, double edge) {
  if (pair.lower < 0) return panels[pair.upper].area / edge;
  return 0.5 * (panels[pair.upper].area + panels[pair.lower].area) / edge;
}

// Options are checked before anything is built from them (the body system uses
// far_field_factor).
SimulationOptions Validated(SimulationOptions options) {
  std::string err;
  if (!options.IsValid(&err)) throw std::invalid_argument("simulation: " + err);
  return options;
}

}  // namespace

bool SimulationOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (!(time_step >= 0.0)) return fail("time_step must be >= 0 (0 derives it)");
  if (steps < 1) return fail("steps must be >= 1");
  if (reference.area < 0.0 || reference.chord < 0.0 || reference.span < 0.0 ||
      reference.speed < 0.0)
    return fail("reference area, chord, span and speed must be >= 0 (0 derives them)");
  if (wake.max_rows < 0) return fail("wake.max_rows must be >= 0 (0: no truncation)");
  if (wake.core_radius < 0.0) return fail("wake.core_radius must be >= 0 (0 derives it)");
  if (!(wake.core_growth_viscosity >= 0.0)) return fail("wake.core_growth_viscosity must be >= 0");
  if (!(wake.newest_row_fraction > 0.0 && wake.newest_row_fraction <= 1.0))
    return fail("wake.newest_row_fraction must be in (0, 1]");
  if (!(wake.newest_row_sub_rows >= 1.0)) return fail("wake.newest_row_sub_rows must be >= 1");
  if (!(far_field_factor >= 1.0)) return fail("far_field_factor must be >= 1");
  if (!(max_node_step_chords > 0.0)) return fail("max_node_step_chords must be > 0");
  if (!(speed_of_sound > 0.0)) return fail("speed_of_sound must be > 0");
  if (!(wake.max_revolutions >= 0.0)) return fail("wake.max_revolutions must be >= 0 (0: no limit)");
  if (!(wake.surface_standoff >= 0.0)) return fail("wake.surface_standoff must be >= 0 (0: off)");
  if (!(wake.separation_standoff > 0.0)) return fail("wake.separation_standoff must be > 0");
  if (wake.junction_potential_points < 1) return fail("wake.junction_potential_points must be >= 1");
  if (wake.potential_rows < 0) return fail("wake.potential_rows must be >= 0 (0: every row by potential)");
  if (!(wake.own_potential_chords >= 0.0))
    return fail("wake.own_potential_chords must be >= 0 (0: its own wake all by potential)");
  if (std::string e; !influence.IsValid(&e)) return fail("influence: " + e);
  return true;
}

std::string SimulationSummary::BriefReport() const {
  std::ostringstream s;
  s << (termination == Termination::kCompleted ? "completed" : "stopped: " + message) << ", "
    << steps << " steps, " << panels << " panels, " << wake_panels << " wake panels, "
    << wall_time << " s; CL " << last.total.CL << " CD " << last.total.CD << " Cm "
    << last.total.Cm;
  return s.str();
}

Simulation::Simulation(Mesh mesh, Motion motion, SimulationOptions options)
    : mesh_(Validated(std::move(mesh))),
      motion_(std::move(motion)),
      options_(Validated(std::move(options))),
      topology_(mesh_),
      panels_body_(BuildPanels(mesh_, mesh_.nodes_body)),
      lattice_(mesh_, panels_body_),
      system_(panels_body_, options_.far_field_factor, Conditions(mesh_), [this] {
        std::vector<Vec3> x(panels_body_.size());
        for (size_t i = 0; i < x.size(); ++i) x[i] = lattice_.collocation_body(static_cast<int>(i));
        return x;
      }()),
      loads_(mesh_, topology_, panels_body_, lattice_),
      wake_(static_cast<int>(mesh_.shedding_lines.size())),
      steady_wake_(static_cast<int>(mesh_.shedding_lines.size())),
      influence_(InfluenceEvaluator::Create([this] {
        InfluenceOptions o = options_.influence;
        o.far_field_factor = options_.far_field_factor;
        return o;
      }())) {
  for (const SheddingLine& line : mesh_.shedding_lines) {
    if (line.nodes.size() != line.upper_panels.size() + 1 ||
        line.upper_panels.size() != line.lower_panels.size() || line.upper_panels.empty()) {
      throw std::invalid_argument("simulation: shedding line '" + line.name +
                                  "' needs n+1 nodes for n upper and n lower panels");
    }
    for (size_t k = 0; k < line.upper_panels.size(); ++k) {
      kutta_.push_back({line.upper_panels[k], line.lower_panels[k]});
    }
    OpenBaseAxis axis;
    if (line.open_base) {
      // The face's axis: its area-weighted normal through its centroid (body frame).
      open_panel_.resize(mesh_.PanelCount(), 0);
      double area = 0.0;
      for (int p : line.open_face) {
        open_panel_.at(p) = 1;
        const Panel& panel = panels_body_.at(p);
        axis.centre += panel.area * panel.centroid;
        axis.normal += panel.area * panel.normal;
        area += panel.area;
      }
      if (!(area > 0.0)) {
        throw std::invalid_argument("simulation: shedding line '" + line.name +
                                    "' is an open base's rim without a face of positive area");
      }
      axis.centre /= area;
      axis.normal.normalize();
    }
    open_base_axis_.push_back(axis);
  }
  kutta_offset_.assign(kutta_.size(), 0.0);
  for (int i = 0; i < mesh_.PanelCount(); ++i) (system_.Neumann(i) ? neumann_ : dirichlet_).push_back(i);
  // On the whole system at t = 0 (a grouped one below factors only the groups' own blocks, and
  // two coincident groups are each sound alone).
  CheckConditioning();
  AssignFrames();
  if (relative_motion_) {
    // Each frame's panels a rigid group: its block built and factored once in its own frame.
    std::vector<Vec3> points(panels_body_.size());
    for (size_t i = 0; i < points.size(); ++i) points[i] = lattice_.collocation_body(static_cast<int>(i));
    system_ = BodySystem(panels_body_, options_.far_field_factor, Conditions(mesh_), points, panel_frame_);
  }
  separates_ = std::any_of(mesh_.shedding_lines.begin(), mesh_.shedding_lines.end(),
                           [](const SheddingLine& l) { return l.separation; });
  panel_standoff_.assign(mesh_.PanelCount(), options_.wake.surface_standoff);
  for (const SheddingLine& l : mesh_.shedding_lines) {
    const Component& c = mesh_.components[mesh_.ComponentOf(l.upper_panels.at(0))];
    if (l.separation && c.thin)
      std::fill_n(panel_standoff_.begin() + c.first_panel, c.panel_count,
                  options_.wake.separation_standoff);
  }
  FindPanelMeanPotential();
  ResolveDefaults();
  FindRotatingGroups();
  if (!moving_frames_ && options_.wake.rollup && MirrorSymmetry::MotionIsSymmetric(motion_.options()))
    symmetry_ = MirrorSymmetry::Find(mesh_);
  if (moving_frames_ && options_.wake.rollup && rotating_.size() == 1 &&
      CyclicSymmetry::MotionIsAxial(motion_.options(), frames_[rotating_[0].frame].axis_body))
    cyclic_ = CyclicSymmetry::Find(mesh_);
  PlaceBody(motion_.At(0.0));
  for (int l = 0; l < static_cast<int>(mesh_.shedding_lines.size()); ++l) wake_.Start(l, EdgeNodes(l));
  // Over the first step the flow has no perturbation yet (mu = 0 at rest), so the starting nodes
  // drift with the inertial freestream only; this keeps a fixed body in a wind identical to a
  // body moving through still air.
  {
    std::vector<Vec3> nodes = wake_.Nodes();
    for (Vec3& x : nodes) x += motion_.options().freestream_inertial * options_.time_step;
    wake_.SetNodes(nodes);
  }
  mu_ = Eigen::VectorXd::Zero(mesh_.PanelCount());
  sigma_ = Eigen::VectorXd::Zero(mesh_.PanelCount());
}

Simulation::Simulation(Mesh mesh, Motion motion, SimulationOptions options,
                       const SimulationState& state)
    : Simulation(std::move(mesh), std::move(motion), std::move(options)) {
  Restore(state);
}

namespace {

// A condition estimate in a message: beyond 1e16 (1 / unit round-off) the matrix is singular and
// the estimate's digits are round-off, so they are not shown.
std::string Sci(double x) {
  if (x > 1e16) return "above 1e+16 (singular)";
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

// The condition estimate of D restricted to the panels of `components` (rows and columns).
double BlockCondition(const Eigen::MatrixXd& d, const Mesh& mesh, const std::vector<int>& components) {
  std::vector<int> panels;
  for (int c : components) {
    for (int k = 0; k < mesh.components[c].panel_count; ++k)
      panels.push_back(mesh.components[c].first_panel + k);
  }
  const int n = static_cast<int>(panels.size());
  Eigen::MatrixXd block(n, n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) block(a, b) = d(panels[a], panels[b]);
  return ConditionEstimate(Eigen::PartialPivLU<Eigen::MatrixXd>(block));
}

}  // namespace

// Only on the way to a refusal does this factor blocks again: to name where the trouble is, each
// component alone, then each pair (a body given twice is sound alone and singular with its twin),
// the pairs skipped when their factorisations would cost more than ~1e11 flops (tens of seconds).
void Simulation::CheckConditioning() const {
  const double condition = system_.condition_estimate();
  if (condition <= kMaxConditionEstimate) return;
  const std::string head =
      "simulation: the body's influence matrix is too ill-conditioned to solve: condition "
      "estimate " + Sci(condition) + " (L1, from its LU factors), over the bound " +
      Sci(kMaxConditionEstimate) + " beyond which a solve keeps fewer than four digits of the "
      "doublets; ";
  const Eigen::MatrixXd& d = system_.doublet_matrix();
  const int count = static_cast<int>(mesh_.components.size());
  std::vector<double> alone(count);
  for (int c = 0; c < count; ++c) {
    alone[c] = BlockCondition(d, mesh_, {c});
    if (alone[c] > kMaxConditionEstimate) {
      throw std::invalid_argument(
          head + "component '" + mesh_.components[c].name + "' alone reaches " + Sci(alone[c]) +
          ": look for panels of it that coincide (a face given twice, a surface folded onto "
          "itself, a closed surface given as a thin sheet) and mend its mesh");
    }
  }
  double work = 0.0;
  for (int a = 0; a < count; ++a) {
    for (int b = a + 1; b < count; ++b)
      work += std::pow(mesh_.components[a].panel_count + mesh_.components[b].panel_count, 3.0);
  }
  if (count > 2 && work <= 1.5e11) {
    for (int a = 0; a < count; ++a) {
      for (int b = a + 1; b < count; ++b) {
        const double together = BlockCondition(d, mesh_, {a, b});
        if (together <= kMaxConditionEstimate) continue;
        throw std::invalid_argument(
            head + "components '" + mesh_.components[a].name + "' and '" +
            mesh_.components[b].name + "' are sound alone (" + Sci(alone[a]) + " and " +
            Sci(alone[b]) + ") and reach " + Sci(together) +
            " together: they coincide or overlap; move one of them (its position) or remove it");
      }
    }
  }
  if (count == 2) {
    throw std::invalid_argument(
        head + "components '" + mesh_.components[0].name + "' and '" + mesh_.components[1].name +
        "' are sound alone (" + Sci(alone[0]) + " and " + Sci(alone[1]) +
        ") but not together: they coincide or overlap; move one of them (its position) or "
        "remove it");
  }
  throw std::invalid_argument(
      head + "each component is sound alone, so surfaces of different components coincide or "
      "overlap; move or remove the one that duplicates another");
}

void Simulation::ResolveDefaults() {
  ReferenceValues& ref = options_.reference;
  const MotionState s0 = motion_.At(0.0);
  const std::vector<MotionState> frames0 = FrameStates(s0);
  for (int i = 0; i < mesh_.NodeCount(); ++i) {
    max_body_speed_ = std::max(
        max_body_speed_, (frames0[node_frame_[i]].OnsetVelocity(mesh_.nodes_body[i]) -
                          frames0[node_frame_[i]].freestream_body).norm());
  }
  // Speed: flight speed or freestream; for pure rotation the tip speed about the axis.
  if (ref.speed == 0.0) {
    const MotionOptions& mo = motion_.options();
    if (mo.speed > 0.0 || mo.freestream_inertial.norm() > 0.0) {
      ref.speed = motion_.CharacteristicSpeed();
    } else {
      double vmax = 0.0;
      for (int i = 0; i < mesh_.NodeCount(); ++i) {
        vmax = std::max(vmax, frames0[node_frame_[i]].OnsetVelocity(mesh_.nodes_body[i]).norm());
      }
      ref.speed = vmax > 0.0 ? vmax : motion_.CharacteristicSpeed();
    }
    if (!(ref.speed > 0.0)) {
      throw std::invalid_argument(
          "simulation: the motion has no speed scale; set reference.speed");
    }
  }
  if (ref.area == 0.0 || ref.span == 0.0 || ref.chord == 0.0) {
    bool any_lifting = false;
    for (const Component& c : mesh_.components) any_lifting |= c.lifting;
    double area = 0.0, ymin = 1e300, ymax = -1e300;
    for (int ci = 0; ci < static_cast<int>(mesh_.components.size()); ++ci) {
      const Component& c = mesh_.components[ci];
      if (any_lifting && !c.lifting) continue;
      for (int p = c.first_panel; p < c.first_panel + c.panel_count; ++p) {
        area += std::max(panels_body_[p].normal.z(), 0.0) * panels_body_[p].area;
        for (int id : mesh_.panels[p]) {
          ymin = std::min(ymin, mesh_.nodes_body[id].y());
          ymax = std::max(ymax, mesh_.nodes_body[id].y());
        }
      }
    }
    if (mesh_.components.empty()) {
      for (const Panel& p : panels_body_) area += std::max(p.normal.z(), 0.0) * p.area;
      for (const Vec3& x : mesh_.nodes_body) {
        ymin = std::min(ymin, x.y());
        ymax = std::max(ymax, x.y());
      }
    }
    if (ref.area == 0.0) ref.area = area;
    if (ref.span == 0.0) ref.span = ymax - ymin;
    if (ref.chord == 0.0) ref.chord = ref.span > 0.0 ? ref.area / ref.span : 1.0;
  }
  if (!(ref.area > 0.0 && ref.span > 0.0 && ref.chord > 0.0)) {
    throw std::invalid_argument("simulation: could not derive reference area/span/chord; set them");
  }
  // Time step: a shed row as long as a mean chordwise bound panel at the shedding edges.
  double row_length = 0.0, edge_speed = 0.0;
  if (!mesh_.shedding_lines.empty()) {
    double sum = 0.0, weight = 0.0;
    for (const SheddingLine& line : mesh_.shedding_lines) {
      for (size_t k = 0; k < line.upper_panels.size(); ++k) {
        const Vec3& a = mesh_.nodes_body[line.nodes[k]];
        const Vec3& b = mesh_.nodes_body[line.nodes[k + 1]];
        const double edge = (b - a).norm();
        if (edge <= 0.0) continue;
        // Chordwise length of the strip's mean panel if the builder recorded strips, else of the
        // edge panels themselves (area / edge length).
        double len = EdgePanelLength(panels_body_, {line.upper_panels[k], line.lower_panels[k]}, edge);
        for (const Component& c : mesh_.components) {
          for (const Strip& st : c.strips) {
            for (int id : st.panels) {
              if (id == line.upper_panels[k] && st.panels.size() >= 2) {
                // A thick strip runs round both surfaces, a sheet's once.
                len = st.chord / (c.thin ? st.panels.size() : 0.5 * st.panels.size());
              }
            }
          }
        }
        const MotionState& s = frames0[node_frame_[line.nodes[k]]];
        const double speed = std::max(s.OnsetVelocity(0.5 * (a + b)).norm(), 1e-3 * ref.speed);
        sum += len / speed;
        weight += 1.0;
        row_length += len;
        edge_speed += speed;
      }
    }
    if (options_.time_step == 0.0) options_.time_step = weight > 0.0 ? sum / weight : 0.0;
    if (weight > 0.0) row_length /= weight, edge_speed /= weight;
  }
  if (options_.time_step == 0.0) options_.time_step = ref.chord / ref.speed / 10.0;
  if (options_.wake.core_radius == 0.0 && separates_ && edge_speed > 0.0) {
    // Leading-edge sheets roll up tightly over the wing: with a tenth of a panel the inner turns
    // fling nodes off (AR 1 delta at 20 deg, 16 spanwise panels: the run stopped at step 11).
    // With 0.4 of a shed row (the edges' mean onset speed x dt) the AR 1 delta's CL at 20 deg is
    // 0.714 to 0.757 on 16 and 24 spanwise panels at V dt / c 0.05 and 0.025 (0.705 measured);
    // the paper's coarse grid, 12 panels at 0.1, gives 0.835.
    options_.wake.core_radius = 0.4 * edge_speed * options_.time_step;
  } else if (options_.wake.core_radius == 0.0) {
    options_.wake.core_radius = 0.1 * (row_length > 0.0 ? row_length : ref.chord / 10.0);
  }
}

void Simulation::PlaceBody(const MotionState& state) {
  state_ = state;
  frame_states_ = FrameStates(state);
  nodes_inertial_.resize(mesh_.nodes_body.size());
  for (size_t i = 0; i < nodes_inertial_.size(); ++i)
    nodes_inertial_[i] = frame_states_[node_frame_[i]].ToInertial(mesh_.nodes_body[i]);
  panels_inertial_ = BuildPanels(mesh_, nodes_inertial_);
  if (!moving_frames_) return;
  std::vector<Vec3> nodes_body(mesh_.nodes_body.size());
  for (size_t i = 0; i < nodes_body.size(); ++i)
    nodes_body[i] = frames_[node_frame_[i]].ToBody(mesh_.nodes_body[i], state.time);
  panels_in_body_ = BuildPanels(mesh_, nodes_body);
  if (!relative_motion_) return;
  // Components move relative to each other: the coupling blocks of this placement.
  std::vector<Vec3> neumann_points(mesh_.PanelCount());
  for (int i : neumann_)
    neumann_points[i] = frames_[panel_frame_[i]].ToBody(lattice_.collocation_body(i), state.time);
  system_.Place(panels_in_body_, neumann_points);
}

void Simulation::AssignFrames() {
  frames_.assign(1, ComponentFrame());
  panel_frame_.assign(mesh_.PanelCount(), 0);
  node_frame_.assign(mesh_.NodeCount(), -1);
  component_frame_.assign(mesh_.components.size(), 0);
  for (size_t c = 0; c < mesh_.components.size(); ++c) {
    const Component& comp = mesh_.components[c];
    if (std::string e; !comp.frame.IsValid(&e))
      throw std::invalid_argument("simulation: component '" + comp.name + "': frame " + e);
    int f = 0;
    if (comp.frame.Moves()) {
      for (size_t g = 1; g < frames_.size() && f == 0; ++g)
        if (frames_[g].SameMotion(comp.frame)) f = static_cast<int>(g);
      if (f == 0) {
        f = static_cast<int>(frames_.size());
        frames_.push_back(comp.frame);
      }
    }
    component_frame_[c] = f;
    for (int p = comp.first_panel; p < comp.first_panel + comp.panel_count; ++p) panel_frame_[p] = f;
  }
  std::vector<bool> used(frames_.size(), false);
  for (int p = 0; p < mesh_.PanelCount(); ++p) {
    const int f = panel_frame_[p];
    used[f] = true;
    for (int id : mesh_.panels[p]) {
      if (node_frame_[id] >= 0 && node_frame_[id] != f) {
        throw std::invalid_argument("simulation: node " + std::to_string(id) +
                                    " is shared by components that move differently (component '" +
                                    mesh_.components[mesh_.ComponentOf(p)].name + "')");
      }
      node_frame_[id] = f;
    }
  }
  for (int& f : node_frame_) f = std::max(f, 0);
  moving_frames_ = std::any_of(panel_frame_.begin(), panel_frame_.end(), [](int f) { return f != 0; });
  relative_motion_ = std::count(used.begin(), used.end(), true) > 1;
}

std::vector<MotionState> Simulation::FrameStates(const MotionState& body) const {
  std::vector<MotionState> out;
  out.reserve(frames_.size());
  out.push_back(body);
  for (size_t f = 1; f < frames_.size(); ++f) out.push_back(frames_[f].Compose(body));
  return out;
}

std::vector<Vec3> Simulation::OnsetAtCentroids() const {
  std::vector<Vec3> onset(panels_body_.size());
  for (size_t i = 0; i < onset.size(); ++i)
    onset[i] = PanelState(static_cast<int>(i)).OnsetVelocity(panels_body_[i].centroid);
  return onset;
}

std::vector<MotionState> Simulation::ComponentStates() const {
  std::vector<MotionState> out;
  for (int f : component_frame_) out.push_back(frame_states_[f]);
  return out;
}

void Simulation::FindRotatingGroups() {
  const MotionState s0 = motion_.At(0.0);
  for (int f = 1; f < static_cast<int>(frames_.size()); ++f) {
    const ComponentFrame& frame = frames_[f];
    RotatingGroup g;
    g.frame = f;
    for (int c = 0; c < static_cast<int>(component_frame_.size()); ++c)
      if (component_frame_[c] == f) g.components.push_back(c);
    for (int l = 0; l < static_cast<int>(mesh_.shedding_lines.size()); ++l)
      if (node_frame_[mesh_.shedding_lines[l].nodes.front()] == f) g.lines.push_back(l);
    for (int i = 0; i < mesh_.NodeCount(); ++i) {
      if (node_frame_[i] == f)
        g.radius = std::max(g.radius, (mesh_.nodes_body[i] - frame.hub_body).cross(frame.axis_body).norm());
    }
    const double tip_speed = std::abs(frame.omega) * g.radius;
    const double hub_onset = s0.OnsetVelocity(frame.hub_body).norm();
    g.far_wake = options_.wake.far_wake == WakeOptions::FarWake::kAuto && !g.lines.empty() &&
                 g.radius > 0.0 && hub_onset < 0.05 * tip_speed;
    rotating_.push_back(std::move(g));
  }
  far_wake_gamma_.assign(rotating_.size(), 0.0);
}

double Simulation::FarWakeGamma(const RotatingGroup& g, const StepResult& r) const {
  const ComponentFrame& frame = frames_[g.frame];
  const ReferenceValues& ref = options_.reference;
  // Thrust along the axis per unit dynamic pressure [m^2]; the wake leaves against it, which
  // the sign of gamma carries (negative: the wake goes along +axis).
  double thrust = 0.0;
  for (int c : g.components) thrust += r.components[c].force_body.dot(frame.axis_body) * ref.area;
  const double disk = kPi * g.radius * g.radius;
  // Momentum theory: T = 2 rho A v_i^2 and T = thrust q = thrust rho V^2 / 2, so
  // v_i = V sqrt(thrust / (4 A)); the far slipstream moves at 2 v_i, the cylinder's gamma.
  const double gamma = 2.0 * ref.speed * std::sqrt(std::abs(thrust) / (4.0 * disk));
  return thrust >= 0.0 ? gamma : -gamma;
}

VortexCylinder Simulation::FarWakeCylinder(const RotatingGroup& g, double gamma) const {
  const ComponentFrame& frame = frames_[g.frame];
  VortexCylinder cyl;
  cyl.axis = state_.body_to_inertial * (gamma >= 0.0 ? -frame.axis_body : frame.axis_body);
  cyl.gamma = std::abs(gamma);
  const Vec3 hub = state_.ToInertial(frame.hub_body);
  double depth = 0.0, radius = 0.0;
  int rows = 0;
  for (int l : g.lines) {
    const std::vector<Vec3>& oldest = wake_.sheets()[l].node_rows.back();
    double d = 0.0, outer = 0.0;
    for (const Vec3& x : oldest) {
      const double along = (x - hub).dot(cyl.axis);
      d += along;
      outer = std::max(outer, (x - hub - along * cyl.axis).norm());
    }
    depth += d / static_cast<double>(oldest.size());
    radius += outer;
    ++rows;
  }
  depth /= rows;
  radius /= rows;
  cyl.radius = std::max(radius, 0.1 * g.radius);
  cyl.edge_core = 0.1 * cyl.radius;
  // One edge core below the oldest rows: their outermost nodes, which set the radius, would sit
  // on the cylinder's start edge, where the field is singular and its side a matter of round-off.
  cyl.start = hub + (std::max(depth, 0.0) + cyl.edge_core) * cyl.axis;
  return cyl;
}

std::vector<VortexCylinder> Simulation::FeltFarWakes() const {
  // Only once truncation has dropped rows does the cylinder stand for wake that was shed: before
  // that the whole wake is modelled (at an impulsive start there is no far wake to feel).
  std::vector<VortexCylinder> cylinders;
  const std::vector<int> max_rows = MaxRowsPerLine();
  for (size_t g = 0; g < rotating_.size(); ++g) {
    const RotatingGroup& group = rotating_[g];
    if (!group.far_wake || far_wake_gamma_[g] == 0.0) continue;
    const int line = group.lines.front();
    if (max_rows[line] <= 0 || wake_.sheets()[line].PanelRows() < max_rows[line]) continue;
    cylinders.push_back(FarWakeCylinder(group, far_wake_gamma_[g]));
  }
  return cylinders;
}

std::vector<Vec3> Simulation::FarWakeOnBody(bool at_collocation) const {
  const std::vector<VortexCylinder> cylinders = FeltFarWakes();
  if (cylinders.empty()) return {};
  const std::vector<Vec3> x = at_collocation ? CollocationPoints(true) : std::vector<Vec3>();
  std::vector<Vec3> out(mesh_.PanelCount(), Vec3::Zero());
  for (int i = 0; i < mesh_.PanelCount(); ++i) {
    const Vec3& at = at_collocation ? x[i] : panels_inertial_[i].centroid;
    Vec3 v = Vec3::Zero();
    for (const VortexCylinder& c : cylinders) v += c.Velocity(at);
    out[i] = PanelState(i).body_to_inertial.transpose() * v;
  }
  return out;
}

bool Simulation::CorrectForCompressibility(const std::vector<Vec3>& onset, StepResult* r) {
  if (options_.compressibility != SimulationOptions::Compressibility::kPrandtlGlauert) return true;
  const double a = options_.speed_of_sound;
  for (size_t i = 0; i < cp_.size(); ++i) {
    const double mach = onset[i].norm() / a;
    if (!(mach < 0.9)) {
      r->ok = false;
      std::ostringstream msg;
      msg << "non-physical state at step " << step_ << ": panel " << i << " meets its onset at Mach "
          << mach << " (speed_of_sound " << a
          << " m/s), where the Prandtl-Glauert correction does not hold (below 0.9)";
      r->message = msg.str();
      return false;
    }
    const double scale = 1.0 / std::sqrt(1.0 - mach * mach);
    cp_[i] *= scale;
    if (!cp_upper_.empty()) {
      cp_upper_[i] *= scale;
      cp_lower_[i] *= scale;
    }
  }
  return true;
}

std::vector<Vec3> Simulation::FarWakeVelocity(const std::vector<Vec3>& x_inertial) const {
  const std::vector<VortexCylinder> cylinders = FeltFarWakes();
  std::vector<Vec3> out(x_inertial.size(), Vec3::Zero());
  for (size_t i = 0; i < x_inertial.size(); ++i)
    for (const VortexCylinder& c : cylinders) out[i] += c.Velocity(x_inertial[i]);
  return out;
}

std::vector<int> Simulation::MaxRowsPerLine() const {
  std::vector<int> rows(mesh_.shedding_lines.size(), options_.wake.max_rows);
  if (options_.wake.max_revolutions <= 0.0) return rows;
  for (const RotatingGroup& g : rotating_) {
    const double per_revolution = 2.0 * kPi / (std::abs(frames_[g.frame].omega) * options_.time_step);
    const int keep = std::max(1, static_cast<int>(std::ceil(options_.wake.max_revolutions * per_revolution)));
    for (int l : g.lines) rows[l] = rows[l] > 0 ? std::min(rows[l], keep) : keep;
  }
  return rows;
}

std::vector<Simulation::VelocityRows> Simulation::VelocityRowGroups() const {
  if (dirichlet_.empty() || !options_.wake.rollup) return {};
  if (options_.wake.potential_rows <= 0 && options_.wake.own_potential_chords <= 0.0) return {};
  // The closed surface a panel bounds: its assembly's, or its component's alone.
  auto surface = [&](int panel) {
    const int c = mesh_.ComponentOf(panel);
    const int assembly = mesh_.components[c].assembly;
    return assembly >= 0 ? -1 - assembly : c;
  };
  const int far = std::numeric_limits<int>::max();
  std::vector<int> line_surface;
  for (const SheddingLine& line : mesh_.shedding_lines) {
    const bool on_body = line.open_base || !line.start_path.empty() || !line.end_path.empty();
    line_surface.push_back(on_body || line.upper_panels.empty() ? far : surface(line.upper_panels.front()));
  }
  // A surface's own wake: its first row shed more than own_potential_chords reference chords
  // of travel ago.
  std::vector<int> own_first(line_surface.size(), far);
  const double own_length = options_.wake.own_potential_chords * options_.reference.chord;
  for (size_t l = 0; l < line_surface.size(); ++l) {
    const std::vector<double>& age = wake_.sheets()[l].age;
    for (int r = 1; r < static_cast<int>(age.size()) && own_length > 0.0; ++r) {
      if (age[r] * options_.reference.speed >= own_length) {
        own_first[l] = r;
        break;
      }
    }
  }
  std::map<int, VelocityRows> groups;
  bool any = false;
  for (int i : dirichlet_) {
    const int s = surface(i);
    auto [it, added] = groups.try_emplace(s);
    it->second.panels.push_back(i);
    if (!added) continue;
    for (size_t l = 0; l < line_surface.size(); ++l) {
      const int first = line_surface[l] == far ? far
                        : line_surface[l] == s ? own_first[l]
                        : options_.wake.potential_rows > 0 ? options_.wake.potential_rows
                                                           : far;
      it->second.first_rows.push_back(first);
      any = any || first < wake_.sheets()[l].PanelRows();
    }
  }
  if (!any) return {};
  std::vector<VelocityRows> out;
  for (auto& [s, g] : groups) out.push_back(std::move(g));
  return out;
}

std::vector<Vec3> Simulation::OldRowsOnBody(const std::vector<VelocityRows>& groups) const {
  if (groups.empty()) return {};
  std::vector<Vec3> out(mesh_.PanelCount(), Vec3::Zero());
  for (const VelocityRows& g : groups) {
    VelocitySources old_rows;
    const std::vector<VortexSegment> segments = wake_.SegmentsFrom(g.first_rows, WakeCore());
    if (segments.empty()) continue;
    old_rows.vortices = {segments, options_.wake.core_radius};
    std::vector<Vec3> at;
    for (int i : g.panels) at.push_back(panels_inertial_[i].centroid);
    const std::vector<Vec3> v = influence_->Velocity(old_rows, at);
    for (size_t r = 0; r < g.panels.size(); ++r)
      out[g.panels[r]] = PanelState(g.panels[r]).body_to_inertial.transpose() * v[r];
  }
  return out;
}

std::vector<int> Simulation::EdgesPerLine() const {
  std::vector<int> edges;
  for (const SheddingLine& line : mesh_.shedding_lines)
    edges.push_back(static_cast<int>(line.upper_panels.size()));
  return edges;
}

std::vector<Vec3> Simulation::EdgeNodes(int line) const {
  std::vector<Vec3> out;
  for (int id : mesh_.shedding_lines[line].nodes) out.push_back(nodes_inertial_[id]);
  return out;
}

VortexCore Simulation::WakeCore() const {
  return {options_.wake.core_radius, options_.wake.core_growth_viscosity};
}

std::vector<Vec3> Simulation::InducedVelocity(const std::vector<Vec3>& x) const {
  // Body doublets as vortex segments on the mesh edges, net circulation mu_right - mu_left,
  // after the wake's segments.
  std::vector<VortexSegment> segments = field_wake().Segments(0, WakeCore());
  for (const MeshEdge& e : topology_.edges()) {
    double g = -mu_(e.panel_left);
    if (e.panel_right >= 0) g += mu_(e.panel_right);
    if (g != 0.0) segments.push_back({nodes_inertial_[e.a], nodes_inertial_[e.b], g});
  }
  VelocitySources sources;
  sources.uniform = motion_.options().freestream_inertial;
  sources.source_panels = {panels_inertial_, std::span<const double>(sigma_.data(), sigma_.size())};
  sources.source_core_radius = options_.wake.core_radius;
  sources.vortices = {segments, options_.wake.core_radius};
  return influence_->Velocity(sources, x);
}

std::vector<double> Simulation::PerturbationPotential(const std::vector<Vec3>& x) const {
  std::vector<Panel> doublets;
  std::vector<double> strengths;
  field_wake().PanelsFrom(0, &doublets, &strengths);
  doublets.insert(doublets.end(), panels_inertial_.begin(), panels_inertial_.end());
  strengths.insert(strengths.end(), mu_.data(), mu_.data() + mu_.size());
  PotentialSources sources;
  sources.doublet_panels = {doublets, strengths};
  sources.source_panels = {panels_inertial_, std::span<const double>(sigma_.data(), sigma_.size())};
  return influence_->Potential(sources, x);
}

std::vector<bool> Simulation::InsideBody(const std::vector<Vec3>& x) const {
  std::vector<bool> inside(x.size(), false);
  if (dirichlet_.empty() || x.empty()) return inside;
  std::vector<Panel> closed;
  for (int i : dirichlet_) closed.push_back(panels_inertial_[i]);
  const std::vector<double> unit(closed.size(), 1.0);
  PotentialSources sources;
  sources.doublet_panels = {closed, unit};
  const std::vector<double> sum = influence_->Potential(sources, x);
  for (size_t i = 0; i < x.size(); ++i) inside[i] = sum[i] < -0.5;
  return inside;
}

std::vector<std::vector<double>> Simulation::KuttaDoublets(const Eigen::VectorXd& mu) const {
  std::vector<std::vector<double>> out;
  size_t offset = 0;
  for (const SheddingLine& line : mesh_.shedding_lines) {
    std::vector<double> w(line.upper_panels.size());
    for (size_t k = 0; k < w.size(); ++k, ++offset)
      w[k] = kutta_[offset].Doublet(mu) + kutta_offset_[offset];
    out.push_back(std::move(w));
  }
  return out;
}

int Simulation::NewestRowPieces() const {
  // The sub-rows must be short beside the trailing-edge panels, whose collocation points see
  // the shed vorticity closest: as many as the newest row is long in their chordwise lengths.
  double ratio = 0.0;
  int offset = 0;
  for (int l = 0; l < static_cast<int>(mesh_.shedding_lines.size()); ++l) {
    const SheddingLine& line = mesh_.shedding_lines[l];
    const WakeSheet& sheet = wake_.sheets()[l];
    for (size_t k = 0; k < line.upper_panels.size(); ++k) {
      if (sheet.node_rows.size() < 2) continue;
      const Vec3 row = 0.5 * (sheet.node_rows[1][k] + sheet.node_rows[1][k + 1] -
                              sheet.node_rows[0][k] - sheet.node_rows[0][k + 1]);
      const double edge = (mesh_.nodes_body[line.nodes[k + 1]] - mesh_.nodes_body[line.nodes[k]]).norm();
      if (edge <= 0.0) continue;
      const double te = EdgePanelLength(panels_body_, kutta_[offset + k], edge);
      if (te > 0.0) ratio = std::max(ratio, row.norm() / te);
    }
    offset += static_cast<int>(line.upper_panels.size());
  }
  const double per = options_.wake.newest_row_sub_rows;  // >= 1 (IsValid)
  return std::clamp(static_cast<int>(std::ceil(ratio * per)), 4, static_cast<int>(32 * per));
}

namespace {

// Distance from x to a panel: to its projected quadrilateral in the mean plane and off it. The
// panel's twist is left out; it picks a quadrature order, nothing more.
double DistanceToPanel(const Panel& p, const Vec3& x) {
  const Vec3 local = p.ToLocal(x);
  const Vec2 q(local.x(), local.y());
  int left = 0, right = 0;  // sides of the four edges the point lies on, either winding
  double in_plane = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 4; ++k) {
    const Vec2 a = p.local[k], b = p.local[(k + 1) % 4];
    const Vec2 e = b - a;
    const double len2 = e.squaredNorm();
    const double cross = e.x() * (q.y() - a.y()) - e.y() * (q.x() - a.x());
    left += cross >= 0.0;
    right += cross <= 0.0;
    const double t = len2 > 0.0 ? std::clamp((q - a).dot(e) / len2, 0.0, 1.0) : 0.0;
    in_plane = std::min(in_plane, (q - a - t * e).norm());
  }
  if (left == 4 || right == 4) in_plane = 0.0;
  return std::hypot(in_plane, local.z());
}

// Int_0^1 C(f) df for a point near the row (C(f): `influence` of the row's part [0, f]), by
// Gauss-Legendre on intervals graded geometrically towards f*, where the part's far end passes
// the point closest (delta = its distance over the row's length, in units of f): intervals as
// long as their distance from f* (the first delta), each with the order GaussLegendreOrder gives
// for its distance from the near-singularity at f* +- i delta.
template <typename Influence>
double GradedRowIntegral(const Panel& row, const Vec3& x, double length, Influence&& influence,
                         double tolerance) {
  const auto& c = row.corners;  // a0, a1, b1, b0: edge a0-b0, far end a1-b1
  const Vec3 m0 = 0.5 * (c[0] + c[3]), axis = 0.5 * (c[1] + c[2]) - m0;
  const double f_star = std::clamp((x - m0).dot(axis) / axis.squaredNorm(), 0.0, 1.0);
  const double delta = std::max(DistanceToPanel(row, x) / length, 1e-9);
  std::vector<double> breaks = {0.0, 1.0};
  if (f_star > 0.0 && f_star < 1.0) breaks.push_back(f_star);
  for (double h = delta; f_star + h < 1.0 || f_star - h > 0.0; h *= 2.0) {
    if (f_star + h < 1.0) breaks.push_back(f_star + h);
    if (f_star - h > 0.0) breaks.push_back(f_star - h);
  }
  std::sort(breaks.begin(), breaks.end());
  const auto& a0 = c[0], &a1 = c[1], &b1 = c[2], &b0 = c[3];
  double sum = 0.0;
  for (size_t q = 0; q + 1 < breaks.size(); ++q) {
    const double u = breaks[q], v = breaks[q + 1];
    const double gap = std::max({0.0, u - f_star, f_star - v});
    const int order = GaussLegendreOrder(std::hypot(gap, delta), v - u, tolerance);
    const GaussLegendre rule = GaussLegendre::OnUnitInterval(order);
    for (int j = 0; j < order; ++j) {
      const double f = u + (v - u) * rule.nodes[j];
      sum += (v - u) * rule.weights[j] *
             influence(Panel::FromCorners({a0, a0 + f * (a1 - a0), b0 + f * (b1 - b0), b0}));
    }
  }
  return sum;
}

}  // namespace

void Simulation::NewestRowColumns(const std::vector<Panel>& newest,
                                  const std::vector<Vec3>& collocation, Eigen::MatrixXd* u,
                                  Eigen::VectorXd* b) const {
  const int n = static_cast<int>(collocation.size());
  const int m = static_cast<int>(newest.size());
  // The newest row's doublet is linear along it, mu_edge at the edge and mu_previous at its far
  // end. Its influence at a point, with C(f) the influence of the part [0, f] of the row at unit
  // strength (f the fraction of its length), is by parts
  //   unit column  Int_0^1 (1 - f) dC = Int_0^1 C(f) df,
  //   known part   mu_previous Int_0^1 f dC = mu_previous (C(1) - Int_0^1 C(f) df).
  // C(f) is analytic in an ellipse about [0, 1] whose size the point's distance from the row
  // sets: away from the row Gauss-Legendre on the parts [0, f_j] reaches kTolerance with a few
  // points (GaussLegendreOrder; on issue 8's reference case about 5 evaluations a pair with
  // C(1), instead of 33). The parts are taken exactly, never as point doublets: a part is as
  // long as the row, and seen nearly edge-on (another blade's points in a rotor's disk plane, 8
  // row lengths away) its point doublet was 10 % off the exact value.
  // Near the row (a trailing-edge panel's points, a fraction of the row's length away) C(f)
  // varies sharply where the row's far end passes the point: there the midpoint rule on
  // `pieces` + 1 constant sub-rows (boundaries at (q + 1/2) / pieces, the first and last half as
  // long; sub-row q carries (1 - q/pieces) mu_edge + (q/pieces) mu_previous), the same integral
  // by parts. Its 32 sub-rows leave the lift of a 0.4-chord row beside 0.015-chord trailing-edge
  // panels 3.4e-4 off (6.4e-4 on a sheet); WakeOptions::newest_row_graded integrates it to 1e-7
  // on intervals graded towards the point (GradedRowIntegral), but is not yet the default: it
  // moves the rotors' blade-vortex encounters (a two-bladed rotor's forward-flight periodicity
  // at mu 0.2 went 8.8 -> 13.5 %; Caradonna-Tung hover stopped at step 129 without core growth).
  // A sheet with no older row (the first step of an impulsive start) keeps a constant row, the
  // concentrated starting vortex.
  constexpr double kTolerance = 1e-7;
  constexpr int kMaxPlainOrder = 16;  // with the graded rule: beyond it, graded
  constexpr double kExact = std::numeric_limits<double>::infinity();
  std::vector<bool> has_prev;
  const std::vector<double> prev = wake_.PreviousRowStrengths(&has_prev);
  const bool gauss = options_.wake.newest_row_gauss, graded = options_.wake.newest_row_graded;
  const int pieces = NewestRowPieces();
  std::vector<Panel> sub;
  if (!graded) {
    std::vector<double> breaks = {0.0};
    for (int q = 0; q < pieces; ++q) breaks.push_back((q + 0.5) / pieces);
    breaks.push_back(1.0);
    sub = wake_.NewestSubPanels(breaks);
  }
  std::vector<double> row_length(m, 0.0);
  for (int k = 0; k < m; ++k) {
    const auto& c = newest[k].corners;
    row_length[k] = std::max((c[1] - c[0]).norm(), (c[2] - c[3]).norm());
  }
  // Per pair: the plain rule's order, or 0 for the near rule.
  std::vector<int> order(static_cast<size_t>(n) * m, 0);
  std::vector<GaussLegendre> rules(std::max(kMaxPlainOrder, pieces) + 1);
  std::vector<std::vector<Panel>> parts(rules.size());  // [order][k * order + j]
  if (gauss) {
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < m; ++k) {
        if (!has_prev[k] || row_length[k] <= 0.0) continue;
        const int o = GaussLegendreOrder(DistanceToPanel(newest[k], collocation[i]),
                                         row_length[k], kTolerance);
        // The plain rule where it takes fewer points than the midpoint rule has sub-rows.
        if (graded ? o <= kMaxPlainOrder : o < pieces) order[static_cast<size_t>(i) * m + k] = o;
      }
    }
    for (int o : order) {
      if (o == 0 || !rules[o].nodes.empty()) continue;
      rules[o] = GaussLegendre::OnUnitInterval(o);
      parts[o] = wake_.NewestParts(rules[o].nodes);
    }
  }
#pragma omp parallel for schedule(dynamic, 8)
  for (int i = 0; i < n; ++i) {
    const bool neumann = system_.Neumann(i);
    const Vec3& normal = panels_inertial_[i].normal;
    auto influence = [&](const Panel& p) {
      return neumann ? normal.dot(DoubletVelocity(p, collocation[i]))
                     : DoubletPotential(p, collocation[i], kExact);
    };
    for (int k = 0; k < m; ++k) {
      if (!has_prev[k]) {
        (*u)(i, k) = RowInfluence(newest[k], i, collocation[i], normal);
        continue;
      }
      const int o = order[static_cast<size_t>(i) * m + k];
      if (o == 0 && !graded) {
        double unit = 0.0, known = 0.0;
        for (int q = 0; q <= pieces; ++q) {
          const double d = RowInfluence(sub[k * (pieces + 1) + q], i, collocation[i], normal);
          const double f = static_cast<double>(q) / pieces;
          unit += (1.0 - f) * d;
          known += f * prev[k] * d;
        }
        (*u)(i, k) = unit;
        (*b)(i) -= known;
        continue;
      }
      double integral = 0.0;
      if (o > 0) {
        for (int j = 0; j < o; ++j)
          integral += rules[o].weights[j] * influence(parts[o][static_cast<size_t>(k) * o + j]);
      } else {
        integral = GradedRowIntegral(newest[k], collocation[i], row_length[k], influence,
                                     kTolerance);
      }
      (*u)(i, k) = integral;
      (*b)(i) -= prev[k] * (influence(newest[k]) - integral);
    }
  }
}

std::unique_ptr<SurfaceProximity> Simulation::Proximity(std::vector<char>* treated) const {
  // A frozen wake is prescribed: it is left where the freestream takes it.
  if (!(options_.wake.surface_standoff > 0.0 && options_.wake.rollup)) return nullptr;
  treated->clear();
  for (size_t l = 0; l < wake_.sheets().size(); ++l) {
    const WakeSheet& sheet = wake_.sheets()[l];
    // A separation line on a thick body (a bevelled plate's leading edge) treats its newest row's
    // far end too: that row leaves the edge along the surface, and on the AR 1 plate delta at 20
    // deg its far end was inside the plate after the first step (a sheet's is kept off by
    // KeepOffSheets instead).
    const SheddingLine& line = mesh_.shedding_lines[l];
    const size_t first = line.separation && !system_.Neumann(line.upper_panels.at(0)) ? 1 : 2;
    for (size_t row = 0; row < sheet.node_rows.size(); ++row)
      treated->insert(treated->end(), sheet.node_rows[row].size(), row >= first);
  }
  std::vector<bool> thick(mesh_.PanelCount());
  for (int i = 0; i < mesh_.PanelCount(); ++i) thick[i] = !system_.Neumann(i);
  return std::make_unique<SurfaceProximity>(panels_inertial_, thick, panel_standoff_);
}

StepResult Simulation::Step() {
  StepResult r;
  const double dt = options_.time_step;
  ++step_;
  r.step = step_;
  r.time = step_ * dt;

  // 1. Motion.
  steady_ = false;
  PlaceBody(motion_.At(r.time));
  r.state = state_;

  // 2. Shed.
  for (int l = 0; l < static_cast<int>(mesh_.shedding_lines.size()); ++l) {
    wake_.Shed(l, EdgeNodes(l));
  }
  // A leading-edge sheet's newest row ends where the body has left its old edge: on an
  // impulsive start, on the wing. Its far end too is held off the sheet (KeepOffSheets).
  // The older rows were held off at the end of the last step, for the body where it is now.
  if (options_.wake.rollup && options_.wake.surface_standoff > 0.0 && !neumann_.empty() &&
      separates_) {
    std::vector<Vec3> shed = wake_.Nodes();
    KeepOffSheets(shed, r.time, &shed, 1);
    if (symmetry_ || cyclic_) Symmetrize(state_, &shed);
    wake_.SetNodes(shed);
  }

  // 3. Right-hand side.
  auto t0 = Clock::now();
  const int n = mesh_.PanelCount();
  // A rotor's far-wake cylinder (strength from the latest step) is felt by the body as an onset.
  // So, at the thick panels, are the wake rows they feel by velocity (WakeOptions::
  // potential_rows for other surfaces' wakes, own_potential_chords for their own).
  std::vector<Vec3> far_at_centroids = FarWakeOnBody(false);
  const std::vector<VelocityRows> velocity_rows = VelocityRowGroups();
  const std::vector<Vec3> old_rows = OldRowsOnBody(velocity_rows);
  if (!old_rows.empty()) {
    if (far_at_centroids.empty()) far_at_centroids.assign(old_rows.size(), Vec3::Zero());
    for (size_t i = 0; i < old_rows.size(); ++i) far_at_centroids[i] += old_rows[i];
  }
  sigma_ = Sources(frame_states_, far_at_centroids);
  Eigen::VectorXd b = -(system_.SourceProduct(sigma_));
  AddSheetOnset(frame_states_, &b, neumann_.empty() ? std::vector<Vec3>() : FarWakeOnBody(true));
  const std::vector<Vec3> collocation = CollocationPoints(true);
  AddFrozenWake(collocation, velocity_rows, &b);
  // The newest row's unit influences are matrix columns of the Kutta update, not a sum.
  const std::vector<Panel> newest = wake_.NewestPanels();
  const int m = static_cast<int>(newest.size());
  Eigen::MatrixXd u(n, m);
  NewestRowColumns(newest, collocation, &u, &b);
  auto t1 = Clock::now();
  r.timings.rhs = Seconds(t0, t1);

  // 4. Solve with the Kutta update.
  ApplyKuttaOffsets(frame_states_, u, &b);
  Eigen::VectorXd mu = system_.Solve(b, u, kutta_);
  r.linear_residual = system_.last_relative_residual();
  {
    if (symmetry_) symmetry_->ApplyToPanels(&mu);
    if (cyclic_) cyclic_->ApplyToPanels(&mu);
    std::vector<std::vector<double>> shed = KuttaDoublets(mu);
    if (symmetry_) symmetry_->ApplyToEdges(&shed);
    if (cyclic_) cyclic_->ApplyToEdges(&shed);
    for (int l = 0; l < static_cast<int>(shed.size()); ++l) {
      for (double w : shed[l]) r.max_bound_circulation = std::max(r.max_bound_circulation, std::abs(w));
      wake_.SetNewestStrengths(l, shed[l]);
    }
    wake_.PlaceNewestRowEnd(options_.wake.newest_row_fraction);
  }
  auto t2 = Clock::now();
  r.timings.solve = Seconds(t1, t2);

  if (!mu.allFinite()) {
    r.ok = false;
    r.message = "non-physical state at step " + std::to_string(step_) +
                ": the doublet solution is not finite (NaN or Inf)";
    return r;
  }

  // 5. Loads. The field of this solution is evaluated once, at the sheets' centroids (their
  // pressure jump) and, with rollup, at the wake nodes (step 7): nothing moves in between.
  mu_ = mu;
  std::vector<Vec3> nodes = wake_.Nodes();
  std::vector<Vec3> targets = SheetPoints();
  const size_t sheet_points = targets.size();
  // Nodes of rows 2 and older near the surface take their velocity off it (SurfaceProximity).
  std::vector<char> near_surface_rows;
  const std::unique_ptr<SurfaceProximity> proximity = Proximity(&near_surface_rows);
  // Empty unless a shedding line's wake edge follows a body path (a wing root on a fuselage).
  const std::vector<int> attached = AttachedEdgeNodes();
  auto on_attached_edge = [&](size_t i) { return !attached.empty() && attached[i] >= 0; };
  if (options_.wake.rollup) {
    const size_t first = targets.size();
    targets.insert(targets.end(), nodes.begin(), nodes.end());
    if (proximity) {
#pragma omp parallel for schedule(dynamic, 64)
      for (long i = 0; i < static_cast<long>(nodes.size()); ++i)
        if (near_surface_rows[i] || on_attached_edge(i))
          targets[first + i] = proximity->EvaluationPoint(nodes[i]);
    }
  }
  const auto t_field = Clock::now();
  const std::vector<Vec3> field = targets.empty() ? std::vector<Vec3>() : InducedVelocity(targets);
  const double field_seconds = Seconds(t_field, Clock::now());
  const std::vector<Vec3> onset = OnsetAtCentroids();
  std::vector<double> dmu_dt;
  loads_.Compute(onset, mu, mu_history_, dt, options_.reference.speed, NormalVelocities(onset),
                 SheetVelocities({field.data(), sheet_points}), &velocity_, &cp_, &dmu_dt,
                 far_at_centroids);
  ComputeSheetSides(onset, dmu_dt, dt);
  if (!CorrectForCompressibility(onset, &r)) return r;
  mu_history_.push_back(mu);
  if (mu_history_.size() > 3) mu_history_.erase(mu_history_.begin());
  IntegrateLoads(&r);
  r.wake_panels = wake_.PanelCount();
  auto t3 = Clock::now();
  r.timings.loads = Seconds(t2, t3) - field_seconds;

  // 6. Observers.
  if (!observers_.empty()) {
    const SimulationSnapshot snap = Snapshot();
    for (SimulationObserver* o : observers_) o->OnStep(snap);
  }

  // 7. Convect.
  std::vector<Vec3> vel;
  if (options_.wake.rollup) {
    vel.assign(field.begin() + static_cast<std::ptrdiff_t>(sheet_points), field.end());
  } else {
    vel.assign(nodes.size(), motion_.options().freestream_inertial);
  }
  for (size_t g = 0; g < rotating_.size(); ++g) {
    if (!rotating_[g].far_wake) continue;
    const double now = FarWakeGamma(rotating_[g], r);
    // What the body feels is relaxed over a revolution: fed back a step late at full strength,
    // the thrust-inflow loop oscillated (Caradonna-Tung, 1 revolution kept: CT changed sign).
    const double revolution = 2.0 * kPi / std::abs(frames_[rotating_[g].frame].omega);
    far_wake_gamma_[g] += std::min(1.0, dt / revolution) * (now - far_wake_gamma_[g]);
    const VortexCylinder far = FarWakeCylinder(rotating_[g], now);
    for (size_t i = 0; i < nodes.size(); ++i) vel[i] += far.Velocity(nodes[i]);
  }
  const double limit = options_.max_node_step_chords *
                       std::max(options_.reference.chord, 2.0 * max_body_speed_ * dt);
  for (size_t i = 0; i < nodes.size(); ++i) {
    const Vec3 dx = vel[i] * dt;
    if (!dx.allFinite() || dx.norm() > limit) {
      r.ok = false;
      std::ostringstream msg;
      msg << "non-physical state at step " << step_ << ": a wake node would move "
          << dx.norm() << " m in one step (limit " << limit << " m: "
          << options_.max_node_step_chords
          << " x the larger of the reference chord and twice the fastest body point's travel)";
      // Which node: its sheet, row (age in steps) and place, for the user to see what blew up.
      size_t first = 0;
      for (size_t l = 0; l < wake_.sheets().size(); ++l) {
        const WakeSheet& sheet = wake_.sheets()[l];
        const size_t count = sheet.node_rows.size() * (sheet.Edges() + 1);
        if (i < first + count) {
          const size_t row = (i - first) / (sheet.Edges() + 1);
          msg << "; node " << (i - first) % (sheet.Edges() + 1) << " of row " << row << " of the wake of '"
              << mesh_.shedding_lines[l].name << "', at (" << nodes[i].x() << ", " << nodes[i].y()
              << ", " << nodes[i].z() << ") m";
          break;
        }
        first += count;
      }
      r.message = msg.str();
      return r;
    }
    nodes[i] += dx;
  }
  // An attached edge's nodes stay on their body path (placed where the body will be) instead of
  // being pushed off the surface.
  std::vector<char> on_path(attached.empty() ? 0 : nodes.size(), 0);
  if (!attached.empty()) {
    const MotionState body_next = motion_.At(r.time + dt);
    for (size_t i = 0; i < nodes.size(); ++i) {
      if (attached[i] >= 0) on_path[i] = Attached(attached[i], body_next, &nodes[i]);
    }
  }
  if (proximity) {
#pragma omp parallel for schedule(dynamic, 64)
    for (long i = 0; i < static_cast<long>(nodes.size()); ++i)
      if (on_attached_edge(i) ? !on_path[i] : near_surface_rows[i] != 0)
        nodes[i] = proximity->PushedOut(nodes[i]);
    if (!neumann_.empty()) KeepOffSheets(wake_.Nodes(), r.time + dt, &nodes);
  }
  // Mirrored in the body axes where the next step finds the body.
  if (symmetry_ || cyclic_) Symmetrize(motion_.At(r.time + dt), &nodes);
  wake_.SetNodes(nodes);
  wake_.Age(dt);
  wake_.Truncate(MaxRowsPerLine());
  r.timings.rollup = Seconds(t3, Clock::now()) + field_seconds;
  return r;
}

std::vector<int> Simulation::AttachedEdgeNodes() const {
  std::vector<int> attached;
  const bool any = std::any_of(mesh_.shedding_lines.begin(), mesh_.shedding_lines.end(),
                               [](const SheddingLine& l) {
                                 return !l.start_path.empty() || !l.end_path.empty();
                               });
  if (!any) return attached;
  const int paths = 2 * static_cast<int>(mesh_.shedding_lines.size());
  for (size_t l = 0; l < wake_.sheets().size(); ++l) {
    const WakeSheet& sheet = wake_.sheets()[l];
    const SheddingLine& line = mesh_.shedding_lines[l];
    // A shedding base's column from the rim node a path ends on goes on with that path's edge
    // (behind the base, along body x from the node): there the tube's doublet jumps by about the
    // path sheet's root doublet (the side panels above and below the path, whose mu the rim's
    // Kutta condition sheds, differ by it), so that the two edges' vortices cancel where they lie
    // together. Left free, the tube's column and the sheet's root edge ran apart behind the base,
    // a vortex pair of the root's strength beside the body. The same for every row.
    std::vector<int> column_path(line.nodes.size(), -1);
    if (line.open_base) {
      for (size_t k = 0; k < line.nodes.size(); ++k) {
        const int path = PathEndingAt(line.nodes[k]);
        if (path >= 0) column_path[k] = path + paths;
      }
    }
    for (size_t row = 0; row < sheet.node_rows.size(); ++row) {
      const size_t count = sheet.node_rows[row].size();
      attached.insert(attached.end(), count, -1);
      // Row 0 too: it is on the edge now and will be the newest row's far end. Left free, that
      // root node went with the flow across the fuselage triangle between the root's two lines
      // at its TE point (the path's line bends away from the flow there), so that the triangle
      // straddled the sheet and its centroid read it from the wrong side (Cp -142 on 28 panels
      // around the gallery aircraft, -54 at 15 deg on 20).
      if (count == 0) continue;
      if (!line.start_path.empty()) attached[attached.size() - count] = 2 * static_cast<int>(l);
      if (!line.end_path.empty()) attached.back() = 2 * static_cast<int>(l) + 1;
      for (size_t k = 0; k < count && k < column_path.size(); ++k)
        if (column_path[k] >= 0) attached[attached.size() - count + k] = column_path[k];
    }
  }
  return attached;
}

int Simulation::PathEndingAt(int node) const {
  for (size_t l = 0; l < mesh_.shedding_lines.size(); ++l) {
    const SheddingLine& line = mesh_.shedding_lines[l];
    if (!line.start_path.empty() && line.start_path.back() == node) return 2 * static_cast<int>(l);
    if (!line.end_path.empty() && line.end_path.back() == node) return 2 * static_cast<int>(l) + 1;
  }
  return -1;
}

bool Simulation::Attached(int path, const MotionState& body, Vec3* x) const {
  const int paths = 2 * static_cast<int>(mesh_.shedding_lines.size());
  const bool behind_only = path >= paths;
  if (behind_only) path -= paths;
  const SheddingLine& line = mesh_.shedding_lines[path / 2];
  const std::vector<int>& chain = path % 2 == 0 ? line.start_path : line.end_path;
  if (chain.size() < 2) return false;
  // The nearest point of the chain, placed where the body will be; past its last node the edge goes
  // free.
  double best = std::numeric_limits<double>::max();
  Vec3 on = *x;
  bool past_end = behind_only;
  for (size_t k = 0; k + 1 < chain.size() && !behind_only; ++k) {
    const Vec3 a = body.ToInertial(mesh_.nodes_body[chain[k]]);
    const Vec3 b = body.ToInertial(mesh_.nodes_body[chain[k + 1]]);
    const Vec3 ab = b - a;
    const double t = ab.squaredNorm() > 0.0 ? (*x - a).dot(ab) / ab.squaredNorm() : 0.0;
    const Vec3 p = a + std::clamp(t, 0.0, 1.0) * ab;
    const double d = (*x - p).squaredNorm();
    if (d < best) {
      best = d;
      on = p;
      past_end = k + 2 == chain.size() && t > 1.0;
    }
  }
  if (past_end) {
    // Past the body the edge goes on downstream along the line through the chain's last node
    // parallel to the body's x axis, instead of as two free root edges that would cross behind
    // the tail and brush its panels (at every step's convection, a see-saw of the body's lift):
    // - from a pointed tail on the plane of symmetry, that line is where the port and starboard
    //   root edges meet, so that the two wake halves join into one sheet whose root vortices
    //   cancel; left free to move in that plane, the joined edge's rows passed the tail tip's
    //   small panels at a different height every step (AR 6 wing-body on 12 x 12 panels, 24
    //   round: the fuselage's CL see-sawed by 5 % at step 87, now 2.4e-4 of CL at most);
    // - from the edge of a flat base (an exhaust), as the boundary of the jet or the dead-air
    //   region behind the base would carry it.
    const Vec3& end = mesh_.nodes_body[chain.back()];
    Vec3 x_body = body.body_to_inertial.transpose() * (*x - body.origin_inertial);
    x_body.x() = std::max(x_body.x(), end.x());  // never ahead of the path's end (into the body)
    x_body.y() = end.y();
    x_body.z() = end.z();
    *x = body.ToInertial(x_body);
    return true;
  }
  *x = on;
  return true;
}

void Simulation::Symmetrize(const MotionState& body, std::vector<Vec3>* nodes) const {
  // No roll or yaw: the body's plane y = 0 stays one plane, and its mirror images stay mirror
  // images in the inertial frame.
  // A rotor on a still body: the hub axis stays one axis in the body frame.
  for (Vec3& x : *nodes) x = body.body_to_inertial.transpose() * (x - body.origin_inertial);
  if (symmetry_) symmetry_->Apply(wake_, nodes);
  if (cyclic_) cyclic_->Apply(wake_, nodes);
  for (Vec3& x : *nodes) x = body.ToInertial(x);
}

void Simulation::KeepOffSheets(const std::vector<Vec3>& before, double t_next,
                               std::vector<Vec3>* after, int last_row) const {
  // The nodes of rows 1 to last_row take part (row 0 is on the edge); those of a separation
  // line's sheet are also kept a standoff off the sheet (see below).
  std::vector<char> off_edge, separated;
  for (size_t l = 0; l < wake_.sheets().size(); ++l) {
    const WakeSheet& sheet = wake_.sheets()[l];
    for (size_t row = 0; row < sheet.node_rows.size(); ++row) {
      const bool in = row >= 1 && static_cast<int>(row) <= last_row;
      off_edge.insert(off_edge.end(), sheet.node_rows[row].size(), in);
      separated.insert(separated.end(), sheet.node_rows[row].size(),
                       in && mesh_.shedding_lines[l].separation);
    }
  }
  // A crossing is relative to the sheet, which moves during the step: each frame's sheets are
  // tested in that frame, from the node's place relative to them now to its place relative to
  // them at t_next (the motion is prescribed).
  const std::vector<MotionState> next = FrameStates(motion_.At(t_next));
  for (size_t f = 0; f < frames_.size(); ++f) {
    std::vector<Panel> panels;
    std::vector<double> standoff;
    for (int i = 0; i < mesh_.PanelCount(); ++i) {
      if (system_.Neumann(i) && panel_frame_[i] == static_cast<int>(f)) {
        panels.push_back(panels_body_[i]);
        standoff.push_back(panel_standoff_[i]);
      }
    }
    if (panels.empty()) continue;
    const SurfaceProximity sheets(panels, std::vector<bool>(panels.size(), false), standoff);
    const MotionState& now = frame_states_[f];
    const MotionState& then = next[f];
#pragma omp parallel for schedule(dynamic, 64)
    for (long i = 0; i < static_cast<long>(after->size()); ++i) {
      if (!off_edge[i]) continue;
      const Vec3 from = now.body_to_inertial.transpose() * (before[i] - now.origin_inertial);
      const Vec3 to = then.body_to_inertial.transpose() * ((*after)[i] - then.origin_inertial);
      int moved = 0;
      Vec3 kept = sheets.KeptOnSide(from, to, &moved);
      // A leading-edge sheet leaves the edge over the wing, and at low alpha its first rows would
      // lie on it: the LE panels' tangency points then see them (uncored, as the Kutta condition
      // needs) at a few mm, and the solution see-saws until a node is flung off (AR 1 delta at
      // 5 deg, step 17). Held a standoff off the sheet, the rows stay clear of them.
      if (separated[i]) kept = sheets.KeptOff(kept, &moved);
      if (moved) (*after)[i] = then.ToInertial(kept);
    }
  }
}

StepResult Simulation::SolveSteady(double t, double wake_length) {
  if (relative_motion_) {
    throw std::invalid_argument(
        "simulation: no steady solution while components move relative to each other");
  }
  StepResult r;
  r.time = t;
  const MotionState state = motion_.At(t);
  r.state = state;
  if (wake_length <= 0.0) wake_length = 200.0 * options_.reference.span;
  const int n = mesh_.PanelCount();
  // Without relative motion every panel is in one frame, the one the matrix is built in.
  const std::vector<MotionState> frames = FrameStates(state);
  const MotionState& mesh_state = frames[panel_frame_.empty() ? 0 : panel_frame_[0]];
  const Eigen::VectorXd sigma = Sources(frames);
  std::vector<Panel> trailing;
  for (const SheddingLine& line : mesh_.shedding_lines) {
    std::vector<Vec3> far(line.nodes.size());
    for (size_t k = 0; k < line.nodes.size(); ++k) {
      const Vec3& x = mesh_.nodes_body[line.nodes[k]];
      far[k] = x + wake_length * mesh_state.OnsetVelocity(x).normalized();
    }
    for (size_t k = 0; k + 1 < line.nodes.size(); ++k) {
      trailing.push_back(Panel::FromCorners({mesh_.nodes_body[line.nodes[k]], far[k], far[k + 1],
                                             mesh_.nodes_body[line.nodes[k + 1]]}));
    }
  }
  const int m = static_cast<int>(trailing.size());
  Eigen::MatrixXd u(n, m);
  const std::vector<Vec3> collocation = CollocationPoints(false);
#pragma omp parallel for schedule(dynamic, 8)
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < m; ++k)
      u(i, k) = RowInfluence(trailing[k], i, collocation[i], panels_body_[i].normal);
  }
  Eigen::VectorXd b = -(system_.SourceProduct(sigma));
  AddSheetOnset(frames, &b);
  ApplyKuttaOffsets(frames, u, &b);
  mu_ = system_.Solve(b, u, kutta_);
  sigma_ = sigma;
  r.linear_residual = system_.last_relative_residual();
  // The field of this solution: the body placed at t and the trailing panels, in inertial axes.
  PlaceBody(state);
  {
    std::vector<WakeSheet> sheets;
    const std::vector<std::vector<double>> shed = KuttaDoublets(mu_);
    for (size_t l = 0; l < mesh_.shedding_lines.size(); ++l) {
      const SheddingLine& line = mesh_.shedding_lines[l];
      WakeSheet sheet;
      sheet.node_rows.resize(2);
      for (size_t k = 0; k < line.nodes.size(); ++k) {
        const Vec3& x = mesh_.nodes_body[line.nodes[k]];
        sheet.node_rows[0].push_back(mesh_state.ToInertial(x));
        sheet.node_rows[1].push_back(
            mesh_state.ToInertial(x + wake_length * mesh_state.OnsetVelocity(x).normalized()));
      }
      sheet.mu.push_back(shed[l]);
      sheet.age.push_back(0.0);
      sheets.push_back(std::move(sheet));
    }
    steady_wake_.SetSheets(std::move(sheets), EdgesPerLine());
    steady_ = true;
  }
  const std::vector<Vec3> at_sheets =
      neumann_.empty() ? std::vector<Vec3>() : InducedVelocity(SheetPoints());
  const std::vector<Vec3> onset = OnsetAtCentroids();
  loads_.Compute(onset, mu_, {}, 0.0, options_.reference.speed, NormalVelocities(onset),
                 SheetVelocities(at_sheets), &velocity_, &cp_);
  ComputeSheetSides(onset, {}, 0.0);
  if (!CorrectForCompressibility(onset, &r)) return r;
  IntegrateLoads(&r);
  return r;
}

Eigen::VectorXd Simulation::Sources(const std::vector<MotionState>& frames,
                                    const std::vector<Vec3>& external) const {
  // Eq. 14 with transpiration (Eq. 11b): sigma = n.v_onset - v_N, v_N outward. A sheet carries
  // none: its tangency (and transpiration) is its Neumann row (AddSheetOnset).
  Eigen::VectorXd sigma(mesh_.PanelCount());
  for (int i = 0; i < mesh_.PanelCount(); ++i) {
    const Panel& p = panels_body_[i];
    const double vn = mesh_.transpiration.empty() ? 0.0 : mesh_.transpiration[i];
    Vec3 onset = frames[panel_frame_[i]].OnsetVelocity(p.centroid);
    if (!external.empty()) onset += external[i];
    // An open base's panel passes the onset through (no source), unless a patch is on it.
    const bool open = !open_panel_.empty() && open_panel_[i] && vn == 0.0;
    sigma(i) = system_.Neumann(i) || open ? 0.0 : p.normal.dot(onset) - vn;
  }
  return sigma;
}

std::vector<double> Simulation::NormalVelocities(const std::vector<Vec3>& onset) const {
  if (open_panel_.empty()) return mesh_.transpiration;
  std::vector<double> vn = mesh_.transpiration;
  vn.resize(mesh_.PanelCount(), 0.0);
  for (int i = 0; i < mesh_.PanelCount(); ++i)
    if (open_panel_[i] && vn[i] == 0.0) vn[i] = panels_body_[i].normal.dot(onset[i]);
  return vn;
}

void Simulation::ApplyKuttaOffsets(const std::vector<MotionState>& frames, const Eigen::MatrixXd& u,
                                   Eigen::VectorXd* b) {
  // An open base's rim (SheddingLine::open_base): the region behind the base moves with the body
  // across its axis, so its perturbation potential is -v_perp . r there (r from the base centre,
  // across the axis), and the shed doublet, the jump from the outer potential mu_upper to it, is
  // mu_upper + v_perp . r. With w = T mu + c in D mu + U w = b: D mu + U T mu = b - U c.
  bool any = false;
  size_t at = 0;
  for (size_t l = 0; l < mesh_.shedding_lines.size(); ++l) {
    const SheddingLine& line = mesh_.shedding_lines[l];
    if (!line.open_base) {
      at += line.upper_panels.size();
      continue;
    }
    any = true;
    const Vec3& n = open_base_axis_[l].normal;
    for (size_t k = 0; k < line.upper_panels.size(); ++k, ++at) {
      const Vec3 mid = 0.5 * (mesh_.nodes_body[line.nodes[k]] + mesh_.nodes_body[line.nodes[k + 1]]);
      const Vec3 onset = frames[panel_frame_[line.upper_panels[k]]].OnsetVelocity(mid);
      Vec3 r = mid - open_base_axis_[l].centre;
      r -= r.dot(n) * n;
      kutta_offset_[at] = (onset - onset.dot(n) * n).dot(r);
    }
  }
  if (!any) return;
  const Eigen::Map<const Eigen::VectorXd> c(kutta_offset_.data(),
                                            static_cast<Eigen::Index>(kutta_offset_.size()));
  *b -= u * c;
}

void Simulation::AddSheetOnset(const std::vector<MotionState>& frames, Eigen::VectorXd* b,
                               const std::vector<Vec3>& external) const {
  for (int i : neumann_) {
    const Panel& p = panels_body_[i];
    const double vn = mesh_.transpiration.empty() ? 0.0 : mesh_.transpiration[i];
    const MotionState& state = frames[panel_frame_[i]];
    Vec3 onset = state.OnsetVelocity(lattice_.collocation_body(i));
    if (!external.empty()) onset += external[i];
    (*b)(i) += vn - p.normal.dot(onset);
  }
}

void Simulation::FindPanelMeanPotential() {
  panel_mean_potential_.clear();
  // The body a path runs on: the component with a panel at each of its nodes, other than the
  // line's own (a path shares its first node with the wing's root, and may run beside another
  // wing's junction).
  std::vector<std::vector<int>> node_components(mesh_.NodeCount());
  for (int i = 0; i < mesh_.PanelCount(); ++i) {
    const int c = mesh_.ComponentOf(i);
    for (int id : mesh_.panels[i]) {
      std::vector<int>& at = node_components[id];
      if (std::find(at.begin(), at.end(), c) == at.end()) at.push_back(c);
    }
  }
  std::vector<char> body(mesh_.components.size(), 0);
  bool any = false;
  for (const SheddingLine& l : mesh_.shedding_lines) {
    for (const std::vector<int>* path : {&l.start_path, &l.end_path}) {
      if (path->empty()) continue;
      for (int c : node_components[path->front()]) {
        const bool on_every_node =
            std::all_of(path->begin(), path->end(), [&](int id) {
              const std::vector<int>& at = node_components[id];
              return std::find(at.begin(), at.end(), c) != at.end();
            });
        if (on_every_node && c != mesh_.ComponentOf(l.upper_panels.at(0))) body[c] = 1, any = true;
      }
    }
  }
  if (!any) return;  // empty: no panel takes the mean
  panel_mean_potential_.resize(mesh_.PanelCount());
  for (int i = 0; i < mesh_.PanelCount(); ++i)
    panel_mean_potential_[i] = body[mesh_.ComponentOf(i)] && !system_.Neumann(i);
}

std::vector<char> Simulation::PanelsNearTheWake(const std::vector<char>& candidates,
                                                double diameters) const {
  std::vector<char> near(mesh_.PanelCount(), 0);
  // The wake's nodes sorted along inertial x: each panel looks only at the slab within its reach.
  std::vector<Vec3> nodes = wake_.Nodes();
  if (nodes.empty()) return near;
  std::sort(nodes.begin(), nodes.end(), [](const Vec3& a, const Vec3& b) { return a.x() < b.x(); });
#pragma omp parallel for schedule(dynamic, 16)
  for (int i = 0; i < mesh_.PanelCount(); ++i) {
    if (!candidates[i]) continue;
    const Panel& p = panels_inertial_[i];
    const double reach = diameters * p.diameter;
    auto it = std::lower_bound(nodes.begin(), nodes.end(), p.centroid.x() - reach,
                               [](const Vec3& a, double x) { return a.x() < x; });
    for (; it != nodes.end() && it->x() <= p.centroid.x() + reach; ++it) {
      if ((*it - p.centroid).squaredNorm() <= reach * reach) {
        near[i] = 1;
        break;
      }
    }
  }
  return near;
}

void Simulation::AddFrozenWake(const std::vector<Vec3>& collocation,
                               const std::vector<VelocityRows>& groups, Eigen::VectorXd* b) const {
  // Dirichlet rows: the frozen rows' doublet potential, surface by surface when some rows are
  // felt by velocity instead (WakeOptions::potential_rows, OldRowsOnBody); with no such surface,
  // every thick panel feels every row.
  // A panel of a body that root edges run along feels the panel mean (junction_potential_points)
  // where a wake node lies within two of its diameters; further off the mean is the centroid's
  // value to O(h^2), and the mean costs n^2 evaluations.
  const int n = options_.wake.junction_potential_points;
  const std::vector<char> mean = n > 1 && !panel_mean_potential_.empty()
                                     ? PanelsNearTheWake(panel_mean_potential_, 2.0)
                                     : std::vector<char>();
  auto add_potential = [&](const std::vector<int>& panels, const std::vector<int>& end_rows) {
    std::vector<Vec3> inside;
    std::vector<int> points;  // per panel
    for (int i : panels) {
      if (mean.empty() || !mean[i]) {
        inside.push_back(collocation[i]);
        points.push_back(1);
        continue;
      }
      const std::array<Vec3, 4>& c = panels_inertial_[i].corners;
      const Vec3 offset = collocation[i] - panels_inertial_[i].centroid;
      for (int a = 0; a < n; ++a) {
        for (int e = 0; e < n; ++e) {
          const double u = (a + 0.5) / n, v = (e + 0.5) / n;
          inside.push_back((1 - u) * (1 - v) * c[0] + u * (1 - v) * c[1] + u * v * c[2] +
                           (1 - u) * v * c[3] + offset);
        }
      }
      points.push_back(n * n);
    }
    std::vector<Panel> frozen;
    std::vector<double> frozen_mu;
    wake_.PanelsFrom(1, &frozen, &frozen_mu, end_rows);
    PotentialSources frozen_wake;
    frozen_wake.doublet_panels = {frozen, frozen_mu};
    const std::vector<double> phi = influence_->Potential(frozen_wake, inside);
    size_t k = 0;
    for (size_t r = 0; r < panels.size(); ++r) {
      double sum = 0.0;
      for (int p = 0; p < points[r]; ++p) sum += phi[k++];
      (*b)(panels[r]) -= sum / points[r];
    }
  };
  if (groups.empty() && !dirichlet_.empty()) add_potential(dirichlet_, {});
  for (const VelocityRows& g : groups) add_potential(g.panels, g.first_rows);
  // Neumann rows: the frozen rows' normal velocity. The frozen rows start a row behind the edge,
  // so the cores (which the body rings do not have) only regularise wake passing close by.
  if (neumann_.empty()) return;
  const std::vector<VortexSegment> segments = wake_.Segments(1, WakeCore());
  if (segments.empty()) return;
  std::vector<Vec3> on_sheet;
  for (int i : neumann_) on_sheet.push_back(collocation[i]);
  VelocitySources frozen_wake;
  frozen_wake.vortices = {segments, options_.wake.core_radius};
  const std::vector<Vec3> v = influence_->Velocity(frozen_wake, on_sheet);
  for (size_t r = 0; r < neumann_.size(); ++r)
    (*b)(neumann_[r]) -= panels_inertial_[neumann_[r]].normal.dot(v[r]);
}

std::vector<Vec3> Simulation::CollocationPoints(bool inertial) const {
  std::vector<Vec3> x(mesh_.PanelCount());
  for (int i = 0; i < mesh_.PanelCount(); ++i) {
    if (!system_.Neumann(i)) {
      x[i] = (inertial ? panels_inertial_ : panels_body_)[i].centroid;
    } else {
      x[i] = inertial ? PanelState(i).ToInertial(lattice_.collocation_body(i))
                      : lattice_.collocation_body(i);
    }
  }
  return x;
}

double Simulation::RowInfluence(const Panel& wake_panel, int row, const Vec3& x,
                                const Vec3& normal) const {
  // A Neumann row sees the normal velocity of the wake panel's vortex ring without a core, as it
  // sees the body's rings: the newest row's first segment lies on the sheet's trailing edge and
  // must cancel the edge panel's own segment there exactly.
  if (system_.Neumann(row)) return normal.dot(DoubletVelocity(wake_panel, x));
  return DoubletPotential(wake_panel, x, options_.far_field_factor);
}

std::vector<Vec3> Simulation::SheetPoints() const {
  std::vector<Vec3> x;
  for (int i : neumann_) x.push_back(panels_inertial_[i].centroid);
  return x;
}

std::vector<Vec3> Simulation::SheetVelocities(std::span<const Vec3> v) const {
  // The mean of the two sides' velocities at a sheet centroid: what the whole field (freestream,
  // body, wake) induces there, relative to the body. A flat panel's own ring adds a normal
  // velocity only, so the tangential part is that of everything else.
  std::vector<Vec3> out;
  if (neumann_.empty()) return out;
  out.assign(mesh_.PanelCount(), Vec3::Zero());
  const Vec3& freestream = motion_.options().freestream_inertial;
  for (size_t r = 0; r < neumann_.size(); ++r) {
    const int i = neumann_[r];
    const MotionState& state = PanelState(i);
    const Mat3 to_frame = state.body_to_inertial.transpose();
    out[i] = to_frame * (v[r] - freestream) + state.OnsetVelocity(panels_body_[i].centroid);
  }
  return out;
}

std::vector<double> Simulation::SheetPotentials() const {
  std::vector<Vec3> x;
  x.reserve(2 * neumann_.size());
  for (int i : neumann_) {
    const Panel& p = panels_inertial_[i];
    const Vec3 hair = 1e-6 * p.diameter * p.normal;
    x.push_back(p.centroid + hair);
    x.push_back(p.centroid - hair);
  }
  const std::vector<double> phi = x.empty() ? std::vector<double>() : PerturbationPotential(x);
  std::vector<double> mean(neumann_.size());
  for (size_t r = 0; r < mean.size(); ++r) mean[r] = 0.5 * (phi[2 * r] + phi[2 * r + 1]);
  return mean;
}

void Simulation::ComputeSheetSides(const std::vector<Vec3>& onset,
                                   const std::vector<double>& dmu_dt, double dt) {
  if (neumann_.empty()) return;
  const std::vector<double> phi = SheetPotentials();
  std::vector<double> dphi_dt(mesh_.PanelCount(), 0.0);
  if (dt > 0.0) {
    // Following the panel, as dmu/dt: newest first, zero before the start.
    const int earlier = static_cast<int>(std::min<size_t>(sheet_phi_history_.size(), 3));
    for (size_t r = 0; r < neumann_.size(); ++r) {
      double samples[4] = {phi[r], 0.0, 0.0, 0.0};
      for (int k = 0; k < earlier; ++k)
        samples[k + 1] = sheet_phi_history_[sheet_phi_history_.size() - 1 - k][r];
      dphi_dt[neumann_[r]] = BackwardDerivative(samples, std::max(earlier, 1), 3, dt);
    }
    sheet_phi_history_.push_back(phi);
    if (sheet_phi_history_.size() > 3) sheet_phi_history_.erase(sheet_phi_history_.begin());
  }
  loads_.SheetSides(onset, mu_, velocity_, cp_, dmu_dt, dphi_dt, options_.reference.speed,
                    &cp_upper_, &cp_lower_);
}

void Simulation::IntegrateLoads(StepResult* r) {
  const std::vector<Panel>* placed = moving_frames_ ? &panels_in_body_ : nullptr;
  total_ = loads_.Integrate(state_, cp_, options_.reference, 0, -1, placed);
  r->total = total_;
  for (const Component& c : mesh_.components) {
    r->components.push_back(
        loads_.Integrate(state_, cp_, options_.reference, c.first_panel, c.panel_count, placed));
  }
  // The Trefftz plane assumes a wake trailing straight downstream: not a rotor's, nor a
  // leading-edge sheet rolling over the wing.
  if (moving_frames_ || separates_) {
    r->trefftz = TrefftzLoads();
    return;
  }
  r->trefftz = TrefftzPlaneLoads(mesh_, panels_body_, KuttaDoublets(mu_),
                                 state_.OnsetVelocity(options_.reference.point_body),
                                 options_.reference);
}

SimulationState Simulation::State() const {
  SimulationState s;
  s.step = step_;
  s.time_step = options_.time_step;
  s.motion = state_;
  s.wake = wake_.sheets();
  s.mu_history = mu_history_;
  s.mu = mu_;
  s.sigma = sigma_;
  s.cp = cp_;
  s.cp_upper = cp_upper_;
  s.cp_lower = cp_lower_;
  s.sheet_phi_history = sheet_phi_history_;
  s.velocity_body = velocity_;
  s.total = total_;
  if (steady_) s.steady_wake = steady_wake_.sheets();
  s.far_wake_gamma = far_wake_gamma_;
  return s;
}

void Simulation::Restore(const SimulationState& s) {
  auto fail = [](const std::string& m) { throw std::invalid_argument("simulation: restore: " + m); };
  const long n = mesh_.PanelCount();
  if (s.step < 0) fail("negative step");
  if (s.time_step != options_.time_step) {
    fail("the state was advanced with time step " + std::to_string(s.time_step) + " s, this run has " +
         std::to_string(options_.time_step) + " s");
  }
  if (s.mu.size() != n || s.sigma.size() != n) fail("mu and sigma need one value per panel");
  if (s.mu_history.size() > 3) fail("at most three previous doublet solutions");
  for (const Eigen::VectorXd& m : s.mu_history)
    if (m.size() != n) fail("a previous doublet solution needs one value per panel");
  if (!s.cp.empty() && static_cast<long>(s.cp.size()) != n) fail("cp needs one value per panel");
  if (!s.velocity_body.empty() && static_cast<long>(s.velocity_body.size()) != n)
    fail("velocity_body needs one value per panel");
  if (s.cp_upper.size() != s.cp_lower.size() ||
      (!s.cp_upper.empty() && static_cast<long>(s.cp_upper.size()) != n))
    fail("cp_upper and cp_lower need one value per panel each");
  if (s.sheet_phi_history.size() > 3) fail("at most three previous sheet potentials");
  for (const std::vector<double>& h : s.sheet_phi_history)
    if (h.size() != neumann_.size()) fail("a previous sheet potential needs one value per sheet panel");
  if (!s.far_wake_gamma.empty() && s.far_wake_gamma.size() != rotating_.size())
    fail("far_wake_gamma needs one value per rotor");
  // Sheets that do not fit the mesh throw here, before anything is changed.
  const int lines = static_cast<int>(mesh_.shedding_lines.size());
  Wake wake(lines), steady_wake(lines);
  wake.SetSheets(s.wake, EdgesPerLine());
  if (!s.steady_wake.empty()) steady_wake.SetSheets(s.steady_wake, EdgesPerLine());
  wake_ = std::move(wake);
  steady_wake_ = std::move(steady_wake);
  steady_ = !s.steady_wake.empty();
  step_ = s.step;
  PlaceBody(s.motion);
  mu_history_ = s.mu_history;
  mu_ = s.mu;
  sigma_ = s.sigma;
  cp_ = s.cp;
  cp_upper_ = s.cp_upper;
  cp_lower_ = s.cp_lower;
  sheet_phi_history_ = s.sheet_phi_history;
  velocity_ = s.velocity_body;
  total_ = s.total;
  far_wake_gamma_ = s.far_wake_gamma.empty() ? std::vector<double>(rotating_.size(), 0.0)
                                             : s.far_wake_gamma;
}

SimulationSummary Simulation::Run(const std::function<void(const StepResult&)>& on_step) {
  SimulationSummary s;
  const auto start = Clock::now();
  s.panels = mesh_.PanelCount();
  for (int i = 0; i < options_.steps; ++i) {
    StepResult r = Step();
    s.max_linear_residual = std::max(s.max_linear_residual, r.linear_residual);
    if (!r.ok) {
      s.termination = Termination::kNonPhysical;
      s.message = r.message;
      s.last = r;
      break;
    }
    s.steps = r.step;
    s.last = r;
    if (on_step) on_step(r);
  }
  s.wake_panels = wake_.PanelCount();
  s.wall_time = Seconds(start, Clock::now());
  for (SimulationObserver* o : observers_) o->OnFinish(s);
  return s;
}

std::vector<SectionLoad> Simulation::SectionLoads() const {
  return loads_.Sections(ComponentStates(), cp_, options_.reference);
}

std::vector<SpanwiseCut> Simulation::Spanwise(double x_station) const {
  std::vector<SpanwiseCut> out;
  const std::vector<double>& upper = cp_upper_.empty() ? cp_ : cp_upper_;
  const std::vector<double>& lower = cp_lower_.empty() ? cp_ : cp_lower_;
  for (int c = 0; c < static_cast<int>(mesh_.components.size()); ++c) {
    SpanwiseCut cut = CutAcrossSpan(mesh_, panels_body_, upper, lower, c, x_station);
    if (!cut.points.empty()) out.push_back(std::move(cut));
  }
  return out;
}

std::vector<ChordwiseCut> Simulation::Chordwise(const std::vector<double>& stations) const {
  return loads_.Chordwise(cp_, stations);
}

SimulationSnapshot Simulation::Snapshot() const {
  SimulationSnapshot s;
  s.step = step_;
  s.time = state_.time;
  s.state = state_;
  s.body_nodes_inertial = nodes_inertial_;
  s.body_panels = mesh_.panels;
  s.panel_component.assign(mesh_.PanelCount(), 0);
  s.panel_sheet.assign(mesh_.PanelCount(), 0);
  for (int i : neumann_) s.panel_sheet[i] = 1;
  for (int c = 0; c < static_cast<int>(mesh_.components.size()); ++c) {
    const Component& comp = mesh_.components[c];
    for (int p = comp.first_panel; p < comp.first_panel + comp.panel_count; ++p) s.panel_component[p] = c;
  }
  s.mu.assign(mu_.data(), mu_.data() + mu_.size());
  s.sigma.assign(sigma_.data(), sigma_.data() + sigma_.size());
  s.cp = cp_;
  s.cp_upper = cp_upper_;
  s.cp_lower = cp_lower_;
  s.transpiration = open_panel_.empty() ? mesh_.transpiration : NormalVelocities(OnsetAtCentroids());
  auto rotation = [&](size_t i) -> const Mat3& { return frame_states_[panel_frame_[i]].body_to_inertial; };
  for (size_t i = 0; i < velocity_.size(); ++i) s.velocity_inertial.push_back(rotation(i) * velocity_[i]);
  for (size_t i = 0; i < panels_body_.size(); ++i)
    s.normal_inertial.push_back(rotation(i) * panels_body_[i].normal);
  for (const WakeSheet& sheet : wake_.sheets()) {
    const int base = static_cast<int>(s.wake_nodes_inertial.size());
    const int cols = sheet.Edges() + 1;
    for (const auto& row : sheet.node_rows)
      s.wake_nodes_inertial.insert(s.wake_nodes_inertial.end(), row.begin(), row.end());
    for (int r = 0; r < sheet.PanelRows(); ++r) {
      for (int k = 0; k < sheet.Edges(); ++k) {
        const int a = base + r * cols + k;
        s.wake_panels.push_back({a, a + cols, a + cols + 1, a + 1});
        s.wake_mu.push_back(sheet.mu[r][k]);
        s.wake_age.push_back(sheet.age[r]);
      }
    }
  }
  s.coefficients = total_;
  return s;
}

}  // namespace upanel
