// `upanel run CASE --out DIR [--set key.path=value]... [--checkpoint-every N] [--threads N]
// [--quiet] [--force]`: loads the case (solver/case_io), runs it with a progress line on stderr and reports
// on stdout. `upanel run --resume DIR [--threads N] [--quiet]` continues the run in DIR from its
// checkpoint (PrepareResume, solver/checkpoint/resume_point.h), with the checkpoint's thread
// count unless --threads says otherwise.
// Exit status: 0 completed; 1 a case that cannot run (the CaseError message alone on stderr), a
// run that cannot be resumed (the CheckpointError message alone: it has ended, its checkpoint
// is missing, of another version or for another case) or an I/O failure; 3 the run stopped on a
// non-physical state (history.csv and summary.json are still written, the reason goes to
// stderr); 2 usage errors (main()'s: CASE and --out, or --resume alone), and --vtk/--images on a
// 2-D case or with --resume (refused before anything is written).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#ifdef UPANEL_HAVE_RENDER
#include "tools/cli/render_command.h"
#endif

namespace upanel {

struct RunCommandOptions {
  std::string case_path;
  std::string out_dir;
  std::vector<std::string> overrides;
  int checkpoint_every = -1;  // -1: as the case says (simulation.checkpoint_every)
  std::string resume_dir;     // --resume DIR; then case_path and out_dir are empty
  int threads = 0;  // 0: OpenMP's default
  bool quiet = false;
  bool force = false;         // --force: no run-time bound (RunOptions::limits); memory is checked
#ifdef UPANEL_HAVE_RENDER
  RenderRunOptions render;  // --vtk, --images and their settings
#endif
};

// Registers `run` on the command line; after a successful parse of `upanel run ...`, *run is set
// to a function that runs the case and returns the exit status.
CLI::App* AddRunCommand(CLI::App& app, std::function<int()>* run);

int RunCommand(const RunCommandOptions& options);

}  // namespace upanel
