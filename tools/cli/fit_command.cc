#include "tools/cli/fit_command.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "fit/derivative_export.h"
#include "fit/fit_command_runner.h"
#ifdef UPANEL_HAVE_RENDER
#include "tools/cli/render_command.h"
#endif

namespace upanel {
namespace {

// CLI11 fills plain doubles; an option that was not given stays std::nullopt in the fit options.
struct OptionalNumber {
  double value = 0.0;
  CLI::Option* option = nullptr;
  std::optional<double> Get() const {
    return option->count() > 0 ? std::optional<double>(value) : std::nullopt;
  }
};

struct FitFlags {
  fit::FitCommandOptions options;
  OptionalNumber speed, chord, span, area, omega, reduced_frequency, amplitude_deg, amplitude_m, phase_deg;
  OptionalNumber alpha_min, alpha_max, s_min, s_max, kp;
  std::string format = "png";  // the fit figure's formats (with the renderer)
};

void AddNumber(CLI::App* app, OptionalNumber* n, const std::string& flag, const std::string& help) {
  n->option = app->add_option(flag, n->value, help);
}

}  // namespace

CLI::App* AddFitCommand(CLI::App& app, std::function<int()>* run) {
  auto flags = std::make_shared<FitFlags>();
  fit::FitCommandOptions& o = flags->options;
  CLI::App* fit = app.add_subcommand(
      "fit", "Fit derivatives, lift curves or indicial responses to run histories (writes fit_KIND.json/.csv)");
  fit->add_option("kind", o.kind, "pitch-damping | heave | lift-curve | indicial | rate-slope")
      ->required()
      ->check(CLI::IsMember(fit::FitCommandOptions::Kinds()));
  fit->add_option("inputs", o.inputs, "run directories (history.csv + case.yaml), sweep directories (sweep.csv) or CSV files")->required();
  fit->add_option("--column", o.columns, "coefficient column to fit (repeatable); default by kind")
      ->expected(1)
      ->allow_extra_args(false)  // one value per flag, so INPUTS after it stay positional
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  fit->add_option("--motion-column", o.motion_column,
                  "motion column (default alpha_deg/theta_deg for pitch, heave_m/z0_m for heave)");
  fit->add_option("--alpha-column", o.alpha_column,
                  "lift-curve: incidence column [deg] (default alpha_deg; a sweep's varied column)");
  fit->add_option("--rate-column", o.rate_column,
                  "rate-slope: rate column [deg/s] (default phi_rate_deg_s; a sweep's varied column)");
  fit->add_option("--s-column", o.s_column, "indicial: distance column in semi-chords (default 2*Vt_over_c)");
  fit->add_option("--cycles-skip", o.cycles_skip, "start-up cycles to drop (default: detected)");
  fit->add_option("--harmonics", o.harmonics, "harmonics in the oscillation fit")->capture_default_str();
  fit->add_flag("--fit-omega", o.fit_omega, "fit the frequency too");
  AddNumber(fit, &flags->speed, "--speed", "flight speed V [m/s]");
  AddNumber(fit, &flags->chord, "--chord", "reference chord c [m]");
  AddNumber(fit, &flags->span, "--span", "reference span b [m] (rate-slope)");
  AddNumber(fit, &flags->area, "--area", "reference area S [m^2] (--export; default the case's reference.area)");
  AddNumber(fit, &flags->omega, "--omega", "motion frequency [rad/s]");
  AddNumber(fit, &flags->reduced_frequency, "--reduced-frequency", "k = omega c / (2V)");
  AddNumber(fit, &flags->amplitude_deg, "--amplitude-deg", "pitch amplitude [deg]");
  AddNumber(fit, &flags->amplitude_m, "--amplitude-m", "heave amplitude [m]");
  AddNumber(fit, &flags->phase_deg, "--phase-deg", "motion phase: motion = A sin(omega t + phase) [deg]");
  fit->add_option("--rates", o.rates_deg_s, "rate-slope: one rate per input [deg/s], comma separated")
      ->delimiter(',')
      ->expected(1)
      ->allow_extra_args(false)  // one value per flag, so INPUTS after it stay positional
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  fit->add_option("--model", o.model, "lift-curve: linear | polhamus")->capture_default_str()
      ->check(CLI::IsMember({"linear", "polhamus"}));
  AddNumber(fit, &flags->kp, "--kp",
            "lift-curve --model polhamus: hold Kp at this value and fit Kv alone (Kp from the "
            "attached-flow slope, as Polhamus took it from potential theory)");
  fit->add_option("--kp-from", o.kp_from,
                  "lift-curve --model polhamus: hold Kp at CL / (sin a cos^2 a) of this attached-flow "
                  "run or sweep at its smallest nonzero alpha, and fit Kv alone")
      ->allow_extra_args(false);
  AddNumber(fit, &flags->alpha_min, "--alpha-min", "lift-curve: smallest alpha used [deg]");
  AddNumber(fit, &flags->alpha_max, "--alpha-max", "lift-curve: largest alpha used [deg]");
  AddNumber(fit, &flags->s_min, "--s-min", "indicial: smallest s used [semi-chords]");
  AddNumber(fit, &flags->s_max, "--s-max", "indicial: largest s used [semi-chords]");
  fit->add_option("--tail-rows", o.tail_rows, "rows averaged for a run's final value")->capture_default_str();
  fit->add_option("--where", o.where, "sweep inputs: only the points whose KEY column reads VALUE, KEY=VALUE; repeatable")
      ->allow_extra_args(false);
  fit->add_option("--export", o.exports,
                  "also write the derivatives for jsbsim (fit_KIND.jsbsim.xml), avl (fit_KIND.st) or csv "
                  "(fit_KIND.derivatives.csv); comma separated or repeated")
      ->delimiter(',')
      ->expected(1)
      ->allow_extra_args(false)  // one value per flag, so INPUTS after it stay positional
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->check(CLI::IsMember(fit::ExportFormatNames()));
#ifdef UPANEL_HAVE_RENDER
  fit->add_option("--format", flags->format,
                  "figure formats, comma separated: png (always written), pdf, svg")
      ->capture_default_str();
#endif
  fit->add_option("--out", o.out_dir, "output directory (default: the first input's directory)");

  fit->callback([flags, run] {
    fit::FitCommandOptions& o = flags->options;
    o.speed = flags->speed.Get();
    o.chord = flags->chord.Get();
    o.span = flags->span.Get();
    o.area = flags->area.Get();
    o.omega = flags->omega.Get();
    o.reduced_frequency = flags->reduced_frequency.Get();
    o.amplitude_deg = flags->amplitude_deg.Get();
    o.amplitude_m = flags->amplitude_m.Get();
    o.phase_deg = flags->phase_deg.Get();
    o.kp = flags->kp.Get();
    o.alpha_min_deg = flags->alpha_min.Get();
    o.alpha_max_deg = flags->alpha_max.Get();
    o.s_min = flags->s_min.Get();
    o.s_max = flags->s_max.Get();
#ifdef UPANEL_HAVE_RENDER
    std::vector<render::VectorFormat> formats;
    std::string format_error;
    if (!ParseChartFormats(flags->format, &formats, &format_error)) {
      throw CLI::ValidationError("--format", format_error);
    }
#endif
    *run = [flags
#ifdef UPANEL_HAVE_RENDER
             , formats
#endif
    ] {
      const int status = fit::RunFitCommand(flags->options, std::cout, std::cerr);
#ifdef UPANEL_HAVE_RENDER
      // With the renderer: a PNG of data and fit beside the report.
      if (status == 0) {
        const fit::FitCommandOptions& o = flags->options;
        std::filesystem::path dir = o.out_dir;
        if (dir.empty()) {
          const std::filesystem::path first = o.inputs.front();
          dir = std::filesystem::is_directory(first) ? first : first.parent_path();
        }
        std::vector<std::string> written;
        std::string error;
        if (WriteFitFigures((dir / ("fit_" + o.kind + ".csv")).string(), dir.string(), &written,
                            &error, formats) != 0) {
          std::cerr << "upanel fit " << o.kind << ": figure: " << error << "\n";
          return 1;
        }
        std::cout << "wrote";
        for (const std::string& w : written) std::cout << " " << w;
        std::cout << " in " << dir.string() << "\n";
      }
#endif
      return status;
    };
  });
  return fit;
}

}  // namespace upanel
