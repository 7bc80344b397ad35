#include "tools/cli/run_command.h"

#include <omp.h>

#include <cstdio>
#include <exception>
#include <memory>

#include "solver/case_io/case_file.h"
#include "solver/case_io/run_driver.h"
#include "tools/cli/progress_line.h"

namespace upanel {

CLI::App* AddRunCommand(CLI::App& app, std::function<int()>* run) {
  auto options = std::make_shared<RunCommandOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run a case file and write its outputs to a folder");
  cmd->add_option("CASE", options->case_path, "Case file (YAML)")->required();
  cmd->add_option("--out", options->out_dir,
                  "Output folder, created if missing (history.csv, summary.json, case.yaml, ...)")
      ->required();
  cmd->add_option("--set", options->overrides,
                  "Override a case value before validation, key.path=value (list entries by "
                  "index: geometry.0.wing.span=4); repeatable")
      ->allow_extra_args(false);
  cmd->add_option("--threads", options->threads, "Number of OpenMP threads")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--quiet", options->quiet, "No progress line on stderr");
#ifdef UPANEL_HAVE_RENDER
  AddRenderRunFlags(cmd, &options->render);
#endif
  cmd->callback([options, run] { *run = [options] { return RunCommand(*options); }; });
  return cmd;
}

int RunCommand(const RunCommandOptions& options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
  try {
    const Case c = LoadCase(options.case_path, options.overrides);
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
    run.out_dir = options.out_dir;
    run.on_progress = [&progress](const RunProgress& p) { progress.Update(p); };
#ifdef UPANEL_HAVE_RENDER
    RenderRunOptions render = options.render;
    render.out_dir = options.out_dir;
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
    std::printf("upanel: %s\n", s.BriefReport().c_str());
    std::printf("upanel: wrote");
    for (const std::string& f : s.files) std::printf(" %s", f.c_str());
    std::printf(" in %s\n", options.out_dir.c_str());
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
  } catch (const std::exception& e) {
    std::fprintf(stderr, "upanel: %s\n", e.what());
    return 1;
  }
}

}  // namespace upanel
