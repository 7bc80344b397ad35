#include "fit/run_case_values.h"

#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "fit/fit_error.h"

namespace upanel::fit {
namespace {

// A scalar that reads as a number, else nothing (a wrong type is the solver's error to report;
// here it only means the value is not available).
std::optional<double> Number(const YAML::Node& node) {
  if (!node || !node.IsScalar()) return std::nullopt;
  try {
    return node.as<double>();
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

std::optional<double> Positive(const YAML::Node& node) {
  const auto v = Number(node);
  if (v && *v > 0.0) return v;
  return std::nullopt;
}

RunCaseValues::Oscillation ReadOscillation(const YAML::Node& node, const char* amplitude_key) {
  RunCaseValues::Oscillation o;
  if (!node || !node.IsMap()) return o;
  o.present = true;
  o.amplitude = Number(node[amplitude_key]);
  o.mean_deg = Number(node["mean_deg"]);
  o.phase_deg = Number(node["phase_deg"]);
  o.omega = Positive(node["omega"]);
  o.reduced_frequency = Positive(node["reduced_frequency"]);
  return o;
}

// Fills omega from k or k from omega, once speed and chord are known.
void ResolveFrequency(RunCaseValues::Oscillation* o, const std::optional<double>& speed,
                      const std::optional<double>& chord) {
  if (!o->present || !speed || !chord) return;
  if (!o->omega && o->reduced_frequency) o->omega = 2.0 * *o->reduced_frequency * *speed / *chord;
  if (o->omega && !o->reduced_frequency) o->reduced_frequency = *o->omega * *chord / (2.0 * *speed);
}

}  // namespace

RunCaseValues RunCaseValues::Read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw FitError(path + ": cannot open the case file");
  std::ostringstream text;
  text << in.rdbuf();
  return Parse(text.str(), path);
}

RunCaseValues RunCaseValues::Parse(const std::string& text, const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw FitError(path + ":" + std::to_string(e.mark.line + 1) + ":" +
                   std::to_string(e.mark.column + 1) + ": not a YAML case file: " + e.msg);
  }
  if (!root.IsMap()) throw FitError(path + ": not a case file (expected a YAML mapping at the top)");

  RunCaseValues v;
  v.path = path;
  if (root["mode"] && root["mode"].IsScalar()) v.two_d = root["mode"].Scalar() == "2d";

  const YAML::Node motion = root["motion"];
  const YAML::Node reference = root["reference"];
  v.speed = Positive(reference["speed"]);
  if (!v.speed) v.speed = Positive(motion["speed"]);
  if (!v.speed && v.two_d) v.speed = 1.0;  // the 2-D default flight speed

  v.chord = Positive(reference["chord"]);
  const YAML::Node geometry = root["geometry"];
  if (!v.chord && geometry) {
    if (geometry.IsMap()) {
      v.chord = Positive(geometry["chord"]);
      if (!v.chord && v.two_d) v.chord = 1.0;  // the 2-D default chord
    } else if (geometry.IsSequence()) {
      for (const auto& component : geometry) {
        const YAML::Node wing = component["wing"];
        if (!wing) continue;
        v.chord = Positive(wing["root_chord"]);
        if (!v.chord && wing["sections"] && wing["sections"].IsSequence() && wing["sections"].size() > 0) {
          v.chord = Positive(wing["sections"][0]["chord"]);
        }
        break;
      }
    }
  }
  v.span = Positive(reference["span"]);
  v.point_x = Number(reference["point_x"]);

  if (motion && motion.IsMap()) {
    v.pitch = ReadOscillation(motion["pitch"], "amplitude_deg");
    v.heave = ReadOscillation(motion["heave"], "amplitude");
    v.coning_rate_deg_s = Number(motion["coning_rate_deg_s"]);
    if (!v.coning_rate_deg_s && motion["coning"] && motion["coning"].IsMap()) {
      v.coning_rate_deg_s = Number(motion["coning"]["rate_deg_s"]);
    }
  }
  ResolveFrequency(&v.pitch, v.speed, v.chord);
  ResolveFrequency(&v.heave, v.speed, v.chord);
  return v;
}

}  // namespace upanel::fit
