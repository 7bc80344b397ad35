#include "tools/cli/run_command.h"

#include <omp.h>

#include <cstdio>
#include <exception>
#include <memory>

#include "solver/case_io/case_file.h"
#include "solver/case_io/run_driver.h"
#include "solver/checkpoint/checkpoint_error.h"
#include "solver/checkpoint/resume_point.h"
#include "tools/cli/progress_line.h"
#include "tools/cli/transpiration_report.h"

namespace upanel {

CLI::App* AddRunCommand(CLI::App& app, std::function<int()>* run) {
  auto options = std::make_shared<RunCommandOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run a case file and write its outputs to a folder");
  CLI::Option* case_path = cmd->add_option("CASE", options->case_path, "Case file (YAML)");
  CLI::Option* out = cmd->add_option(
      "--out", options->out_dir,
      "Output folder, created if missing (history.csv, summary.json, case.yaml, ...)");
  CLI::Option* set = cmd->add_option("--set", options->overrides,
                                     "Override a case value before validation, key.path=value "
                                     "(list entries by index: geometry.0.wing.span=4); repeatable")
                         ->allow_extra_args(false);
  CLI::Option* every = cmd->add_option(
      "--checkpoint-every", options->checkpoint_every,
      "Write OUT/checkpoint every N steps (simulation.checkpoint_every; 0: none)")
      ->check(CLI::NonNegativeNumber);
  CLI::Option* resume = cmd->add_option(
      "--resume", options->resume_dir,
      "Continue the run in this output folder from its checkpoint (with its case.yaml)");
  for (CLI::Option* o : {case_path, out, set, every}) resume->excludes(o);
  cmd->add_option("--threads", options->threads, "Number of OpenMP threads")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--quiet", options->quiet, "No progress line on stderr");
  cmd->add_flag("--force", options->force,
                "Run a case estimated to take longer than a day (the memory check stays)");
#ifdef UPANEL_HAVE_RENDER
  AddRenderRunFlags(cmd, &options->render);
#endif
  cmd->callback([options, run, case_path, out, resume] {
    if (resume->count() == 0 && (case_path->count() == 0 || out->count() == 0)) {
      throw CLI::RequiredError("CASE and --out (or --resume OUT)");
    }
    *run = [options] { return RunCommand(*options); };
  });
  return cmd;
}

int RunCommand(const RunCommandOptions& options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const bool resuming = !options.resume_dir.empty();
  const std::string out_dir = resuming ? options.resume_dir : options.out_dir;
  try {
    std::unique_ptr<ResumePoint> resume;
    Case c;
    if (resuming) {
#ifdef UPANEL_HAVE_RENDER
      // The series and frames of the steps before the checkpoint are not the observers' to
      // continue (their collections and the movie list what they wrote themselves).
      if (options.render.vtk || options.render.images) {
        std::fprintf(stderr,
                     "upanel: --resume %s: --vtk/--images cannot be resumed (the series and "
                     "frames written before the checkpoint would be left out of run.pvd and the "
                     "movie); resume without them, or run the case again with them\n",
                     out_dir.c_str());
        return 2;
      }
#endif
      resume = std::make_unique<ResumePoint>(PrepareResume(out_dir));
      c = resume->c;
      const int threads = resume->checkpoint.header.threads;
      if (options.threads == 0 && threads > 0) {
        omp_set_num_threads(threads);
      } else if (options.threads > 0 && options.threads != threads) {
        std::fprintf(stderr,
                     "upanel: note: the run was checkpointed with %d threads and resumes with "
                     "%d; history.csv may then differ in its last digits from a run that never "
                     "stopped\n",
                     threads, options.threads);
      }
    } else {
      std::vector<std::string> overrides = options.overrides;
      if (options.checkpoint_every >= 0) {
        overrides.push_back("simulation.checkpoint_every=" + std::to_string(options.checkpoint_every));
      }
      c = LoadCase(options.case_path, overrides);
    }
#ifdef UPANEL_HAVE_RENDER
    // Refused before anything is written: the observers are 3-D (a 2-D run would finish with
    // "0 steps, 0 frames" and exit 0, as if it had been asked for nothing).
    if (c.mode == CaseMode::k2D && (options.render.vtk || options.render.images)) {
      std::fprintf(stderr,
                   "upanel: %s: --vtk/--images are 3-D outputs; a 2-D run writes chordwise.csv and "
                   "wake_vortices.csv, which `upanel render` plots\n",
                   options.case_path.c_str());
      return 2;
    }
#endif
    cli::ProgressLine progress(stderr, !options.quiet);
    RunOptions run;
    run.out_dir = out_dir;
    if (resume) run.resume = &resume->checkpoint;
    if (options.force) run.limits.max_run_time_s = 0.0;
    run.on_progress = [&progress](const RunProgress& p) { progress.Update(p); };
#ifdef UPANEL_HAVE_RENDER
    RenderRunOptions render = options.render;
    render.out_dir = out_dir;
    render.case_name = c.name;
    render.component_names = c.ComponentNames();
    // The case's outputs.view / camera / image_size, unless the command line gave its own.
    if (!render.view_given) {
      render::ParseViewPreset(c.outputs.view, &render.view);
      if (!c.outputs.camera.empty()) render.camera = CaseCamera(c.outputs.camera);
    }
    if (!render.size_given) {
      render.width = c.outputs.image_width;
      render.height = c.outputs.image_height;
    }
    const RunObservers observers = MakeRunObservers(render);
    run.observers = observers.List();
#endif
    const RunSummary s = RunCase(c, run);
    progress.Finish();
#ifdef UPANEL_HAVE_RENDER
    bool render_ok = true;
    for (const std::string& line : FinishRunObservers(observers, &render_ok)) {
      std::printf("upanel: %s\n", line.c_str());
    }
#endif

    const ReferenceValues& r = s.reference;
    std::printf("upanel: case '%s' (%s), %d panels, time step %.6g s\n", s.case_name.c_str(),
                s.mode == CaseMode::k3D ? "3-D" : "2-D", s.panels, s.time_step);
    if (s.mode == CaseMode::k3D) {
      std::printf("upanel: reference area %.6g m^2, chord %.6g m, span %.6g m, speed %.6g m/s, "
                  "point [%.6g, %.6g, %.6g] m\n",
                  r.area, r.chord, r.span, r.speed, r.point_body.x(), r.point_body.y(),
                  r.point_body.z());
    } else {
      std::printf("upanel: reference chord %.6g m, speed %.6g m/s, moment point x %.6g m\n",
                  r.chord, r.speed, r.point_body.x());
    }
    PrintTranspirationBalance(s.transpiration, s.net_transpiration_flow, s.transpiration_closes);
    std::printf("upanel: %s\n", s.BriefReport().c_str());
    std::printf("upanel: wrote");
    for (const std::string& f : s.files) std::printf(" %s", f.c_str());
    std::printf(" in %s\n", out_dir.c_str());
    if (s.resumed_from_step >= 0) {
      std::printf("upanel: resumed from the checkpoint after step %d\n", s.resumed_from_step);
    }
    if (s.termination == RunTermination::kNonPhysical) {
      std::fprintf(stderr, "upanel: the run stopped after %d of %d steps: %s\n", s.steps,
                   s.steps_requested, s.message.c_str());
      return 3;
    }
#ifdef UPANEL_HAVE_RENDER
    if (!render_ok) return 1;
#endif
    return 0;
  } catch (const CaseError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  } catch (const CheckpointError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "upanel: %s\n", e.what());
    return 1;
  }
}

}  // namespace upanel
