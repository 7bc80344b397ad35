// The Caradonna-Tung rotor's blade loading in hover against the experiment (NASA TM-81232,
// theta 8 deg, 1250 rpm; tests/data/caradonna_tung_spanwise_cl_theta8_1250rpm.csv and
// tests/data/caradonna_tung_table17_cp_theta8_1250rpm.csv): the case file
// tests/data/cases/caradonna_tung_hover.yaml (8 chordwise panels a blade, 10 deg steps, ten
// revolutions) with 20 cosine spanwise panels, 4 revolutions of free wake kept and cores growing
// with age (kConverged), run once for all five checks; the gallery's Figs. 7-9 run the same.
//
// What is compared, and how:
// - Section cl on the local speed Omega r (as the experiment's), linear in r/R between the strip
//   centres, averaged over both blades and every step of the last three revolutions. The
//   average, because the instantaneous loading of the free wake moves from step to step (on the
//   case file's 10 strips and 1.5 kept revolutions, inboard by up to +-40 % at single steps, on
//   both blades at once and all along the span: the inflow of the truncated wake and its
//   cylinder, not a local event), while the experiment is a time mean. Cp likewise:
//   BladeChordwise (the case's rotor_stations) at every step of the last three revolutions, both
//   blades, averaged.
// - The Cp difference per station is the RMS of upanel's -Cp, linear in x/c between panel
//   centres on the same surface, minus Table 17's, over the table's points that lie between the
//   first and last panel centre of that surface (no extrapolation towards the leading or
//   trailing edge; 8 cosine panels put the first centre at x/c 0.015, so the table's x/c 0.00
//   and 0.01 points at the stagnation point are left out).
// - After a quarter revolution (9 steps from the impulsive start, the moment of Katz & Maskew's
//   Fig. 6 and gallery/06) the wake is a quarter turn old and induces less downwash than the
//   developed one: the section cl is above its developed value at every station.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "solver/case_io/case_file.h"
#include "solver/case_io/csv_table.h"
#include "solver/loads/blade_chordwise.h"
#include "solver/simulation/simulation.h"
#include "support/blade_section_cl.h"

namespace upanel {
namespace {

constexpr int kStepsPerRevolution = 36;
// The developed loading is the mean over the last three revolutions (revolutions 8-10): on the
// case file's 10 strips and 1.5 kept revolutions one revolution's mean of the inboard cl moved by
// +-6 % from one revolution to the next (r/R 0.50: +12.5, +16.5, +5.4, +17.2, +7.3, +10.2 % over
// the measurement in revolutions 5 to 10).
constexpr int kAveragedRevolutions = 3;
constexpr int kAveragedSteps = kAveragedRevolutions * kStepsPerRevolution;
constexpr int kQuarterRevolution = 9;
// The case file with the three settings the loading converges in (rotor_refinement_test.cc): 20
// cosine strips a blade (the tip stations are set by how finely the tip vortex's roll-up and
// path are resolved: r/R 0.96 +20 / +10 / +7 / +6 / +5 % on 10 / 16 / 20 / 24 / 32 with 4
// revolutions kept) and 4 revolutions of free wake kept (the far-wake cylinder under fewer does
// not stand in fully for the rows it replaces: r/R 0.50 +13 % with 1.5 kept, +0.5 to +5 % with
// 2.5 to 6); and cores that grow with age as a diffusing vortex's (Squire), nu_t = delta nu =
// 3e-4 m^2/s: delta = 1 + a1 Gamma / nu = 19 for this tip vortex (Gamma about 4.2 m^2/s, nu
// 1.5e-5 m^2/s, a1 6.5e-5, Bhagwat & Leishman 2000). Without the growth this run completes too
// (CT 0.00497), but its deep wake's constant 2.4 mm cores let a node run away at 12 deg
// collective (steps 77 and 161 with 1.5 and 4 kept) and with 5 deg steps (step 318); with it all
// three run (CT 0.00884, 0.00860 and 0.00495). The gallery's Figs. 7-9 run the same.
const std::vector<std::string> kConverged = {"geometry.0.rotor.spanwise_panels=20",
                                             "simulation.wake.max_revolutions=4",
                                             "simulation.wake.core_growth_viscosity=3e-4"};

std::string Data(const std::string& name) { return std::string(UPANEL_TEST_DATA_DIR) + "/" + name; }


struct StationLoading {
  double cl_developed = 0.0;  // mean over the last three revolutions, both blades
  double cl_quarter = 0.0;    // after a quarter revolution, both blades
  std::vector<ChordwisePoint> cp_developed;  // mean over the last three revolutions, both blades
  std::vector<ChordwisePoint> cp_last;       // blade 1 at the last step (rotor_chordwise.csv)
};

// The loading at each of the case's rotor_stations, from one run of the case.
struct HoverLoading {
  std::vector<double> stations;
  std::map<double, StationLoading> at;
  // Over the last three revolutions: the mean CT and the mean axial inflow through the disk on Omega R.
  double ct = 0.0, inflow_ratio = 0.0;
  double ct_before = 0.0;  // the mean CT over the three revolutions before (5-7)
  double ct_last = 0.0, ct_ninth = 0.0;  // one revolution's mean CT: the tenth, the ninth
  std::string error;  // why the run stopped, empty when it completed
};

// The axial inflow through the rotor disk on the tip speed, -v.axis / (Omega R), averaged over
// the disk's area: the field of the body, the kept wake and the far-wake cylinder the blades feel
// (InducedVelocity + FarWakeVelocity), at 40 radii (mid-annulus, area-weighted) on the two
// diameters square to the blades (midway between them, away from their bound vortices).
double DiskInflowRatio(const Simulation& sim, const CaseRotor& rotor, double blade_azimuth) {
  constexpr int kRadii = 40;
  std::vector<Vec3> x;
  std::vector<double> weight;
  for (double psi : {blade_azimuth + 0.5 * kPi, blade_azimuth - 0.5 * kPi}) {
    for (int k = 0; k < kRadii; ++k) {
      const double r = (k + 0.5) / kRadii * rotor.radius;
      x.push_back(rotor.hub + r * Vec3(std::cos(psi), std::sin(psi), 0.0));
      weight.push_back(r);
    }
  }
  const std::vector<Vec3> v = sim.InducedVelocity(x), far = sim.FarWakeVelocity(x);
  double sum = 0.0, total = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    sum += -(v[i] + far[i]).dot(rotor.axis) * weight[i];
    total += weight[i];
  }
  return sum / total / (rotor.omega * rotor.radius);
}

HoverLoading RunHover() {
  HoverLoading h;
  const Case c = LoadCase(Data("cases/caradonna_tung_hover.yaml"), kConverged);
  h.stations = c.outputs.rotor_stations;
  const CaseRotor& rotor = *c.FirstRotor();
  const std::vector<int> blades = testing::RotorBlades(c);
  Simulation sim(c.mesh, Motion(c.motion_options), c.simulation_options);
  const int steps = sim.options().steps;
  const double v_ref = sim.options().reference.speed;
  int averaged = 0;
  for (int i = 1; i <= steps; ++i) {
    const StepResult r = sim.Step();
    if (!r.ok) {
      h.error = "stopped at step " + std::to_string(r.step) + ": " + r.message;
      return h;
    }
    const bool last_revolution = i > steps - kAveragedSteps;  // of the averaged ones
    if (!last_revolution && i > steps - 2 * kAveragedSteps)
      h.ct_before += 0.5 * r.total.force_body.z() / kAveragedSteps;
    if (i > steps - kStepsPerRevolution)
      h.ct_last += 0.5 * r.total.force_body.z() / kStepsPerRevolution;
    else if (i > steps - 2 * kStepsPerRevolution)
      h.ct_ninth += 0.5 * r.total.force_body.z() / kStepsPerRevolution;
    if (last_revolution) {
      h.ct += 0.5 * r.total.force_body.z() / kAveragedSteps;  // CZ / 2 on these references
      // Blade 1 starts along +y and turns with the rotor's +z rotation.
      h.inflow_ratio += DiskInflowRatio(sim, rotor, 0.5 * kPi + rotor.omega * r.time) /
                        kAveragedSteps;
    }
    if (i != kQuarterRevolution && !last_revolution) continue;
    const std::vector<SectionLoad> sections = sim.SectionLoads();
    if (last_revolution) ++averaged;
    for (double station : h.stations) {
      StationLoading& l = h.at[station];
      for (int b : blades) {
        const double cl = testing::BladeClAt(sections, b, rotor.radius, station) / blades.size();
        if (i == kQuarterRevolution) l.cl_quarter += cl;
        if (!last_revolution) continue;
        l.cl_developed += cl;
        const BladeStationCut cut = BladeChordwise(sim.mesh(), sim.panels_body(), sim.cp(),
                                                   sections, v_ref, b, rotor.radius, station);
        if (l.cp_developed.empty()) {
          l.cp_developed = cut.points;
          for (ChordwisePoint& p : l.cp_developed) p.cp = 0.0;
        }
        for (size_t k = 0; k < cut.points.size(); ++k)
          l.cp_developed[k].cp += cut.points[k].cp / blades.size();
        if (i == steps && b == blades.front()) l.cp_last = cut.points;
      }
    }
  }
  for (auto& [station, l] : h.at) {
    l.cl_developed /= averaged;
    for (ChordwisePoint& p : l.cp_developed) p.cp /= averaged;
  }
  return h;
}

double MeasuredCl(double station) {
  const CsvTable t = CsvTable::Read(Data("caradonna_tung_spanwise_cl_theta8_1250rpm.csv"));
  const std::vector<double> r = t.NumericColumn("r_over_R"), cl = t.NumericColumn("Cl");
  for (size_t i = 0; i < r.size(); ++i)
    if (std::abs(r[i] - station) < 1e-9) return cl[i];
  ADD_FAILURE() << "no measured Cl at r/R " << station;
  return std::nan("");
}

// RMS of upanel's -Cp minus Table 17's at `station` (see the file comment), and the points used.
double CpRms(const std::vector<ChordwisePoint>& cut, double station, int* used) {
  const CsvTable t = CsvTable::Read(Data("caradonna_tung_table17_cp_theta8_1250rpm.csv"));
  const std::vector<double> r = t.NumericColumn("r_over_R"), x = t.NumericColumn("x_over_c"),
                            minus_cp = t.NumericColumn("minus_Cp");
  double sum = 0.0;
  *used = 0;
  for (int i = 0; i < t.rows(); ++i) {
    if (std::abs(r[i] - station) > 1e-9) continue;
    const bool upper = t.Text(i, t.Find("surface")) == "upper";
    std::vector<std::pair<double, double>> side;
    for (const ChordwisePoint& p : cut)
      if (p.upper == upper) side.push_back({p.x_over_c, -p.cp});
    std::sort(side.begin(), side.end());
    for (size_t k = 0; k + 1 < side.size(); ++k) {
      const auto [a, ya] = side[k];
      const auto [b, yb] = side[k + 1];
      if (x[i] < a || x[i] > b) continue;
      const double d = ya + (yb - ya) * (x[i] - a) / (b - a) - minus_cp[i];
      sum += d * d;
      ++*used;
      break;
    }
  }
  return *used > 0 ? std::sqrt(sum / *used) : std::nan("");
}

// The tolerance, 10 % of the measurement, at every station. Measured (eighteenth
// session, mean of the last three revolutions): +2.0, -3.0, +0.8, +4.9, +8.0 % at r/R 0.50,
// 0.68, 0.80, 0.89, 0.96 (+2.0, -2.9, +1.0, +4.8, +7.4 % without the cores' growth). Before, on
// the case file's own 10 strips and 1.5 revolutions kept: +12.9, +1.8, +4.9, +6.5, +18.3 %, the
// inboard station held up by the short kept wake (its cylinder does not stand in fully for the
// rows it replaces) and the outermost by the coarse tip strips (the strip at r/R 0.952 sat just
// outboard of the preceding blade's tip vortex, whose upwash ten strips overstate);
// rotor_refinement_test.cc has the two studies. One revolution's mean still moves by a few per
// cent at r/R 0.50 (the kept wake's vortices wander), hence the three-revolution mean.
void ExpectSpanwiseClNearTheExperiment(const HoverLoading& h) {
  for (double station : h.stations) {
    const double cl = h.at.at(station).cl_developed, measured = MeasuredCl(station);
    std::printf("r/R %.2f: cl %.4f (mean of the last three revolutions), measured %.4f, %+.1f %%\n",
                station, cl, measured, 100.0 * (cl / measured - 1.0));
    EXPECT_NEAR(cl, measured, 0.10 * measured) << "r/R " << station;
  }
}

// Measured RMS (mean of the last three revolutions, eighteenth session): 0.156, 0.087, 0.117,
// 0.091, 0.078 at r/R 0.50, 0.68, 0.80, 0.89, 0.96 (the last step alone: 0.160, 0.094, 0.119,
// 0.091, 0.078; without the cores' growth the means alike to 0.001); on the case file's own 10
// strips and 1.5 kept 0.151, 0.079, 0.116, 0.091, 0.076: the pressures' difference is not the
// wake's. Largest at 0.50 and 0.80, where the upper surface's suction peak near x/c 0.03 is
// sharper than eight cosine panels resolve. Bounds: about the measured value plus 0.04.
void ExpectChordwiseCpNearTable17(const HoverLoading& h) {
  const std::map<double, double> bound = {{0.50, 0.20}, {0.68, 0.125}, {0.80, 0.16}, {0.89, 0.13},
                                          {0.96, 0.115}};
  for (double station : h.stations) {
    int used = 0, used_last = 0;
    const double rms = CpRms(h.at.at(station).cp_developed, station, &used);
    const double rms_last = CpRms(h.at.at(station).cp_last, station, &used_last);
    std::printf("r/R %.2f: -Cp RMS difference %.4f over %d points of Table 17 (last step alone "
                "%.4f)\n", station, rms, used, rms_last);
    EXPECT_GE(used, 8) << "r/R " << station;
    EXPECT_LT(rms, bound.at(station)) << "r/R " << station;
  }
}

// No measurement exists for the start; the checks are physical bounds. The wake is a quarter turn
// old and induces less downwash than the developed one, so the loading is above the developed
// mean at every station; and it is below the 2-D potential-flow lift of the section at the
// blade's 8 deg, 2 pi (1 + 0.77 t/c) sin(8 deg) = 0.955 (t/c 0.12), which the Wagner growth (4 to
// 9 chords travelled), the tip loss and the starting wake's downwash all reduce. Measured after
// 9 steps: 0.724, 0.641, 0.562, 0.469, 0.358 at r/R 0.50 ... 0.96 (+185 % to +14 % over developed).
void ExpectQuarterRevolutionAboveTheDevelopedHover(const HoverLoading& h) {
  const double two_d = 2.0 * kPi * (1.0 + 0.77 * 0.12) * std::sin(8.0 * kPi / 180.0);
  for (double station : h.stations) {
    const StationLoading& l = h.at.at(station);
    std::printf("r/R %.2f: cl %.4f after a quarter revolution, %.4f developed (%+.1f %%)\n",
                station, l.cl_quarter, l.cl_developed, 100.0 * (l.cl_quarter / l.cl_developed - 1.0));
    EXPECT_GT(l.cl_quarter, l.cl_developed) << "r/R " << station;
    EXPECT_LT(l.cl_quarter, two_d) << "r/R " << station;
  }
}

// Momentum theory: a hovering rotor's mean induced inflow is sqrt(CT / 2) of the tip speed; the
// issue asks 15 %. Measured over the last three revolutions (eighteenth session): 0.0443 against
// 0.0499 at CT 0.00497 (-11.3 %; -10.0 % without the cores' growth; on the case file's 10 strips
// and 1.5 kept 0.0461 against 0.0512, -10.0 %).
void ExpectTheDiskInflowOfMomentumTheory(const HoverLoading& h) {
  const double momentum = std::sqrt(h.ct / 2.0);
  std::printf("disk inflow %.5f of Omega R (mean of the last three revolutions), momentum theory "
              "sqrt(CT/2) = %.5f at CT %.5f (%+.1f %%)\n",
              h.inflow_ratio, momentum, h.ct, 100.0 * (h.inflow_ratio / momentum - 1.0));
  EXPECT_NEAR(h.inflow_ratio, momentum, 0.15 * momentum);
}

// The rotor issue's thrust check: CT within 10 % of the measured 0.00459 (tests/data/
// caradonna_tung_ct_theta8.csv, 1250 rpm), and settled: changing by less than 1 % over the last
// revolution (the tenth's mean on the ninth's) and on three-revolution means (8-10 on 5-7).
// Measured: CT 0.00497 (+8.4 %), the tenth revolution +0.2 % on the ninth, 8-10 +0.5 % on 5-7.
// Without the cores' growth one revolution's mean wandered by up to 2 % until the eleventh (the
// tenth +1.4 % on the ninth); run on to sixteen revolutions (gallery 08) with it, every
// revolution from the ninth on is within 0.8 % of the one before.
void ExpectTheMeasuredThrust(const HoverLoading& h) {
  constexpr double kMeasuredCT = 0.00459;
  std::printf("CT %.5f over revolutions 8-10 (%+.1f %% on the measured %.5f), %+.2f %% from 5-7; "
              "the tenth revolution %.5f, %+.2f %% on the ninth\n",
              h.ct, 100.0 * (h.ct / kMeasuredCT - 1.0), kMeasuredCT, 100.0 * (h.ct / h.ct_before - 1.0),
              h.ct_last, 100.0 * (h.ct_last / h.ct_ninth - 1.0));
  EXPECT_NEAR(h.ct, kMeasuredCT, 0.10 * kMeasuredCT);
  EXPECT_LT(std::abs(h.ct / h.ct_before - 1.0), 0.01);
  EXPECT_LT(std::abs(h.ct_last / h.ct_ninth - 1.0), 0.01);
}

// One run for the five comparisons (CTest runs each discovered test in a process of its own, so
// a fixture shared by several tests would run the 30 s hover once for each).
TEST(CaradonnaTungHover, BladeLoadingAgainstTheExperimentAndAfterAQuarterRevolution) {
  const HoverLoading h = RunHover();
  ASSERT_TRUE(h.error.empty()) << h.error;
  ASSERT_EQ(h.stations.size(), 5u);
  {
    SCOPED_TRACE("thrust, developed hover");
    ExpectTheMeasuredThrust(h);
  }
  {
    SCOPED_TRACE("spanwise cl, developed hover");
    ExpectSpanwiseClNearTheExperiment(h);
  }
  {
    SCOPED_TRACE("chordwise Cp, developed hover");
    ExpectChordwiseCpNearTable17(h);
  }
  {
    SCOPED_TRACE("spanwise cl after a quarter revolution");
    ExpectQuarterRevolutionAboveTheDevelopedHover(h);
  }
  {
    SCOPED_TRACE("disk inflow against momentum theory");
    ExpectTheDiskInflowOfMomentumTheory(h);
  }
}

}  // namespace
}  // namespace upanel
