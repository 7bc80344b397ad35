// The Caradonna-Tung hover (tests/data/cases/caradonna_tung_hover.yaml: 2 blades, 8 deg, 1250
// rpm, 1.5 revolutions of free wake kept) refined in span and in time, ten revolutions each,
// with the default wake core (a tenth of the mean chordwise panel at the shedding edges, 2.4 mm).
//
// Until the seventeenth session this test set a 1 cm core (0.052 c): while the blades felt every
// wake row by its potential, 16 cosine spanwise panels stopped as non-physical at step 85, 20
// uniform at step 177 and 5 deg steps at step 218 with the default core (each blade meets the
// root vortices that linger near the rotor plane, a sheet it cuts). With the older rows felt by
// velocity (WakeOptions::potential_rows, own_potential_chords: the defaults) every mesh runs with
// the default core. Measured with the 1 cm core, all rows by potential (thirteenth session):
// CT 0.00532 / 0.00512 / 0.00511 / 0.00510 (10 cosine / 16 cosine / 20 uniform / 5 deg); with the
// 1 cm core and the velocity coupling 0.00537 / 0.00518 / 0.00516 / 0.00515, cl at r/R 0.50 on
// 16 cosine +13.6 % and +15.8 % (+14.2 and +15.0 % with either part of the coupling alone: this
// station's three-revolution mean moves by about that much with any change to the wake).
//
// Measured with the default core (CT over revolutions 8-10; the change from 5-7; against the
// measured 0.00459):
//   10 cosine, 10 deg   0.00525  -0.08 %  +14.3 %
//   16 cosine, 10 deg   0.00517  -0.64 %  +12.7 %
//   20 uniform, 10 deg  0.00521  -0.64 %  +13.5 %
//   10 cosine, 5 deg    0.00518  -0.14 %  +12.8 %
// so the thrust converges in span and in time to about 0.0052, 13 % above the experiment (an
// inviscid, incompressible model at M_tip 0.44: with 1.5 revolutions kept the rotor issue's
// 10 % is not met by refining the mesh; see below for the wake's length).
// Section cl over revolutions 8-10 against Table 17 at r/R 0.50, 0.68, 0.80, 0.89, 0.96 on 16
// cosine panels: +14.4, +3.4, +5.6, +4.3, +7.0 % (r/R 0.50 on the others +12.9, +16.3, +14.7 %;
// the tip station +18.3 and +16.8 % on the coarse-tipped 10 cosine and 20 uniform). The 20
// uniform run is measured, not run here since the nineteenth session (CI time; it added nothing
// the 16 cosine run does not show). Asserted: every run completes; each settles to the rotor
// issue's 1 % on three-revolution means; the two refined runs (16 cosine, 5 deg steps) agree
// within 1.5 % of their mean; the coarse one lies within 6 % of them; all within 20 % of the
// measurement; on 16
// cosine panels the cl within the issue's 10 % at r/R 0.68-0.96 and within 15 % at 0.50, which
// stays 11-16 % above on every mesh and coupling (the inboard sections sit in the inflow of the
// truncated wake's root vortices and the far-wake cylinder).
//
// The free wake's length, not the mesh, holds r/R 0.50 above the experiment here (eighteenth
// session): with the velocity coupling a longer kept wake runs, and thrust and inboard loading
// fall as it grows (10 cosine strips, CT over revolutions 8-10 with 0.75 / 1 / 1.5 / 2 / 2.5 / 3 /
// 4 / 6 revolutions kept: 0.00561 / 0.00537 / 0.00525 / 0.00523 / 0.00516 / 0.00518 / 0.00510 /
// 0.00518; r/R 0.50 +31 / +21 / +13 / +9 / +4 / +5 / +0.5 / +4 %): the far-wake cylinder does not
// stand in fully for the rows it replaces until about 2.5 revolutions are kept. With 4 kept the
// tip strips decide the outer stations: 10 / 16 / 20 / 24 / 32 cosine give CT 0.00510 / 0.00504 /
// 0.00497 / 0.00499 / 0.00496 (+8.1 % on the measurement at 32) and r/R 0.96 +20 / +10 / +7 / +6
// / +5 %; 24 cosine with 3 / 4 / 6 kept 0.00506 / 0.00499 / 0.00498. rotor_loading_test.cc
// asserts the issue's 10 % on 20 cosine with 4 kept; this test keeps the case file's 1.5 to stay
// cheap.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "solver/case_io/case_file.h"
#include "solver/case_io/csv_table.h"
#include "solver/simulation/simulation.h"
#include "support/blade_section_cl.h"

namespace upanel {
namespace {

constexpr double kMeasuredCT = 0.00459;  // tests/data/caradonna_tung_ct_theta8.csv, 1250 rpm

struct Settled {
  double ct = 0.0;      // mean over revolutions 8-10
  double change = 0.0;  // relative to revolutions 5-7
  std::map<double, double> cl;  // section cl at the case's rotor_stations, mean over 8-10
  std::string error;
};

double MeasuredCl(double station) {
  const CsvTable t = CsvTable::Read(std::string(UPANEL_TEST_DATA_DIR) +
                                    "/caradonna_tung_spanwise_cl_theta8_1250rpm.csv");
  const std::vector<double> r = t.NumericColumn("r_over_R"), cl = t.NumericColumn("Cl");
  for (size_t i = 0; i < r.size(); ++i)
    if (std::abs(r[i] - station) < 1e-9) return cl[i];
  ADD_FAILURE() << "no measured cl at r/R " << station;
  return std::nan("");
}

Settled RunRefined(const std::vector<std::string>& sets, int steps_per_revolution) {
  const Case c = LoadCase(std::string(UPANEL_TEST_DATA_DIR) + "/cases/caradonna_tung_hover.yaml", sets);
  Simulation sim(c.mesh, Motion(c.motion_options), c.simulation_options);
  const CaseRotor& rotor = *c.FirstRotor();
  const std::vector<int> blades = testing::RotorBlades(c);
  const int n = 3 * steps_per_revolution;
  Settled s;
  std::vector<double> ct;
  for (int i = 0; i < sim.options().steps; ++i) {
    const StepResult r = sim.Step();
    if (!r.ok) {
      s.error = r.message;
      return s;
    }
    ct.push_back(0.5 * r.total.force_body.z());  // CZ / 2 on pi R^2 and Omega R
    if (i < sim.options().steps - n) continue;
    const std::vector<SectionLoad> sections = sim.SectionLoads();
    for (double station : c.outputs.rotor_stations)
      for (int b : blades)
        s.cl[station] += testing::BladeClAt(sections, b, rotor.radius, station) / (n * blades.size());
  }
  if (static_cast<int>(ct.size()) != 10 * steps_per_revolution) {
    s.error = "expected ten revolutions of steps";
    return s;
  }
  double last = 0.0, before = 0.0;
  for (int k = 0; k < n; ++k) {
    last += ct[ct.size() - 1 - k] / n;
    before += ct[ct.size() - 1 - k - n] / n;
  }
  s.ct = last;
  s.change = last / before - 1.0;
  return s;
}

TEST(RotorRefinement, HoverThrustConvergesInSpanAndTimeWithTheDefaultCore) {
  struct Refinement {
    const char* name;
    std::vector<std::string> sets;
    int steps_per_revolution;
    bool cosine_tip;  // fine cosine strips at the tip: the section cl is asserted
  };
  const std::vector<Refinement> meshes = {
      {"10 cosine, 10 deg", {}, 36, false},
      {"16 cosine, 10 deg", {"geometry.0.rotor.spanwise_panels=16"}, 36, true},
      {"10 cosine, 5 deg",
       {"simulation.time_step=0.00066666666666666667", "simulation.steps=720"}, 72, false},
  };
  std::vector<double> ct;
  for (const Refinement& m : meshes) {
    SCOPED_TRACE(m.name);
    const Settled s = RunRefined(m.sets, m.steps_per_revolution);
    ASSERT_TRUE(s.error.empty()) << s.error;
    std::printf("%-20s CT %.5f over revolutions 8-10, %+.2f %% from 5-7, %+.1f %% on the "
                "measurement; cl on Table 17 at r/R",
                m.name, s.ct, 100.0 * s.change, 100.0 * (s.ct / kMeasuredCT - 1.0));
    for (const auto& [station, cl] : s.cl)
      std::printf(" %.2f %+.1f %%", station, 100.0 * (cl / MeasuredCl(station) - 1.0));
    std::printf("\n");
    // With cosine strips fine at the tip (16), every station but r/R 0.50 within the issue's 10 %.
    if (m.cosine_tip) {
      for (const auto& [station, cl] : s.cl) {
        const double measured = MeasuredCl(station);
        EXPECT_NEAR(cl, measured, (station < 0.55 ? 0.15 : 0.10) * measured) << "r/R " << station;
      }
    }
    EXPECT_LT(std::abs(s.change), 0.01);
    EXPECT_NEAR(s.ct, kMeasuredCT, 0.2 * kMeasuredCT);
    ct.push_back(s.ct);
  }
  const double refined = (ct[1] + ct[2]) / 2.0;
  for (int k = 1; k <= 2; ++k) EXPECT_NEAR(ct[k], refined, 0.015 * refined) << meshes[k].name;
  EXPECT_NEAR(ct[0], refined, 0.06 * refined);
}

}  // namespace
}  // namespace upanel
