// `upanel fit`: registers the fit subcommand on the upanel command line.
//
//   upanel fit pitch-damping|heave|lift-curve|indicial|rate-slope INPUTS... [options]
//
// The work is upanel::fit::RunFitCommand (fit/fit_command_runner.h, where every kind and option is
// described); this file only maps the flags onto FitCommandOptions.
//
// Use from main():
//   std::function<int()> run;
//   AddFitCommand(app, &run);   // ... and the other commands
//   CLI11_PARSE(app, argc, argv);
//   return run ? run() : 0;
// After a successful parse of `upanel fit ...`, *run is set to a function that runs the fit and
// returns the exit status (0, or 1 after printing the error to stderr).
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace upanel {

CLI::App* AddFitCommand(CLI::App& app, std::function<int()>* run);

}  // namespace upanel
