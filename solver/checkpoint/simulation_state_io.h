// The text form of a SimulationState (solver/simulation/simulation_state.h), the 3-D part of a
// run checkpoint (run_checkpoint.h). WriteSimulationState writes every field, doubles in hex so
// that ReadSimulationState gives back the same bits; Simulation::Restore then continues the run
// as if it had never stopped. The lines, in order (N: a count; R: a hex real; V: three reals):
//   step N                     time_step R
//   motion.time R              motion.origin_inertial V   motion.euler V   motion.euler_rates V
//   motion.body_to_inertial R x 9 (row by row)            motion.v0_body V
//   motion.omega_body V        motion.freestream_body V
//   wake N, then per sheet:    sheet NODE_ROWS PANEL_ROWS, NODE_ROWS x `nodes N V...`,
//                              PANEL_ROWS x `mu N R...`, `age N R...`
//   mu_history N, then N x `mu_previous N R...` (oldest first)
//   mu N R...   sigma N R...   cp N R...   velocity_body N V...
//   total.force_body V  total.moment_body V  total.CL_CD_CY R R R  total.Cl_Cm_Cn R R R
//   total.alpha_beta R R
//   steady_wake N, then its sheets as under wake
//   far_wake_gamma N R...
//   cp_upper N R...   cp_lower N R...   (each side of the sheets; N 0 without sheets)
//   sheet_phi_history N, then N x `sheet_phi_previous N R...` (oldest first)
// Only the shape of the text is checked here; whether the state fits the mesh is
// Simulation::Restore's check.
#pragma once

#include "solver/checkpoint/checkpoint_text_reader.h"
#include "solver/checkpoint/checkpoint_text_writer.h"
#include "solver/simulation/simulation_state.h"

namespace upanel {

void WriteSimulationState(const SimulationState& state, CheckpointTextWriter* out);
// Throws CheckpointError (via `in`) for text that is not a state as written above.
SimulationState ReadSimulationState(CheckpointTextReader* in);

}  // namespace upanel
