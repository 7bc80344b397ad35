// upanel-bench: where the time of a step goes, against panel count and wake size, and what
// factoring the body matrix once saves over refactoring it every step.
//
//   upanel-bench [--quick] [--wake] [--kernel] [--accuracy THETA]
//   upanel-bench --case FILE [--steps N] [--solver direct|tree|both] [--accuracy THETA]
//                [--set KEY=VALUE ...]
//                [--repeat N]
//
// For rectangular AR 6 wings of increasing panel count it runs an impulsive start with rollup
// and reports the mean per-step seconds of the four phases (wake influence on the right-hand
// side, solve, loads, rollup) at growing wake sizes; then, at each panel count, the time of one
// Woodbury-updated solve against a fresh LU factorisation of the Kutta-coupled matrix, as a ratio
// measured in the same run. Last (or alone, with --wake), the wake-velocity sum of rollup (every
// wake node, every wake segment) on rolled-up sheets, DirectEvaluator against TreeEvaluator at
// its default opening angle (or --accuracy's), with the tree's error: refined (1e3 to 6.4e4 panels, denser as it
// grows) and grown as a run's wake grows (100 edges, 10 to 1280 rows: 1e3 to 1.28e5 panels).
// Before it (or alone, with --kernel), the direct kernel's segment-point evaluations per second,
// scalar and SIMD, on one and two threads.
// With --case, a case file (tools/bench/vortexje_reference.yaml is issue 8's reference case) run
// through Simulation with the direct and the tree wake in turn (or one of them): wall time, the
// phases of StepResult::timings summed over the run, and the final CL, with the ratios; with
// --repeat N the fastest of N runs of each; then each phase's per-step time at each doubling of
// the wake.
// Speeds are ratios; absolute seconds depend on the machine.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>
#include <omp.h>

#include "solver/case_io/case_error.h"
#include "solver/case_io/case_file.h"
#include "solver/geometry/wing_builder.h"
#include "solver/influence/influence_evaluator.h"
#include "solver/kernels/panel_kernels.h"
#include "solver/simulation/simulation.h"

using namespace upanel;

namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

Mesh Wing(int chordwise, int spanwise_half) {
  WingPlanform p;
  p.span = 6.0;
  p.root_chord = 1.0;
  p.airfoil = Airfoil::Naca4("0012", 60);
  WingOptions o = p.ToWingOptions();
  o.chordwise_intervals = chordwise;
  o.spanwise_intervals = {spanwise_half};
  return WingBuilder(o).Build();
}

// A wake of rows x spans panels behind a span-2 wing whose outer fifths wind about two tip
// vortices, as a rolled-up sheet does: its nodes and its net segments (Wake::Segments' layout).
void RolledWake(int rows, int spans, std::vector<Vec3>* nodes, std::vector<VortexSegment>* segments) {
  auto node = [&](int r, int k) {
    const double x = 0.05 * r, y = -1.0 + 2.0 * k / spans;
    const double out = std::abs(y) - 0.6, side = y < 0.0 ? -1.0 : 1.0;
    if (out <= 0.0) return Vec3(x, y, 0.0);
    const double angle = 4.0 * x / (0.05 + out), radius = 0.2 - 0.5 * out;
    return Vec3(x, side * (0.8 - radius * std::cos(angle)), side * radius * std::sin(angle));
  };
  auto mu = [&](int r, int k) {
    if (r < 0 || r >= rows || k < 0 || k >= spans) return 0.0;
    const double y = -1.0 + 2.0 * (k + 0.5) / spans;
    return std::sqrt(1.0 - y * y);
  };
  for (int r = 0; r <= rows; ++r)
    for (int k = 0; k <= spans; ++k) {
      nodes->push_back(node(r, k));
      if (r < rows) segments->push_back({node(r, k), node(r + 1, k), mu(r, k - 1) - mu(r, k)});
      if (k < spans) segments->push_back({node(r, k), node(r, k + 1), mu(r, k) - mu(r - 1, k)});
    }
}

// The wake-velocity sum of rollup through the direct and the tree evaluator on rolled-up sheets of
// `sizes` (rows x spans). Above 1.6e4 panels the direct sum is timed on every k-th node (k the
// panels over 1.6e4, so that it sums about 1.6e4 targets) and scaled by k (its cost is the same for every node); the error is taken on those nodes. slope:
// d log(tree_s) / d log(wake_panels) from the size before.
void WakeVelocitySeries(const std::vector<std::pair<int, int>>& sizes, double theta) {
  std::printf("%12s %10s %10s %12s %12s %10s %12s %8s\n", "wake_panels", "segments", "targets",
              "direct_s", "tree_s", "speedup", "max_rel_err", "slope");
  InfluenceOptions tree_options;
  tree_options.method = InfluenceOptions::Method::kTree;
  tree_options.tree_theta = theta;
  const auto direct = InfluenceEvaluator::Create({});
  const auto tree = InfluenceEvaluator::Create(tree_options);
  double previous_s = 0.0, previous_n = 0.0;
  for (const auto& [rows, spans] : sizes) {
    std::vector<Vec3> nodes;
    std::vector<VortexSegment> segments;
    RolledWake(rows, spans, &nodes, &segments);
    VelocitySources sources;
    sources.vortices = {segments, 0.005};
    const double n = static_cast<double>(rows) * spans;
    const size_t every = std::max<size_t>(1, static_cast<size_t>(n / 16000.0));
    std::vector<Vec3> sample;
    for (size_t i = 0; i < nodes.size(); i += every) sample.push_back(nodes[i]);
    double t0 = Now();
    const std::vector<Vec3> vd = direct->Velocity(sources, sample);
    const double direct_s = (Now() - t0) * static_cast<double>(nodes.size()) / sample.size();
    t0 = Now();
    const std::vector<Vec3> vt = tree->Velocity(sources, nodes);
    const double tree_s = Now() - t0;
    double err = 0.0, scale = 0.0;
    for (size_t i = 0; i < vd.size(); ++i) {
      err = std::max(err, (vt[i * every] - vd[i]).norm());
      scale = std::max(scale, vd[i].norm());
    }
    const double slope = previous_n > 0.0 ? std::log(tree_s / previous_s) / std::log(n / previous_n) : 0.0;
    std::printf("%12d %10zu %10zu %12.4f %12.4f %10.1f %12.1e %8.2f\n", rows * spans, segments.size(),
                nodes.size(), direct_s, tree_s, direct_s / tree_s, err / scale, slope);
    previous_s = tree_s;
    previous_n = n;
  }
}

// `theta`: the tree's opening angle (--accuracy; the default's otherwise).
void WakeVelocityBench(double theta) {
  std::printf("\n# wake-velocity sum at the wake nodes (rollup): direct vs tree, theta = %.2f\n",
              theta);
  // Refined: spans and rows double together, so the sheet grows denser as it grows longer.
  std::printf("# a sheet refined in span and grown in length (1e3 to 6.4e4 panels)\n");
  WakeVelocitySeries({{50, 20}, {100, 40}, {200, 80}, {400, 160}}, theta);
  // Grown: a run's wake, 100 edges wide, one row a step, from 10 to 1280 rows.
  std::printf("# a sheet of 100 edges grown in length, as a run's wake (1e3 to 1.28e5 panels)\n");
  std::vector<std::pair<int, int>> grown;
  for (int rows = 10; rows <= 1280; rows *= 2) grown.push_back({rows, 100});
  WakeVelocitySeries(grown, theta);
}

// Segment-point evaluations per second of the direct velocity sum: the scalar kernel
// (VortexSegmentVelocity, one pair at a time, one thread) against DirectEvaluator's SIMD kernel
// on one and on two threads, on the rolled-up sheet's segments and nodes.
void KernelBench() {
  std::vector<Vec3> nodes;
  std::vector<VortexSegment> segments;
  RolledWake(100, 40, &nodes, &segments);  // 4e3 panels
  const double pairs = static_cast<double>(nodes.size()) * segments.size();
  const double core = 0.005;
  std::printf("\n# direct segment-point evaluations: %zu segments x %zu targets\n",
              segments.size(), nodes.size());
  std::printf("%20s %8s %12s %14s %10s\n", "kernel", "threads", "seconds", "evals_per_s",
              "speedup");
  double t0 = Now();
  std::vector<Vec3> scalar(nodes.size());
  for (size_t i = 0; i < nodes.size(); ++i) {
    Vec3 u = Vec3::Zero();
    for (const VortexSegment& s : segments) u += s.gamma * VortexSegmentVelocity(s.a, s.b, nodes[i], core);
    scalar[i] = u;
  }
  const double scalar_s = Now() - t0;
  std::printf("%20s %8d %12.4f %14.3e %10.1f\n", "scalar", 1, scalar_s, pairs / scalar_s, 1.0);
  const auto direct = InfluenceEvaluator::Create({});
  VelocitySources sources;
  sources.vortices = {segments, core};
  const int threads = omp_get_max_threads();
  for (int t : {1, 2}) {
    omp_set_num_threads(t);
    double best = 1e30;
    std::vector<Vec3> simd;
    for (int rep = 0; rep < 3; ++rep) {  // the best of three: the machine is shared
      t0 = Now();
      simd = direct->Velocity(sources, nodes);
      best = std::min(best, Now() - t0);
    }
    double err = 0.0, scale = 0.0;
    for (size_t i = 0; i < nodes.size(); ++i) {
      err = std::max(err, (simd[i] - scalar[i]).norm());
      scale = std::max(scale, scalar[i].norm());
    }
    std::printf("%20s %8d %12.4f %14.3e %10.1f   (max |dv| / max |v| = %.1e)\n", "simd (direct)", t,
                best, pairs / best, scalar_s / best, err / scale);
  }
  omp_set_num_threads(threads);
}

struct CaseRun {
  bool ok = false;
  std::string message;
  double wall = 0.0;
  double cpu = 0.0;    // the process's CPU time, all threads: steadier than wall on a busy machine
  double cl = 0.0;
  int wake_panels = 0;
  std::vector<double> cl_history;
  std::vector<double> step_wall;  // each step's wall time [s]
  std::vector<StepTimings> step_phases;  // each step's phases [s]
  std::vector<int> step_wake;     // wake panels after each step

  StepTimings Phases() const {  // summed over the steps
    StepTimings sum;
    for (const StepTimings& p : step_phases) {
      sum.rhs += p.rhs;
      sum.solve += p.solve;
      sum.loads += p.loads;
      sum.rollup += p.rollup;
    }
    return sum;
  }
};

CaseRun RunCaseWith(const Case& c, InfluenceOptions::Method method) {
  SimulationOptions so = c.simulation_options;
  so.influence.method = method;
  CaseRun run;
  const double t0 = Now();
  const std::clock_t c0 = std::clock();
  Simulation sim(c.mesh, Motion(c.motion_options), so);
  for (int i = 0; i < so.steps; ++i) {
    const double step_start = Now();
    const StepResult r = sim.Step();
    run.step_wall.push_back(Now() - step_start);
    run.step_wake.push_back(r.wake_panels);
    run.step_phases.push_back(r.timings);
    if (!r.ok) {
      run.message = r.message;
      return run;
    }
    run.cl = r.total.CL;
    run.wake_panels = r.wake_panels;
    run.cl_history.push_back(r.total.CL);
  }
  run.wall = Now() - t0;  // with the body matrix's assembly and factorisation
  run.cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  run.ok = true;
  return run;
}

// Per-step wall time against wake size: at each doubling of the wake from 1e3 panels, the median
// over the ten steps ending there (one slow step on a shared machine moves a mean, not a median),
// the log-log slope from the size before, and the median of each phase over the same steps
// (other: the rest of the step, the wake's bookkeeping and the motion), to show which phase
// grows with the wake.
void PrintStepProfile(const std::string& name, const CaseRun& r) {
  std::printf("\n# %s: per-step wall time against wake size (median of 10 steps)\n", name.c_str());
  std::printf("%8s %12s %12s %8s %10s %10s %10s %10s %10s\n", "step", "wake_panels", "step_s",
              "slope", "rhs_s", "solve_s", "loads_s", "rollup_s", "other_s");
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  double previous_s = 0.0, previous_n = 0.0;
  size_t i = 0;
  for (double size = 1000.0;; size *= 2.0) {
    while (i < r.step_wake.size() && r.step_wake[i] < size) ++i;
    if (i >= r.step_wake.size()) break;
    if (i < 10) continue;  // not ten steps to take the median of yet
    std::vector<double> wall, rhs, solve, loads, rollup, other;
    for (size_t j = i - 9; j <= i; ++j) {
      const StepTimings& p = r.step_phases[j];
      wall.push_back(r.step_wall[j]);
      rhs.push_back(p.rhs);
      solve.push_back(p.solve);
      loads.push_back(p.loads);
      rollup.push_back(p.rollup);
      other.push_back(r.step_wall[j] - p.rhs - p.solve - p.loads - p.rollup);
    }
    const double step_s = median(wall);
    const double n = r.step_wake[i];
    const double slope =
        previous_n > 0.0 ? std::log(step_s / previous_s) / std::log(n / previous_n) : 0.0;
    std::printf("%8zu %12d %12.4f %8.2f %10.4f %10.4f %10.4f %10.4f %10.4f\n", i + 1,
                r.step_wake[i], step_s, slope, median(rhs), median(solve), median(loads),
                median(rollup), median(other));
    previous_s = step_s;
    previous_n = n;
  }
}

int CaseBench(const std::string& path, int steps, const std::string& solver,
              const std::string& accuracy, int repeat, const std::vector<std::string>& sets) {
  Case c;
  try {
    std::vector<std::string> overrides;
    if (steps > 0) overrides.push_back("simulation.steps=" + std::to_string(steps));
    if (!accuracy.empty()) overrides.push_back("simulation.wake.accuracy=" + accuracy);
    overrides.insert(overrides.end(), sets.begin(), sets.end());
    c = LoadCase(path, overrides);
  } catch (const CaseError& e) {
    std::fprintf(stderr, "upanel-bench: %s\n", e.what());
    return 1;
  }
  std::printf("# %s: %d panels, %d steps, dt %.4g s, rollup %s; tree theta %.3g\n", path.c_str(),
              c.mesh.PanelCount(), c.simulation_options.steps, c.simulation_options.time_step,
              c.simulation_options.wake.rollup ? "on" : "off",
              c.simulation_options.influence.tree_theta);
  std::printf("%8s %10s %10s %10s %10s %10s %10s %12s %12s\n", "solver", "wall_s", "cpu_s",
              "rhs_s", "solve_s", "loads_s", "rollup_s", "wake_panels", "CL");
  std::vector<std::pair<std::string, InfluenceOptions::Method>> methods;
  if (solver != "tree") methods.push_back({"direct", InfluenceOptions::Method::kDirect});
  if (solver != "direct") methods.push_back({"tree", InfluenceOptions::Method::kTree});
  // Each solver `repeat` times, in turn; the fastest run of each is kept (the machine's other
  // jobs only ever add time).
  std::vector<CaseRun> runs(methods.size());
  for (int rep = 0; rep < repeat; ++rep) {
    for (size_t m = 0; m < methods.size(); ++m) {
      CaseRun r = RunCaseWith(c, methods[m].second);
      if (!r.ok) {
        std::fprintf(stderr, "upanel-bench: %s: %s\n", methods[m].first.c_str(), r.message.c_str());
        return 1;
      }
      if (rep == 0 || r.wall < runs[m].wall) runs[m] = std::move(r);
    }
  }
  for (size_t m = 0; m < methods.size(); ++m) {
    const CaseRun& r = runs[m];
    const std::string& name = methods[m].first;
    const StepTimings p = r.Phases();
    std::printf("%8s %10.3f %10.3f %10.3f %10.3f %10.3f %10.3f %12d %12.6f\n", name.c_str(), r.wall,
                r.cpu, p.rhs, p.solve, p.loads, p.rollup, r.wake_panels, r.cl);
  }
  if (runs.size() == 2) {
    const CaseRun &d = runs[0], &t = runs[1];
    const StepTimings dp = d.Phases(), tp = t.Phases();
    double dcl = 0.0;
    for (size_t i = 0; i < d.cl_history.size(); ++i)
      dcl = std::max(dcl, std::abs(t.cl_history[i] - d.cl_history[i]));
    auto ratio = [](double a, double b) { return b > 0.0 ? a / b : 0.0; };
    std::printf("%8s %10.1f %10.1f %10.1f %10.1f %10.1f %10.1f %12s %12.1e\n", "ratio",
                ratio(d.wall, t.wall), ratio(d.cpu, t.cpu), ratio(dp.rhs, tp.rhs),
                ratio(dp.solve, tp.solve), ratio(dp.loads, tp.loads), ratio(dp.rollup, tp.rollup),
                "max|dCL|", dcl);
  }
  for (size_t m = 0; m < methods.size(); ++m) PrintStepProfile(methods[m].first, runs[m]);

  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false, wake_only = false, kernel_only = false;
  std::string case_path, solver = "both", accuracy;
  int case_steps = 0, repeat = 1;
  std::vector<std::string> sets;  // case-file overrides, as upanel run --set takes them
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (std::strcmp(argv[i], "--quick") == 0) {
      quick = true;
    } else if (std::strcmp(argv[i], "--wake") == 0) {
      wake_only = true;
    } else if (std::strcmp(argv[i], "--kernel") == 0) {
      kernel_only = true;
    } else if (std::strcmp(argv[i], "--case") == 0 && has_value) {
      case_path = argv[++i];
    } else if (std::strcmp(argv[i], "--steps") == 0 && has_value) {
      case_steps = std::atoi(argv[++i]);
    } else if (std::strcmp(argv[i], "--repeat") == 0 && has_value) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (std::strcmp(argv[i], "--accuracy") == 0 && has_value) {
      accuracy = argv[++i];
    } else if (std::strcmp(argv[i], "--set") == 0 && has_value) {
      sets.push_back(argv[++i]);
    } else if (std::strcmp(argv[i], "--solver") == 0 && has_value) {
      solver = argv[++i];
    } else {
      std::fprintf(stderr,
                   "usage: upanel-bench [--quick] [--wake] [--kernel] [--accuracy THETA] | --case FILE [--steps N] "
                   "[--solver direct|tree|both] [--accuracy THETA] [--repeat N] [--set KEY=VALUE]\n");
      return 2;
    }
  }
  if (solver != "direct" && solver != "tree" && solver != "both") {
    std::fprintf(stderr, "upanel-bench: --solver: expected direct, tree or both, got %s\n",
                 solver.c_str());
    return 2;
  }
  if (!case_path.empty()) return CaseBench(case_path, case_steps, solver, accuracy, repeat, sets);
  if (kernel_only) {
    KernelBench();
    return 0;
  }
  const double theta = accuracy.empty() ? InfluenceOptions().tree_theta : std::atof(accuracy.c_str());
  if (wake_only) {
    WakeVelocityBench(theta);
    return 0;
  }
  const int sizes[][2] = {{6, 6}, {10, 10}, {14, 16}};
  const int n_sizes = quick ? 2 : 3;
  const int steps = quick ? 20 : 40;
  std::printf("# upanel-bench: AR 6 NACA 0012 wing, impulsive start at 5 deg, rollup on\n");
  std::printf("# per-step seconds by phase, averaged over blocks of steps (wake grows each step)\n");
  std::printf("%8s %8s %12s %10s %10s %10s %10s\n", "panels", "steps", "wake_panels", "rhs_s",
              "solve_s", "loads_s", "rollup_s");
  for (int s = 0; s < n_sizes; ++s) {
    MotionOptions mo;
    mo.speed = 10.0;
    mo.alpha = 5.0 * kPi / 180.0;
    SimulationOptions so;
    so.steps = steps;
    Simulation sim(Wing(sizes[s][0], sizes[s][1]), Motion(mo), so);
    const int block = steps / 4;
    StepTimings acc;
    for (int i = 1; i <= steps; ++i) {
      const StepResult r = sim.Step();
      if (!r.ok) {
        std::fprintf(stderr, "upanel-bench: %s\n", r.message.c_str());
        return 1;
      }
      acc.rhs += r.timings.rhs;
      acc.solve += r.timings.solve;
      acc.loads += r.timings.loads;
      acc.rollup += r.timings.rollup;
      if (i % block == 0) {
        std::printf("%8d %8d %12d %10.5f %10.5f %10.5f %10.5f\n", sim.mesh().PanelCount(), i,
                    r.wake_panels, acc.rhs / block, acc.solve / block, acc.loads / block,
                    acc.rollup / block);
        acc = StepTimings();
      }
    }
  }

  std::printf("\n# one step's solve: Woodbury update of the factored body matrix vs refactoring\n");
  std::printf("%8s %10s %14s %14s %10s\n", "panels", "kutta_m", "woodbury_s", "refactor_s",
              "speedup");
  for (int s = 0; s < n_sizes; ++s) {
    MotionOptions mo;
    mo.speed = 10.0;
    mo.alpha = 5.0 * kPi / 180.0;
    SimulationOptions so;
    so.steps = 2;
    Simulation sim(Wing(sizes[s][0], sizes[s][1]), Motion(mo), so);
    sim.Step();
    const int n = sim.mesh().PanelCount();
    const std::vector<Panel> newest = sim.wake().NewestPanels();
    const int m = static_cast<int>(newest.size());
    Eigen::MatrixXd u(n, m);
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < m; ++k) u(i, k) = DoubletPotential(newest[k], sim.panels_body()[i].centroid);
    std::vector<KuttaPair> kutta;
    for (const SheddingLine& line : sim.mesh().shedding_lines)
      for (size_t k = 0; k < line.upper_panels.size(); ++k)
        kutta.push_back({line.upper_panels[k], line.lower_panels[k]});
    const Eigen::VectorXd b = Eigen::VectorXd::Random(n);
    const int reps = 5;
    double t0 = Now();
    Eigen::VectorXd x1;
    for (int r = 0; r < reps; ++r) x1 = sim.system().Solve(b, u, kutta);
    const double woodbury = (Now() - t0) / reps;
    t0 = Now();
    Eigen::VectorXd x2;
    for (int r = 0; r < reps; ++r) {
      Eigen::MatrixXd full = sim.system().doublet_matrix();
      for (int k = 0; k < m; ++k) {
        full.col(kutta[k].upper) += u.col(k);
        if (kutta[k].lower >= 0) full.col(kutta[k].lower) -= u.col(k);  // -1: a sheet edge
      }
      x2 = full.partialPivLu().solve(b);
    }
    const double refactor = (Now() - t0) / reps;
    std::printf("%8d %10d %14.5f %14.5f %10.1f   (|x1-x2|/|x2| = %.1e)\n", n, m, woodbury, refactor,
                refactor / woodbury, (x1 - x2).norm() / x2.norm());
  }
  KernelBench();
  WakeVelocityBench(theta);
  return 0;
}
