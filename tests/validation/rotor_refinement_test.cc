// The Caradonna-Tung hover (tests/data/cases/caradonna_tung_hover.yaml: 2 blades, 8 deg, 1250
// rpm, 1.5 revolutions of free wake kept) refined in span and in time, ten revolutions each,
// with the wake's core set to 1 cm (0.052 of the chord; simulation.wake.core_radius).
//
// Why the core is set: the default, a tenth of the mean chordwise panel at the shedding edges
// (2.4 mm here), lets the refined meshes meet the blades' root vortices, which linger near the
// rotor plane: measured in the thirteenth session, 16 cosine spanwise panels stop as non-physical
// at step 85 (at 69 with cores growing at 3e-4 m^2/s), 20 uniform at step 177 and 5 deg steps
// at step 218, while 12, 14 and 20 cosine run (a chaotic sensitivity, not a trend). A 5 mm core
// still stops two of them (16 cosine at 127, 5 deg at 110). With 1 cm every mesh below runs, in
// the range of the initial tip-vortex cores measured on model rotors (a few per cent of the
// chord, Bhagwat & Leishman 2000). It is this rotor's cure, not a general one: the three-bladed
// rotor of rotor_hover_test.cc on 16 or 20 spanwise panels stops within two revolutions with
// cores of 0.05 to 0.15 of its chord as well (README, "Where it stands").
//
// Measured (CT over revolutions 8-10; the change from 5-7; against the measured 0.00459):
//   10 cosine, 10 deg   0.00532  +0.33 %  +15.8 %
//   16 cosine, 10 deg   0.00512  +0.13 %  +11.6 %
//   20 uniform, 10 deg  0.00511  -0.48 %  +11.3 %
//   10 cosine, 5 deg    0.00510  -0.17 %  +11.2 %
// so the thrust converges in span and in time to about 0.0051, 11 % above the experiment (an
// inviscid, incompressible model at M_tip 0.44: the rotor issue's 10 % is not met by refining).
// Section cl over revolutions 8-10 against Table 17 at r/R 0.50, 0.68, 0.80, 0.89, 0.96 on 16
// cosine panels: +13.6, +1.9, +2.8, +3.2, +7.4 % (on the coarse 10: +11.3 ... +21.9 % at the tip;
// 20 uniform, coarse at the tip: +18.9 % there; 10 cosine at 5 deg: +17.3 % there). Asserted: every run completes; each settles to
// the rotor issue's 1 % on three-revolution means; the three refined runs agree within 1.5 % of
// their mean; the coarse one lies within 6 % of them; all within 20 % of the measurement; on 16
// cosine panels the cl within the issue's 10 % at r/R 0.68-0.96 and within 15 % at 0.50, which
// stays 11-14 % above on every mesh (the inboard sections sit in the inflow of the truncated
// wake's root vortices and the far-wake cylinder).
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
  std::vector<std::string> all = {"simulation.wake.core_radius=0.01"};
  all.insert(all.end(), sets.begin(), sets.end());
  const Case c = LoadCase(std::string(UPANEL_TEST_DATA_DIR) + "/cases/caradonna_tung_hover.yaml", all);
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

TEST(RotorRefinement, HoverThrustConvergesInSpanAndTimeWithACentimetreCore) {
  struct Refinement {
    const char* name;
    std::vector<std::string> sets;
    int steps_per_revolution;
    bool cosine_tip;  // fine cosine strips at the tip: the section cl is asserted
  };
  const std::vector<Refinement> meshes = {
      {"10 cosine, 10 deg", {}, 36, false},
      {"16 cosine, 10 deg", {"geometry.0.rotor.spanwise_panels=16"}, 36, true},
      {"20 uniform, 10 deg",
       {"geometry.0.rotor.spanwise_panels=20", "geometry.0.rotor.spanwise_spacing=uniform"}, 36,
       false},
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
  const double refined = (ct[1] + ct[2] + ct[3]) / 3.0;
  for (int k = 1; k <= 3; ++k) EXPECT_NEAR(ct[k], refined, 0.015 * refined) << meshes[k].name;
  EXPECT_NEAR(ct[0], refined, 0.06 * refined);
}

}  // namespace
}  // namespace upanel
