// Malformed case files: each must be rejected with one exact, positioned message, by LoadCase
// and by `upanel run` (exit status 1, the message alone on stderr), and nothing may be written:
// an absent output folder stays absent, an existing one keeps exactly what it held.
#include <gtest/gtest.h>

#include "solver/case_io/case_file.h"
#include "tests/cli/cli_test_util.h"

namespace upanel {
namespace {

using namespace cli_test;

// A valid 3-D case; the malformed ones below edit it. Line numbers, for the expected messages:
//  1 name   2 geometry   3 - wing   4 airfoil   5 span   6 root_chord   7 chordwise_panels
//  8 spanwise_panels   9 motion   10 speed   11 alpha_deg   12 simulation   13 steps
const char kValid3D[] =
    "name: bad_case\n"
    "geometry:\n"
    "  - wing:\n"
    "      airfoil: naca0012\n"
    "      span: 6\n"
    "      root_chord: 1\n"
    "      chordwise_panels: 4\n"
    "      spanwise_panels: 2\n"
    "motion:\n"
    "  speed: 10\n"
    "  alpha_deg: 5\n"
    "simulation:\n"
    "  steps: 5\n";

// A valid 2-D case: 1 name  2 mode  3 geometry  4 airfoil  5 panels  6 motion  7 speed
// 8 simulation  9 steps
const char kValid2D[] =
    "name: bad_2d\n"
    "mode: 2d\n"
    "geometry:\n"
    "  airfoil: naca0012\n"
    "  panels: 40\n"
    "motion:\n"
    "  speed: 1\n"
    "simulation:\n"
    "  steps: 5\n";

// A valid rotor case: 1 name  2 geometry  3 - rotor  4 blades  5 radius  6 chord  7 airfoil
// 8 rpm  9 chordwise_panels  10 spanwise_panels  11 simulation  12 steps
const char kValidRotor[] =
    "name: bad_rotor\n"
    "geometry:\n"
    "  - rotor:\n"
    "      blades: 2\n"
    "      radius: 1\n"
    "      chord: 0.1\n"
    "      airfoil: naca0012\n"
    "      rpm: 600\n"
    "      chordwise_panels: 4\n"
    "      spanwise_panels: 2\n"
    "simulation:\n"
    "  steps: 2\n";

// `text` with its first `from` replaced by `to`.
std::string Edit(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  if (at == std::string::npos) ADD_FAILURE() << "no '" << from << "' in the case to edit";
  else text.replace(at, from.size(), to);
  return text;
}

struct Malformed {
  std::string name;
  std::string yaml;
  // The message after the case file's path; "{DIR}" stands for the folder holding the case.
  std::string expected;
};

// Names the case in test listings instead of dumping its bytes.
void PrintTo(const Malformed& m, std::ostream* os) { *os << m.name; }

std::string ReplaceAll(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
    s.replace(at, from.size(), to);
  }
  return s;
}

// A valid wing-body case: 1 name  2 geometry  3 - fuselage  4 sections  5 first  6 second
// 7 nose  8 circumferential_panels  9 - wing  10 airfoil  11 span  12 root_chord  13 position
// 14 chordwise_panels  15 spanwise_panels  16 joined_to  17 transpiration  18 - patch
// 19 motion  20 speed  21 alpha_deg  22 simulation  23 steps
const char kValidWingBody[] =
    "name: bad_wing_body\n"
    "geometry:\n"
    "  - fuselage:\n"
    "      sections:\n"
    "        - {x: 0, width: 1, height: 1}\n"
    "        - {x: 4, width: 1, height: 1}\n"
    "      nose: {shape: pointed, length: 1}\n"
    "      circumferential_panels: 12\n"
    "  - wing:\n"
    "      airfoil: naca0012\n"
    "      span: 6\n"
    "      root_chord: 1\n"
    "      position: [1.5, 0, 0]\n"
    "      chordwise_panels: 4\n"
    "      spanwise_panels: 2\n"
    "      joined_to: fuselage\n"
    "transpiration:\n"
    "  - {name: exhaust, component: fuselage, face: base, velocity_ratio: 0.5}\n"
    "motion:\n"
    "  speed: 10\n"
    "  alpha_deg: 5\n"
    "simulation:\n"
    "  steps: 5\n";

std::vector<Malformed> MalformedCases() {
  const std::string v = kValid3D;
  const std::string wb = kValidWingBody;
  return {
      // Fuselages, joined wings and transpiration patches.
      {"FuselageSectionsIncreaseInX", Edit(wb, "{x: 4, width", "{x: -1, width"),
       ":6:15: geometry.0.fuselage.sections.1.x: expected an x greater than the previous section's (0), got -1"},
      {"FuselageEndIsPointedRoundedOrFlat", Edit(wb, "shape: pointed", "shape: blunt"),
       ":7:21: geometry.0.fuselage.nose.shape: expected pointed, rounded or flat, got 'blunt'"},
      {"PointedNoseNeedsALength", Edit(wb, "{shape: pointed, length: 1}", "{shape: pointed}"),
       ":7:7: geometry.0.fuselage.nose.length: expected a number > 0 [m] (the length of a pointed or "
       "rounded end), got nothing"},
      {"OnlyAFlatBaseSheds",
       Edit(wb, "      circumferential_panels: 12\n",
            "      base: {shape: rounded, length: 1, shed: true}\n      circumferential_panels: 12\n"),
       ":8:47: geometry.0.fuselage.base.shed: expected shed only on a flat base (its rim is where "
       "the wake leaves), got a rounded base"},
      {"ANoseDoesNotShed", Edit(wb, "{shape: pointed, length: 1}", "{shape: flat, shed: true}"),
       ":7:27: geometry.0.fuselage.nose.shed: expected one of shape, length, got unknown key 'shed'"},
      {"FuselageCircumferentialPanelsAreEven", Edit(wb, "circumferential_panels: 12", "circumferential_panels: 13"),
       ":8:31: geometry.0.fuselage.circumferential_panels: expected an even integer >= 6, got 13"},
      {"JoinedToNamesAFuselage", Edit(wb, "joined_to: fuselage", "joined_to: body"),
       ":16:18: geometry.1.wing.joined_to: expected the name of the fuselage listed just before this "
       "wing (or before its other joined wings); fuselages: fuselage, got 'body'"},
      {"JoinedWingMustBeMirrored", Edit(wb, "      joined_to", "      mirror: false\n      joined_to"),
       ":16:15: geometry.1.wing.mirror: expected mirror: true for a wing joined to a fuselage, got "
       "false"},
      {"JoinedWingMustReachTheBody", Edit(wb, "position: [1.5, 0, 0]", "position: [1.5, 0, 0.8]"),
       ":9:5: geometry.1.wing: expected a wing that can join fuselage 'fuselage', got root contour "
       "point 0 at (2.5, 0, 0.8) outside fuselage fuselage (the wing's root section, on y = 0, must "
       "lie inside the body for the wing to meet its side)"},
      {"TranspirationNamesAComponent", Edit(wb, "component: fuselage", "component: fuse"),
       ":18:32: transpiration.0.component: expected a component of the mesh (fuselage, wing), got "
       "'fuse'"},
      {"TranspirationFaceMustExist", Edit(wb, "face: base", "face: nose"),
       ":18:48: transpiration.0.face: expected a face of 'fuselage' (base), got 'nose'"},
      {"TranspirationNeedsOneVelocity", Edit(wb, "velocity_ratio: 0.5", "velocity_ratio: 0.5, normal_velocity: 3"),
       ":18:5: transpiration.0: expected exactly one of velocity_ratio (of motion.speed) or "
       "normal_velocity [m/s], outward positive, got both"},
      {"TranspirationBoxMustHoldAPanel", Edit(wb, "face: base", "box: {min: [10, 0, 0], max: [11, 1, 1]}"),
       ":18:42: transpiration.0.box: expected a box holding the centroid of at least one panel of "
       "'fuselage', got none inside"},
      {"FrameViewMustBeAPreset", Edit(v, "  steps: 5\n", "  steps: 5\noutputs:\n  view: diagonal\n"),
       ":15:9: outputs.view: expected one of iso, top, front, side, got 'diagonal'"},
      {"CameraNeedsSixNineOrTenNumbers",
       Edit(v, "  steps: 5\n", "  steps: 5\noutputs:\n  camera: [1, 2, 3, 4, 5]\n"),
       ":15:3: outputs.camera: expected a list of 6, 9 or 10 numbers: position, focal point [m, "
       "inertial], view up, view angle [deg] (or [] for the view preset), got a list of 5 items"},
      {"ImageSizeInPixels", Edit(v, "  steps: 5\n", "  steps: 5\noutputs:\n  image_size: [1024, 8]\n"),
       ":15:22: outputs.image_size.1: expected a list of two integers [width, height] in 16..16384 "
       "pixels, got 8"},
      {"UnknownTopLevelKeySuggestsTheClosest", Edit(v, "simulation:", "simulaton:"),
       ":12:1: simulaton: expected one of name, mode, geometry, motion, reference, simulation, "
       "outputs, transpiration, sweep, got unknown key 'simulaton' (did you mean 'simulation'?)"},
      {"UnknownSimulationKeySuggestsSteps", Edit(v, "steps: 5", "stepz: 5"),
       ":13:3: simulation.stepz: expected one of steps, time_step, wake, far_field_factor, "
       "max_node_step_chords, compressibility, speed_of_sound, checkpoint_every, got unknown key "
       "'stepz' (did you mean 'steps'?)"},
      {"UnknownWingKeySuggestsRootChord", Edit(v, "root_chord: 1", "chord: 1"),
       ":6:7: geometry.0.wing.chord: expected one of name, airfoil, span, root_chord, taper, "
       "sweep_deg, dihedral_deg, twist_deg, incidence_deg, position, mirror, thin, "
       "chordwise_panels, spanwise_panels, chordwise_spacing, spanwise_spacing, sections, "
       "planform, aspect_ratio, le_sweep_deg, shedding, separation_lines, joined_to, got unknown "
       "key 'chord' (did you mean 'root_chord'?)"},
      // Delta planforms and leading-edge shedding.
      {"AspectRatioNeedsADelta", Edit(v, "root_chord: 1\n", "root_chord: 1\n      aspect_ratio: 1\n"),
       ":7:21: geometry.0.wing.aspect_ratio: expected no aspect_ratio or le_sweep_deg unless "
       "planform: delta (use span and sweep_deg), got one"},
      {"DeltaTakesNoSpan", Edit(v, "      span: 6\n", "      span: 6\n      planform: delta\n      thin: true\n"),
       ":5:13: geometry.0.wing.span: expected no span with planform: delta (aspect_ratio or "
       "le_sweep_deg and root_chord give it), got one"},
      {"DeltaNeedsAspectRatioOrSweep",
       Edit(Edit(v, "naca0012", "flat"), "      span: 6\n", "      planform: delta\n      thin: true\n"),
       ":3:5: geometry.0.wing.aspect_ratio: expected exactly one of aspect_ratio or le_sweep_deg "
       "for planform: delta, got neither"},
      {"PlanformIsTaperedOrDelta", Edit(v, "      span: 6\n", "      span: 6\n      planform: ogee\n"),
       ":6:17: geometry.0.wing.planform: expected tapered or delta, got 'ogee'"},
      {"ConingIsAboutBodyXOrTheWind",
       Edit(v, "  alpha_deg: 5\n", "  alpha_deg: 5\n  coning: {rate_deg_s: 10, about: nose}\n"),
       ":12:35: motion.coning.about: expected body_x or wind, got 'nose'"},
      {"SheddingNeedsTheTrailingEdge",
       Edit(v, "root_chord: 1\n", "root_chord: 1\n      shedding: [leading_edge]\n"),
       ":7:7: geometry.0.wing.shedding: expected trailing_edge in the list (a lifting wing always "
       "sheds from its trailing edge), got a list of 1 item"},
      {"SheddingKnowsItsEdges",
       Edit(v, "root_chord: 1\n", "root_chord: 1\n      shedding: [trailing_edge, apex]\n"),
       ":7:33: geometry.0.wing.shedding.1: expected trailing_edge or leading_edge, got 'apex'"},
      {"SeparationLinePointOffTheWing",
       Edit(v, "root_chord: 1\n", "root_chord: 1\n      separation_lines: [[[0, 3, 0], [0.3, 0, 0.5]]]\n"),
       ":7:38: geometry.0.wing.separation_lines.0.1: expected a point within 0.0876412 m of a node "
       "of 'wing' (a tenth of the node's mean edge length), got [0.3, 0, 0.5], 0.47733 m from the "
       "nearest node [0.139359, 0, 0.0505134]"},
      {"MissingNameIsRequired", Edit(v, "name: bad_case\n", ""),
       ":1:1: name: expected a name of letters, digits, '_' and '-', got nothing"},
      {"NameWithSpacesIsRejected", Edit(v, "name: bad_case", "name: bad case!"),
       ":1:7: name: expected a name of letters, digits, '_' and '-', got 'bad case!'"},
      {"MissingStepsIsRequired", Edit(v, "steps: 5", "time_step: 0.1"),
       ":12:1: simulation.steps: expected an integer >= 1, got nothing"},
      {"StepsMustBeAnInteger", Edit(v, "steps: 5", "steps: ten"),
       ":13:10: simulation.steps: expected an integer >= 1, got 'ten'"},
      {"ZeroStepsAreRejected", Edit(v, "steps: 5", "steps: 0"),
       ":13:10: simulation.steps: expected an integer >= 1, got 0"},
      {"SpanMustBeANumber", Edit(v, "span: 6", "span: six"),
       ":5:13: geometry.0.wing.span: expected a number > 0, got 'six'"},
      {"NegativeChordIsRejected", Edit(v, "root_chord: 1", "root_chord: -1"),
       ":6:19: geometry.0.wing.root_chord: expected a number > 0, got -1"},
      {"OneChordwisePanelIsTooFew", Edit(v, "chordwise_panels: 4", "chordwise_panels: 1"),
       ":7:25: geometry.0.wing.chordwise_panels: expected an integer >= 2, got 1"},
      {"NegativeTaperIsRejected", Edit(v, "root_chord: 1\n", "root_chord: 1\n      taper: -0.5\n"),
       ":7:14: geometry.0.wing.taper: expected a number >= 0 (0: a pointed tip), got -0.5"},
      // A flat plate and a pointed tip are for thin wings; a thin wing's taper is >= 0.
      {"FlatAirfoilNeedsAThinWing", Edit(v, "naca0012", "flat"),
       ":4:16: geometry.0.wing.airfoil: expected nacaXXXX (four digits), {file: PATH} or {bevelled_plate: "
       "{thickness, bevel}} on a thick wing (airfoil: flat needs thin: true), got 'flat'"},
      {"FlatSectionAirfoilNeedsAThinWing",
       Edit(Edit(v, "      span: 6\n      root_chord: 1\n", ""), "  - wing:\n",
            "  - wing:\n      sections: [{le: [0, 0, 0], chord: 1}, {le: [0, 3, 0], chord: 1, "
            "airfoil: flat}]\n"),
       ":4:80: geometry.0.wing.sections.1.airfoil: expected nacaXXXX (four digits), {file: PATH} or "
       "{bevelled_plate: {thickness, bevel}} on a thick wing (airfoil: flat needs thin: true), got 'flat'"},
      {"ThinWingTaperMustNotBeNegative",
       Edit(v, "root_chord: 1\n", "root_chord: 1\n      thin: true\n      taper: -0.5\n"),
       ":8:14: geometry.0.wing.taper: expected a number >= 0 (0: a pointed tip), got -0.5"},
      {"ThinMustBeTrueOrFalse", Edit(v, "root_chord: 1\n", "root_chord: 1\n      thin: yes please\n"),
       ":7:13: geometry.0.wing.thin: expected true or false, got 'yes please'"},
      {"ThinWingChordZeroOnlyAtATip",
       Edit(Edit(v, "      span: 6\n      root_chord: 1\n", "      thin: true\n"), "  - wing:\n",
            "  - wing:\n      sections: [{le: [0, 0, 0], chord: 0}, {le: [0, 3, 0], chord: 1}]\n"),
       ":3:5: geometry.0.wing: expected a wing the builder accepts, got WingOptions: "
       "sections[0].chord is 0, but a wing may come to a point only at a tip (the first or "
       "the last section; the last when mirror is set)"},
      {"TwoDimensionalAirfoilCannotBeFlat", Edit(kValid2D, "naca0012", "flat"),
       ":4:12: geometry.airfoil: expected nacaXXXX (four digits), {file: PATH} or "
       "{bevelled_plate: {thickness, bevel}} (a flat plate is a thin 3-D wing), got 'flat'"},
      {"NacaNeedsFourDigits", Edit(v, "naca0012", "naca00123"),
       ":4:16: geometry.0.wing.airfoil: expected nacaXXXX (four digits), {file: PATH}, "
       "{bevelled_plate: {thickness, bevel}} or flat (thin wings), got 'naca00123'"},
      {"AirfoilFileMustExist", Edit(v, "naca0012", "{file: missing.dat}"),
       ":4:23: geometry.0.wing.airfoil.file: expected an existing Selig airfoil file, got "
       "'missing.dat' ({DIR}/missing.dat does not exist)"},
      {"MotionTableMustExist",
       Edit(Edit(v, "  speed: 10\n", "  table: nope.csv\n"), "  alpha_deg: 5\n", ""),
       ":10:10: motion.table: expected an existing motion table (CSV), got 'nope.csv' "
       "({DIR}/nope.csv does not exist)"},
      {"YamlSyntaxErrorHasAPosition", Edit(v, "alpha_deg: 5", "alpha_deg: [5, 3"),
       ":12:11: expected valid YAML, got a syntax error: end of sequence flow not found"},
      {"ModeIs3dOr2d", Edit(v, "name: bad_case\n", "name: bad_case\nmode: 4d\n"),
       ":2:7: mode: expected 3d or 2d, got '4d'"},
      {"MisspelledComponentSuggestsWing", Edit(v, "- wing:", "- wnig:"),
       ":3:5: geometry.0.wnig: expected wing, body, fuselage, rotor or mesh, got 'wnig' (did you mean 'wing'?)"},
      {"BladesBelongToARotor", Edit(v, "- wing:", "- blade:"),
       ":3:5: geometry.0.blade: expected wing, body, fuselage, rotor or mesh, got 'blade' (blades are a rotor's: "
       "- rotor: {blades: ...})"},
      // Rotors: each setting named, with what it expects.
      {"RotorNeedsARadius", Edit(kValidRotor, "      radius: 1\n", ""),
       ":3:5: geometry.0.rotor.radius: expected a number > 0 [m], got nothing"},
      {"RotorRateIsRpmOrOmegaNotBoth",
       Edit(kValidRotor, "rpm: 600\n", "rpm: 600\n      omega: 60\n"),
       ":9:14: geometry.0.rotor.omega: expected rpm or omega, not both, got both"},
      {"RotorNeedsARate", Edit(kValidRotor, "      rpm: 600\n", ""),
       ":3:5: geometry.0.rotor: expected rpm or omega [rad/s] (the rotation rate), got neither"},
      {"RotorDirectionIsCcwOrCw",
       Edit(kValidRotor, "rpm: 600\n", "rpm: 600\n      direction: clockwise\n"),
       ":9:18: geometry.0.rotor.direction: expected ccw or cw (seen looking down the axis from "
       "its + side; ccw is right-handed about it), got 'clockwise'"},
      {"RotorAxisMustNotBeZero",
       Edit(kValidRotor, "rpm: 600\n", "rpm: 600\n      axis: [0, 0, 0]\n"),
       ":9:7: geometry.0.rotor.axis: expected a nonzero direction [x, y, z] (the rotation "
       "axis), got a vector of length 0"},
      {"RotorCutoutMustBeBelowOne",
       Edit(kValidRotor, "rpm: 600\n", "rpm: 600\n      root_cutout: 1\n"),
       ":9:20: geometry.0.rotor.root_cutout: expected a number in [0, 1) (r/R of the blade "
       "root), got 1"},
      {"RotorChordOrRootAndTipChords",
       Edit(kValidRotor, "chord: 0.1\n", "chord: 0.1\n      tip_chord: 0.05\n"),
       ":7:18: geometry.0.rotor.tip_chord: expected either chord or root_chord and tip_chord, "
       "got both"},
      {"RotorTipChordNeedsARootChord",
       Edit(kValidRotor, "      chord: 0.1\n", "      tip_chord: 0.05\n"),
       ":3:5: geometry.0.rotor.root_chord: expected a number > 0 [m], got nothing"},
      {"RotorNeedsABlade", Edit(kValidRotor, "blades: 2", "blades: 0"),
       ":4:15: geometry.0.rotor.blades: expected an integer >= 1, got 0"},
      {"FlatBladesNeedThinBlades", Edit(kValidRotor, "naca0012", "flat"),
       ":7:16: geometry.0.rotor.airfoil: expected nacaXXXX (four digits), {file: PATH} or {bevelled_plate: "
       "{thickness, bevel}} on a thick blade (airfoil: flat needs thin: true), got 'flat'"},
      {"RotorPitchStaysWithinAQuarterTurn",
       Edit(kValidRotor, "rpm: 600\n",
            "rpm: 600\n      collective_deg: 60\n      twist_deg: -60\n"),
       ":3:5: geometry.0.rotor: expected a rotor the builder accepts, got collective and twist: "
       "the pitch at r/R = 0.2 is 1.62316 rad; it must be within (-pi/2, pi/2) rad"},
      // Rotor chordwise stations are r/R on the blades (root cutout to tip) of a case's rotors.
      {"RotorStationsLieOnTheBlades",
       Edit(kValidRotor, "  steps: 2\n", "  steps: 2\noutputs:\n  rotor_stations: [0.5, 0.1]\n"),
       ":14:25: outputs.rotor_stations.1: expected r/R in [0.2, 1] (root cutout of rotor 'rotor' "
       "to the tip), got 0.1"},
      {"RotorStationsAreAList",
       Edit(kValidRotor, "  steps: 2\n", "  steps: 2\noutputs:\n  rotor_stations: 0.5\n"),
       ":14:19: outputs.rotor_stations: expected a list of radial stations r/R of the rotors' "
       "blades, got 0.5"},
      {"RotorStationsNeedARotor",
       Edit(v, "  steps: 5\n", "  steps: 5\noutputs:\n  rotor_stations: [0.5]\n"),
       ":15:3: outputs.rotor_stations: expected no stations (the case has no rotor), got a list "
       "of 1 item"},
      {"PivotNeedsThreeNumbers", Edit(v, "  speed: 10\n", "  speed: 10\n  pivot: [0.25, 0]\n"),
       ":11:3: motion.pivot: expected a list of 3 numbers [x, y, z], got a list of 2 items"},
      {"HeaveAmplitudeNeedsAFrequency",
       Edit(v, "  speed: 10\n", "  speed: 10\n  heave: {amplitude: 0.1}\n"),
       ":11:3: motion.heave: expected reduced_frequency or omega with a nonzero amplitude, got "
       "neither"},
      {"DuplicateKeyIsRejected", Edit(v, "  steps: 5\n", "  steps: 5\n  steps: 6\n"),
       ":14:3: simulation.steps: expected each key once, got 'steps' a second time"},
      {"NegativeReferenceAreaIsRejected", v + "reference:\n  area: -2\n",
       ":15:9: reference.area: expected a number >= 0 [m^2] (0 derives it), got -2"},
      {"SectionsAndPlanformKeysExcludeEachOther",
       Edit(v, "  - wing:\n",
            "  - wing:\n      sections: [{le: [0, 0, 0], chord: 1}, {le: [0, 3, 0], chord: 1}]\n"),
       ":6:13: geometry.0.wing.span: expected either sections or the planform keys (span, "
       "root_chord, taper, sweep_deg, dihedral_deg, twist_deg), got both"},
      // simulation.wake.newest_row_fraction lies in (0, 1]: zero, beyond one and text are refused.
      {"NewestRowFractionZeroIsRejected",
       Edit(v, "  steps: 5\n", "  steps: 5\n  wake:\n    newest_row_fraction: 0\n"),
       ":15:26: simulation.wake.newest_row_fraction: expected a number in (0, 1] (where a step's shed "
       "vorticity is lumped, in steps of travel), got 0"},
      {"NewestRowFractionAboveOneIsRejected",
       Edit(v, "  steps: 5\n", "  steps: 5\n  wake: {rollup: true, newest_row_fraction: 1.5}\n"),
       ":14:45: simulation.wake.newest_row_fraction: expected a number in (0, 1] (where a step's shed "
       "vorticity is lumped, in steps of travel), got 1.5"},
      {"NewestRowFractionMustBeANumber",
       Edit(v, "  steps: 5\n", "  steps: 5\n  wake:\n    newest_row_fraction: half\n"),
       ":15:26: simulation.wake.newest_row_fraction: expected a number in (0, 1] (where a step's shed "
       "vorticity is lumped, in steps of travel), got 'half'"},
      // simulation.wake.separation_standoff is > 0 (surface_standoff 0 turns the treatment off).
      {"SeparationStandoffZeroIsRejected",
       Edit(v, "  steps: 5\n", "  steps: 5\n  wake:\n    separation_standoff: 0\n"),
       ":15:26: simulation.wake.separation_standoff: expected a number > 0 (the standoff on a thin "
       "wing with a separation line, in sqrt(panel area)), got 0"},
      {"JunctionPotentialPointsZeroIsRejected",
       Edit(v, "  steps: 5\n", "  steps: 5\n  wake:\n    junction_potential_points: 0\n"),
       ":15:32: simulation.wake.junction_potential_points: expected an integer >= 1 (n: a fuselage "
       "under joined wings feels the frozen wake's potential as the mean over n x n points of each "
       "panel; 1: at its centroid), got 0"},
      // simulation.wake.solver is direct or tree; accuracy (the tree's opening angle) in (0, 1).
      {"WakeSolverMustBeDirectOrTree",
       Edit(v, "  steps: 5\n", "  steps: 5\n  wake:\n    solver: fmm\n"),
       ":15:13: simulation.wake.solver: expected one of direct, tree, got 'fmm'"},
      {"WakeAccuracyOfOneIsRejected",
       Edit(v, "  steps: 5\n", "  steps: 5\n  wake: {solver: tree, accuracy: 1}\n"),
       ":14:34: simulation.wake.accuracy: expected a number in (0, 1) (the tree's opening "
       "angle: smaller is more accurate), got 1"},
      {"TwoDimensionalPanelsMustBeEven", Edit(kValid2D, "panels: 40", "panels: 41"),
       ":5:11: geometry.panels: expected an even integer >= 4, got 41"},
      {"TwoDimensionalMotionHasNoPivotVector",
       Edit(kValid2D, "  speed: 1\n", "  speed: 1\n  pivot: [0, 0, 0]\n"),
       ":8:3: motion.pivot: expected one of speed, alpha_deg, pivot_x, heave, pitch, got unknown "
       "key 'pivot' (did you mean 'pivot_x'?)"},
  };
}

class MalformedCaseTest : public ::testing::TestWithParam<Malformed> {};

TEST_P(MalformedCaseTest, IsRejectedWithItsExactMessageAndWritesNothing) {
  const Malformed& m = GetParam();
  ScratchDir scratch;
  const std::string path = (scratch / "case.yaml").string();
  WriteFile(path, m.yaml);
  const std::string expected = path + ReplaceAll(m.expected, "{DIR}", scratch.path().string());

  try {
    LoadCase(path);
    ADD_FAILURE() << "LoadCase accepted the malformed case";
  } catch (const CaseError& e) {
    EXPECT_EQ(e.what(), expected);
  }

  // An absent output folder stays absent.
  const fs::path out = scratch / "out";
  const CommandResult absent = RunUpanel({"run", path, "--out", out.string()}, scratch);
  EXPECT_EQ(absent.exit_code, 1);
  EXPECT_EQ(absent.err, expected + "\n");
  EXPECT_FALSE(fs::exists(out));

  // An existing one keeps exactly what it held.
  fs::create_directories(out);
  WriteFile(out / "history.csv", "an earlier run\n");
  const auto before = FolderContents(out);
  const CommandResult existing = RunUpanel({"run", path, "--out", out.string()}, scratch);
  EXPECT_EQ(existing.exit_code, 1);
  EXPECT_EQ(existing.err, expected + "\n");
  EXPECT_EQ(FolderContents(out), before);
}

INSTANTIATE_TEST_SUITE_P(CaseFile, MalformedCaseTest, ::testing::ValuesIn(MalformedCases()),
                         [](const auto& info) { return info.param.name; });

TEST(CaseFile, MissingCaseFileIsReported) {
  ScratchDir scratch;
  const std::string path = (scratch / "nowhere.yaml").string();
  const CommandResult r = RunUpanel({"run", path, "--out", (scratch / "out").string()}, scratch);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, path + ": expected a readable case file, got no such file\n");
  EXPECT_FALSE(fs::exists(scratch / "out"));
}

}  // namespace
}  // namespace upanel
