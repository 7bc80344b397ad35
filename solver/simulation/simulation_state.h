// SimulationState: everything Simulation::Step() reads that is not fixed by the mesh, the motion
// and the options, so that a run can be copied, stored and continued. Made by Simulation::State();
// Simulation(mesh, motion, options, state) or Simulation::Restore(state) continues from it, and the
// continued run is bit-identical to one that never stopped, as long as mesh, motion and options
// are the ones the state was made with (the time step is checked; the rest is the caller's part).
//
// What is not here is rebuilt from it: the body's inertial nodes and panels from `motion`
// (Step() rebuilds them from the motion anyway); the factored body matrices from the mesh.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "solver/geometry/vec.h"
#include "solver/kinematics/motion.h"
#include "solver/loads/coefficients.h"
#include "solver/wake/wake.h"

namespace upanel {

struct SimulationState {
  int step = 0;                       // steps taken; the next Step() solves at (step + 1) dt
  double time_step = 0.0;             // [s], the resolved time step the state was advanced with
  MotionState motion;                 // body placement of the latest solution
  std::vector<WakeSheet> wake;        // one sheet per shedding line, inertial [m], mu [m^2/s]
  // The previous one to three steps' body doublets, newest last, for dmu/dt (Eq. 19).
  std::vector<Eigen::VectorXd> mu_history;
  // The latest solution (of Step() or of SolveSteady()).
  Eigen::VectorXd mu, sigma;          // [m^2/s], [m/s]
  std::vector<double> cp;
  // Each side's Cp on sheets (empty without sheets), and the mean potential at the sheets'
  // centroids of the previous one to three steps, newest last, for its rate.
  std::vector<double> cp_upper, cp_lower;
  std::vector<std::vector<double>> sheet_phi_history;
  std::vector<Vec3> velocity_body;    // surface velocity relative to the body, body axes [m/s]
  Coefficients total;
  // When the latest solution is SolveSteady's: its straight trailing wake (one panel row per
  // line, inertial), which the field queries use instead of `wake`; empty after a Step().
  std::vector<WakeSheet> steady_wake;
  // Per rotor with a far-wake closure (WakeOptions::far_wake): its cylinder's strength as the
  // body sees it, relaxed over a revolution of steps' thrusts [m/s].
  std::vector<double> far_wake_gamma;
};

}  // namespace upanel
