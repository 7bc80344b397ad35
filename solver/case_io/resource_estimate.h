// ResourceEstimate: the memory and the time a run of a loaded case will take, estimated before
// anything large is allocated, so that a case that cannot fit is refused with the estimate and
// the limit instead of being killed by the system after hours (issue 12: 100,000 spanwise panels
// were accepted and ground on). Two callers:
//   - the case loader (case_file.cc), before it builds the mesh: PanelsAsked from the panel
//     counts, and the body matrix with its factors (BodySystemBytes) against this machine's
//     memory, so a mesh too large to solve is never built (it can need gigabytes itself);
//   - RunCase (run_driver.h), before it builds the solver: EstimateResources of the built mesh
//     and the steps asked for, against RunOptions' limits (CheckResources): memory always,
//     the run time unless its bound is 0 (`upanel run --force`).
//
// Memory [bytes], each an upper bound of what the solver holds at the last step:
//   body matrix N^2 doubles, its LU factors N^2 more (body_system.h), the newest row's
//   influences N x S (S wake panels shed a step) x 4 (potential and velocity), the wake W panels
//   at the last step (the rows kept: simulation.wake.max_rows, and a rotor's max_revolutions
//   when the time step is given) at kWakePanelBytes each (nodes,
//   doublet, age and the rollup's velocities) and the tree over them at kTreePanelBytes (order-4
//   moments of about two cells a panel). 2-D: the body matrix and its factors, 64 bytes a
//   wake vortex.
// Time [s], on one thread with the direct sums (the tree and more threads are faster, so the
// estimate is an upper bound): setting up 1e-10 N^3 (the factorisation) + 2e-8 N^2 (the
// influences); a step with W wake panels 5e-9 N^2 (the solve) + 3e-9 (4 N W + 2 W^2 with rollup)
// (wake potential at the collocation points and rollup, each pair about 3 ns), and 1e-10 N^3
// more when a rotor turns beside another component (the matrix is refactored every step).
// Checked against issue 8's reference case (672 panels, 200 steps, 4,000 wake panels): 10.2 s
// estimated, 9.9 s measured on one thread with direct sums.
#pragma once

#include <string>

#include "solver/case_io/case_file.h"

namespace upanel {

inline constexpr double kWakePanelBytes = 256.0;
inline constexpr double kTreePanelBytes = 1024.0;
// The run-time bound RunOptions starts with: a day.
inline constexpr double kDefaultMaxRunTime = 24.0 * 3600.0;

struct ResourceEstimate {
  double panels = 0.0;           // N
  double shed_per_step = 0.0;    // S
  double wake_panels = 0.0;      // W at the last step (2-D: vortices)
  double body_matrix_bytes = 0.0, factor_bytes = 0.0, newest_row_bytes = 0.0;
  double wake_bytes = 0.0, tree_bytes = 0.0;
  double setup_s = 0.0, last_step_s = 0.0, run_s = 0.0;

  double TotalBytes() const {
    return body_matrix_bytes + factor_bytes + newest_row_bytes + wake_bytes + tree_bytes;
  }
};

// This machine's physical memory [bytes] (sysconf: the MemTotal of /proc/meminfo).
double PhysicalMemoryBytes();
// The body matrix and its LU factors for `panels` panels [bytes].
inline double BodySystemBytes(double panels) { return 16.0 * panels * panels; }
// "62.8 GiB", "512 MiB", "3.4e+05 TiB": bytes for messages.
std::string ByteText(double bytes);

ResourceEstimate EstimateResources(const Case& c);

struct ResourceLimits {
  double memory_bytes = 0.0;                  // 0: PhysicalMemoryBytes()
  double max_run_time_s = kDefaultMaxRunTime; // 0: no bound
};

// Throws CaseError ("CASE: ..." with the estimate, the limit and what to change) when the
// estimate exceeds a limit.
void CheckResources(const Case& c, const ResourceEstimate& e, const ResourceLimits& limits);

}  // namespace upanel
