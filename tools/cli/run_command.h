// `upanel run CASE --out DIR [--set key.path=value]... [--threads N] [--quiet]`: loads the case
// (solver/case_io), runs it with a progress line on stderr and reports on stdout.
// Exit status: 0 completed; 1 a case that cannot run (the CaseError message alone on stderr) or
// an I/O failure; 3 the run stopped on a non-physical state (history.csv and summary.json are
// still written, the reason goes to stderr); 2 usage errors (main()'s), and --vtk/--images on a
// 2-D case (refused before anything is written).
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
  int threads = 0;  // 0: OpenMP's default
  bool quiet = false;
#ifdef UPANEL_HAVE_RENDER
  RenderRunOptions render;  // --vtk, --images and their settings
#endif
};

// Registers `run` on the command line; after a successful parse of `upanel run ...`, *run is set
// to a function that runs the case and returns the exit status.
CLI::App* AddRunCommand(CLI::App& app, std::function<int()>* run);

int RunCommand(const RunCommandOptions& options);

}  // namespace upanel
