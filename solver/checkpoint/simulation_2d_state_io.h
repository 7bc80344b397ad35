// The text form of a two_d::Simulation2DState (solver/two_d/simulation_2d.h), the 2-D part of a
// run checkpoint (run_checkpoint.h); WriteSimulation2DState writes every field, doubles in hex,
// and ReadSimulation2DState gives back the same bits for Simulation2D::Restore. The lines, in
// order (N: a count; R: a hex real; P: two reals, x and z):
//   step N                 time_step R
//   body.time R            body.attitude R     body.attitude_rate R   body.heave R
//   body.pivot_body P      body.pivot_inertial P   body.pivot_velocity_inertial P
//   sigma N R...   mu N R...   mu_wake R   mu_prev N R...   mu_prev2 N R...   smooth_history N
//   vortices N P...        circulations N R...     chain_end_strength R
//   summary.termination running|completed|failed   summary.message "TEXT"
//   summary.steps N        summary.simulated_time R   summary.wall_seconds R
//   summary.wake_vortices N   summary.max_relative_residual R
// Whether the state fits the airfoil is Simulation2D::Restore's check.
#pragma once

#include "solver/checkpoint/checkpoint_text_reader.h"
#include "solver/checkpoint/checkpoint_text_writer.h"
#include "solver/two_d/simulation_2d.h"

namespace upanel {

void WriteSimulation2DState(const two_d::Simulation2DState& state, CheckpointTextWriter* out);
// Throws CheckpointError (via `in`) for text that is not a state as written above.
two_d::Simulation2DState ReadSimulation2DState(CheckpointTextReader* in);

}  // namespace upanel
