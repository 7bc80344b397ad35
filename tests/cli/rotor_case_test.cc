// The case file's rotor: each blade a component turning with the hub, the resolved case loading
// back to the same mesh (nodes bit for bit) and frames, the reference values a rotor implies
// when the file gives none, revolutions counted at the rotor's rate, and a rotor case at zero
// flight speed that still has a speed scale.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "solver/case_io/case_file.h"
#include "solver/simulation/simulation.h"
#include "tests/cli/cli_test_util.h"

namespace upanel {
namespace {

using namespace cli_test;

// A tapered, twisted, preconed three-bladed main rotor on a tilted axis (given unnormalised)
// turning ccw at 300 rpm, and a thin flat two-bladed tail rotor turning cw at 150 rad/s about
// -y, every other setting left to its default; the body does not fly.
const char kRotors[] =
    "name: rotors\n"
    "geometry:\n"
    "  - rotor:\n"
    "      name: main\n"
    "      blades: 3\n"
    "      radius: 2\n"
    "      root_cutout: 0.25\n"
    "      root_chord: 0.2\n"
    "      tip_chord: 0.12\n"
    "      airfoil: naca0012\n"
    "      collective_deg: 8\n"
    "      twist_deg: -10\n"
    "      precone_deg: 2.5\n"
    "      hub: [0.3, 0, 1.2]\n"
    "      axis: [0.1, 0, 1]\n"
    "      rpm: 300\n"
    "      chordwise_panels: 4\n"
    "      spanwise_panels: 3\n"
    "  - rotor:\n"
    "      name: tail\n"
    "      blades: 2\n"
    "      radius: 0.4\n"
    "      chord: 0.05\n"
    "      airfoil: flat\n"
    "      thin: true\n"
    "      hub: [6, 0.3, 1]\n"
    "      axis: [0, -2, 0]\n"
    "      omega: 150\n"
    "      direction: cw\n"
    "      chordwise_panels: 3\n"
    "      spanwise_panels: 2\n"
    "motion:\n"
    "  speed: 0\n"
    "simulation:\n"
    "  steps: 2\n";

constexpr double kMainOmega = 300.0 * 2.0 * kPi / 60.0;

std::string Resolved(const Case& c) {
  std::ostringstream out;
  WriteResolvedCase(c, out);
  return out.str();
}

TEST(RotorCase, EachBladeIsALiftingComponentTurningWithTheHub) {
  const Case c = LoadCaseFromString(kRotors, "rotors.yaml");
  EXPECT_EQ(c.ComponentNames(), (std::vector<std::string>{"main.blade1", "main.blade2",
                                                          "main.blade3", "tail.blade1",
                                                          "tail.blade2"}));
  ASSERT_EQ(c.mesh.shedding_lines.size(), 5u);
  EXPECT_EQ(c.mesh.shedding_lines[3].name, "tail.blade1.te");
  const Vec3 main_axis = Vec3(0.1, 0.0, 1.0).normalized();
  for (int k = 0; k < 5; ++k) {
    const Component& comp = c.mesh.components[k];
    const bool main = k < 3;
    EXPECT_TRUE(comp.lifting);
    EXPECT_EQ(comp.thin, !main);
    EXPECT_EQ(comp.strips.size(), main ? 3u : 2u);
    std::string error;
    EXPECT_TRUE(comp.frame.IsValid(&error)) << error;
    EXPECT_EQ(comp.frame.hub_body, main ? Vec3(0.3, 0.0, 1.2) : Vec3(6.0, 0.3, 1.0));
    EXPECT_LT((comp.frame.axis_body - (main ? main_axis : Vec3(0.0, -1.0, 0.0))).norm(), 1e-15);
    EXPECT_EQ(comp.frame.omega, main ? kMainOmega : -150.0);
  }
  const CaseRotor& main = std::get<CaseRotor>(c.components[0]);
  EXPECT_TRUE(main.from_rpm);
  EXPECT_EQ(main.omega, kMainOmega);
  const CaseRotor& tail = std::get<CaseRotor>(c.components[1]);
  EXPECT_EQ(tail.root_cutout, 0.2);
  EXPECT_EQ(tail.root_chord, 0.05);
  EXPECT_EQ(tail.tip_chord, 0.05);
  EXPECT_EQ(tail.direction, RotorDirection::kCw);
  EXPECT_EQ(tail.spanwise_spacing, Spacing::kCosine);
}

TEST(RotorCase, TheResolvedCaseLoadsBackToTheSameMeshAndFrames) {
  const Case c = LoadCaseFromString(kRotors, "rotors.yaml");
  const std::string written = Resolved(c);
  for (const char* line : {"    rpm: 300  # omega 31.41592653589793 rad/s\n", "    omega: 150\n",
                           "    direction: cw\n", "    direction: ccw\n", "    root_chord: 0.2\n",
                           "    tip_chord: 0.12\n",
                           "    chord: 0.05\n", "    root_cutout: 0.2\n", "    precone_deg: 0\n",
                           "    spanwise_spacing: cosine\n", "    airfoil: flat\n"}) {
    EXPECT_NE(written.find(line), std::string::npos) << line << written;
  }
  const Case back = LoadCaseFromString(written, "resolved.yaml");
  EXPECT_EQ(back.mesh.nodes_body, c.mesh.nodes_body);
  EXPECT_EQ(back.mesh.panels, c.mesh.panels);
  ASSERT_EQ(back.mesh.components.size(), c.mesh.components.size());
  for (size_t k = 0; k < c.mesh.components.size(); ++k) {
    const ComponentFrame& a = c.mesh.components[k].frame;
    const ComponentFrame& b = back.mesh.components[k].frame;
    EXPECT_EQ(b.hub_body, a.hub_body);
    EXPECT_EQ(b.axis_body, a.axis_body);
    EXPECT_EQ(b.omega, a.omega);
    EXPECT_EQ(back.mesh.components[k].name, c.mesh.components[k].name);
  }
  EXPECT_EQ(back.simulation_options.reference.area, c.simulation_options.reference.area);
  EXPECT_EQ(back.simulation_options.reference.point_body, c.simulation_options.reference.point_body);
  EXPECT_EQ(Resolved(back), written);
}

TEST(RotorCase, ReferenceValuesTheFileLeavesOutComeFromTheFirstRotor) {
  const Case c = LoadCaseFromString(kRotors, "rotors.yaml");
  const CaseReference& r = c.reference;
  EXPECT_DOUBLE_EQ(r.area, kPi * 4.0);          // pi R^2
  EXPECT_DOUBLE_EQ(r.chord, 0.16);              // the blade's mean chord
  EXPECT_DOUBLE_EQ(r.span, 2.0);                // R
  EXPECT_DOUBLE_EQ(r.speed, kMainOmega * 2.0);  // omega R
  EXPECT_EQ(r.point, Vec3(0.3, 0.0, 1.2));      // the hub
  EXPECT_EQ(c.simulation_options.reference.speed, r.speed);
  EXPECT_EQ(c.simulation_options.reference.point_body, r.point);
  // Written into the resolved case.
  const std::string written = Resolved(c);
  EXPECT_NE(written.find("  point: [0.3, 0, 1.2]\n"), std::string::npos) << written;

  // What the file gives wins, a zero included for the point (0 elsewhere means "derive it").
  const Case given = LoadCaseFromString(kRotors, "rotors.yaml",
                                        {"reference.area=3", "reference.point=[0, 0, 0]",
                                         "reference.speed=0"});
  EXPECT_EQ(given.reference.area, 3.0);
  EXPECT_EQ(given.reference.point, Vec3::Zero());
  EXPECT_DOUBLE_EQ(given.reference.speed, kMainOmega * 2.0);
  EXPECT_DOUBLE_EQ(given.reference.chord, 0.16);
}

TEST(RotorCase, HistoryCountsTheFirstRotorsRevolutions) {
  const Case c = LoadCaseFromString(kRotors, "rotors.yaml");
  EXPECT_TRUE(c.RotationDominated());
  EXPECT_EQ(c.RevolutionRate(), kMainOmega);
  // Reduced frequencies refer to the reference chord, here the blade's mean chord.
  EXPECT_DOUBLE_EQ(c.FrequencyChord(), 0.16);
  // A case without a rotor keeps its derived (zero) reference values.
  const Case wing = LoadCase(CaseData("coarse_wing.yaml"));
  EXPECT_FALSE(wing.RotationDominated());
  EXPECT_EQ(wing.reference.area, 0.0);
  EXPECT_EQ(wing.reference.speed, 0.0);
}

TEST(RotorCase, AtZeroFlightSpeedTheTipSpeedIsTheSpeedScale) {
  const Case c = LoadCaseFromString(kRotors, "rotors.yaml");
  EXPECT_EQ(c.motion.speed, 0.0);
  std::unique_ptr<Simulation> sim;
  ASSERT_NO_THROW(sim = std::make_unique<Simulation>(c.mesh, Motion(c.motion_options),
                                                     c.simulation_options));
  EXPECT_EQ(sim->options().reference.speed, kMainOmega * 2.0);
}

TEST(RotorCase, BladesHaveSectionStripsAndBodiesNone) {
  const Case c = LoadCaseFromString(kRotors, "rotors.yaml",
                                    {"outputs.sections=true", "outputs.chordwise_stations=[1.5]"});
  EXPECT_TRUE(c.outputs.sections);
  try {
    LoadCaseFromString("name: pod\ngeometry:\n  - body: {sphere: {radius: 1}}\n"
                       "motion: {speed: 1}\nsimulation: {steps: 1}\noutputs: {sections: true}\n",
                       "pod.yaml");
    ADD_FAILURE() << "a body alone has no section strips";
  } catch (const CaseError& e) {
    EXPECT_EQ(std::string(e.what()),
              "pod.yaml:6:21: outputs.sections: expected false (only wings and rotors have section "
              "strips), got 'true'");
  }
}

}  // namespace
}  // namespace upanel
