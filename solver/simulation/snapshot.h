// SimulationSnapshot: a plain copy of one step's state in the inertial frame, handed to
// observers (the renderer, writers) so that they need not know the solver's internals and the
// solver need not know VTK. SimulationObserver is the subscription interface: Simulation calls
// OnStep after each step's loads and, from Run(), OnFinish once when the run ends (completed or
// stopped), so an observer can finish its files (a movie, a closing collection) without the caller
// knowing its type.
#pragma once

#include <array>
#include <vector>

#include "solver/geometry/vec.h"
#include "solver/kinematics/motion.h"
#include "solver/loads/coefficients.h"

namespace upanel {

struct SimulationSnapshot {
  int step = 0;
  double time = 0.0;                                 // [s]
  MotionState state;
  // Body: inertial node positions and the mesh's quads (indices into nodes), per-panel values.
  std::vector<Vec3> body_nodes_inertial;
  std::vector<std::array<int, 4>> body_panels;
  std::vector<int> panel_component;
  std::vector<int> panel_sheet;                      // 1 on a thin sheet, whose cp is dCp
  std::vector<double> mu, sigma, cp;                 // mu, sigma [m^2/s, m/s]
  // Each side's Cp of a sheet panel (a thick panel's cp on both); empty without sheets.
  std::vector<double> cp_upper, cp_lower;
  // Transpiration (Eq. 11b): each panel's prescribed outward normal velocity [m/s], zero off
  // the patches; empty when the case has none.
  std::vector<double> transpiration;
  std::vector<Vec3> velocity_inertial;               // surface velocity relative to the body,
                                                     // expressed in inertial axes [m/s]
  std::vector<Vec3> normal_inertial;
  // Wake: nodes, quads and per-panel doublet strength and age.
  std::vector<Vec3> wake_nodes_inertial;
  std::vector<std::array<int, 4>> wake_panels;
  std::vector<double> wake_mu, wake_age;             // [m^2/s], [s]
  Coefficients coefficients;
};

struct SimulationSummary;  // solver/simulation/simulation.h

class SimulationObserver {
 public:
  virtual ~SimulationObserver() = default;
  virtual void OnStep(const SimulationSnapshot& snapshot) = 0;
  virtual void OnFinish(const SimulationSummary& /*summary*/) {}
};

}  // namespace upanel
