#include "solver/case_io/resource_estimate.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <variant>

#include "solver/case_io/case_error.h"

namespace upanel {

namespace {

std::string Format(const char* format, double v) {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

// Sums over steps k = 1..steps of k and k^2, with k held at `kept` once it gets there.
void StepSums(double steps, double kept, double* sum_k, double* sum_k2) {
  const double m = std::min(steps, kept);
  *sum_k = m * (m + 1.0) / 2.0 + (steps - m) * m;
  *sum_k2 = m * (m + 1.0) * (2.0 * m + 1.0) / 6.0 + (steps - m) * m * m;
}

}  // namespace

double PhysicalMemoryBytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

std::string ByteText(double bytes) {
  const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB"};
  int u = 0;
  while (u < 4 && bytes >= 1024.0) {
    bytes /= 1024.0;
    ++u;
  }
  return Format(bytes < 1e4 ? "%.3g " : "%.2e ", bytes) + units[u];
}

ResourceEstimate EstimateResources(const Case& c) {
  ResourceEstimate e;
  const double steps = c.mode == CaseMode::k3D ? c.simulation_options.steps : c.simulation_2d.steps;
  double sum_k = 0.0, sum_k2 = 0.0;
  if (c.mode == CaseMode::k2D) {
    const double n = static_cast<double>(c.airfoil_2d.points.size());
    e.panels = n;
    e.shed_per_step = 1.0;
    e.wake_panels = steps;
    e.body_matrix_bytes = 8.0 * n * n;
    e.factor_bytes = 8.0 * n * n;
    e.wake_bytes = 64.0 * steps;
    StepSums(steps, steps, &sum_k, &sum_k2);
    e.setup_s = 1e-10 * n * n * n + 2e-8 * n * n;
    e.last_step_s = 5e-9 * n * n + 3e-9 * (n * steps + (c.simulation_2d.rollup ? steps * steps : 0.0));
    e.run_s = e.setup_s + 5e-9 * n * n * steps +
              3e-9 * (n * sum_k + (c.simulation_2d.rollup ? sum_k2 : 0.0));
    return e;
  }
  const Mesh& mesh = c.mesh;
  const double n = mesh.PanelCount();
  double shed = 0.0;
  for (const SheddingLine& line : mesh.shedding_lines) shed += static_cast<double>(line.upper_panels.size());
  const WakeOptions& wake = c.simulation_options.wake;
  double kept = wake.max_rows > 0 ? std::min<double>(wake.max_rows, steps) : steps;
  // A rotor's revolutions kept, when the file gives the time step (a derived one is not known
  // before the solver is built, and the estimate stays an upper bound).
  const CaseRotor* rotor = c.FirstRotor();
  const double dt = c.simulation_options.time_step;
  if (rotor && wake.max_revolutions > 0.0 && dt > 0.0 && rotor->omega > 0.0) {
    kept = std::min(kept, std::ceil(wake.max_revolutions * 2.0 * kPi / (rotor->omega * dt)));
  }
  e.panels = n;
  e.shed_per_step = shed;
  e.wake_panels = kept * shed;
  e.body_matrix_bytes = 8.0 * n * n;
  e.factor_bytes = 8.0 * n * n;
  e.newest_row_bytes = 8.0 * 4.0 * n * shed;
  e.wake_bytes = kWakePanelBytes * e.wake_panels;
  e.tree_bytes = kTreePanelBytes * e.wake_panels;
  // A rotor beside any other component moves relative to it: refactored every step.
  int rotors = 0;
  for (const CaseComponent& comp : c.components) rotors += std::holds_alternative<CaseRotor>(comp);
  const bool refactor = rotors > 0 && c.components.size() > 1;
  const double factor_s = 1e-10 * n * n * n;
  StepSums(steps, kept, &sum_k, &sum_k2);
  const double w = e.wake_panels, rollup = wake.rollup ? 1.0 : 0.0;
  e.setup_s = factor_s + 2e-8 * n * n;
  e.last_step_s = 5e-9 * n * n + 3e-9 * (4.0 * n * w + rollup * 2.0 * w * w) + (refactor ? factor_s : 0.0);
  e.run_s = e.setup_s + (5e-9 * n * n + (refactor ? factor_s : 0.0)) * steps +
            3e-9 * (4.0 * n * shed * sum_k + rollup * 2.0 * shed * shed * sum_k2);
  return e;
}

void CheckResources(const Case& c, const ResourceEstimate& e, const ResourceLimits& limits) {
  const double memory = limits.memory_bytes > 0.0 ? limits.memory_bytes : PhysicalMemoryBytes();
  const bool three_d = c.mode == CaseMode::k3D;
  const std::string fewer =
      three_d ? "reduce simulation.steps, keep fewer wake rows (simulation.wake.max_rows) or use "
                "fewer panels"
              : "reduce simulation.steps or geometry.panels";
  if (memory > 0.0 && e.TotalBytes() > memory) {
    std::string parts = "body matrix " + ByteText(e.body_matrix_bytes) + ", LU factors " +
                        ByteText(e.factor_bytes);
    if (three_d) parts += ", newest-row influences " + ByteText(e.newest_row_bytes);
    parts += ", wake " + ByteText(e.wake_bytes) + " for " + Format("%.3g", e.wake_panels) +
             (three_d ? " wake panels" : " wake vortices") + " at the last step";
    if (three_d) parts += ", tree " + ByteText(e.tree_bytes);
    throw CaseError(c.path + ": the run needs an estimated " + ByteText(e.TotalBytes()) + " (" +
                    parts + ") and this machine has " + ByteText(memory) + " of memory; " + fewer);
  }
  if (limits.max_run_time_s > 0.0 && e.run_s > limits.max_run_time_s) {
    throw CaseError(c.path + ": the run is estimated to take " + Format("%.3g", e.run_s / 3600.0) +
                    " h on one thread (" + Format("%.3g", e.panels) + " panels, " +
                    Format("%.3g", e.last_step_s) + " s for the last of " +
                    Format("%.0f", three_d ? c.simulation_options.steps : c.simulation_2d.steps) +
                    " steps), over the bound of " + Format("%.3g", limits.max_run_time_s / 3600.0) +
                    " h; " + fewer + ", or run it anyway with --force");
  }
}

}  // namespace upanel
