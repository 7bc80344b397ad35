// BladeChordwise (solver/loads/blade_chordwise.h): a blade's chordwise Cp at r/R, rescaled from
// the reference speed to each strip's local speed and linear in r between the two strips that
// bracket the station. A Cp field whose local-speed value is linear in r and varies along the
// chord is reproduced exactly between strips, and outboard of the last strip centre the last
// strip is taken as it is.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "solver/geometry/rotor_builder.h"
#include "solver/loads/blade_chordwise.h"

namespace upanel {
namespace {

constexpr double kOmega = 100.0, kRadius = 1.2, kVRef = kOmega * kRadius;

struct BladeField {
  Mesh mesh;
  std::vector<Panel> panels;
  std::vector<SectionLoad> sections;
  std::vector<double> cp;  // on kVRef
};

// Cp on the local speed: 0.3 + 0.5 r [m] - 0.01 k (k the panel's chordwise index), so that an
// interpolation in r is exact and a wrong panel pairing or speed shows.
double LocalCp(double r, int k) { return 0.3 + 0.5 * r - 0.01 * k; }

BladeField TwoBladesWithALinearField() {
  RotorOptions o;
  o.blades = 2;
  o.radius = kRadius;
  o.root_cutout = 0.2;
  o.root_chord = o.tip_chord = 0.1;
  o.airfoil = Airfoil::Naca4("0012", 20);
  o.collective = 0.1;
  o.omega = kOmega;
  o.chordwise_intervals = 4;
  o.spanwise_intervals = 6;
  BladeField f;
  f.mesh = BuildRotor(o);
  f.panels = BuildPanels(f.mesh, f.mesh.nodes_body);
  f.cp.assign(f.mesh.PanelCount(), 0.0);
  for (int c = 0; c < 2; ++c) {
    const std::vector<Strip>& strips = f.mesh.components[c].strips;
    for (int s = 0; s < static_cast<int>(strips.size()); ++s) {
      SectionLoad l;
      l.component = c;
      l.strip = s;
      l.span_station = strips[s].span_station;
      l.local_speed = kOmega * strips[s].span_station;
      f.sections.push_back(l);
      const double q_ratio = (l.local_speed / kVRef) * (l.local_speed / kVRef);
      for (int k = 0; k < static_cast<int>(strips[s].panels.size()); ++k)
        f.cp[strips[s].panels[k]] = LocalCp(l.span_station, k) * q_ratio;
    }
  }
  return f;
}

TEST(BladeChordwise, IsLinearInRBetweenStripsOnTheLocalSpeed) {
  const BladeField f = TwoBladesWithALinearField();
  const std::vector<Strip>& strips = f.mesh.components[1].strips;
  const BladeStationCut cut =
      BladeChordwise(f.mesh, f.panels, f.cp, f.sections, kVRef, 1, kRadius, 0.6);
  const double r = 0.6 * kRadius;
  EXPECT_DOUBLE_EQ(cut.radius, r);
  ASSERT_LT(cut.inner_station, r);
  ASSERT_GT(cut.outer_station, r);
  EXPECT_GT(cut.outer_weight, 0.0);
  EXPECT_LT(cut.outer_weight, 1.0);
  EXPECT_NEAR(cut.local_speed, kOmega * r, 1e-9 * kVRef);
  ASSERT_EQ(cut.points.size(), strips[0].panels.size());
  for (size_t k = 0; k < cut.points.size(); ++k) {
    EXPECT_NEAR(cut.points[k].cp, LocalCp(r, static_cast<int>(k)), 1e-12) << "panel " << k;
    EXPECT_EQ(cut.points[k].upper, k >= cut.points.size() / 2);
    EXPECT_GT(cut.points[k].x_over_c, 0.0);
    EXPECT_LT(cut.points[k].x_over_c, 1.0);
  }
}

TEST(BladeChordwise, OutsideTheStripCentresTakesTheEndStrip) {
  const BladeField f = TwoBladesWithALinearField();
  const double tip_strip = f.mesh.components[0].strips.back().span_station;
  const BladeStationCut cut =
      BladeChordwise(f.mesh, f.panels, f.cp, f.sections, kVRef, 0, kRadius, 1.0);
  EXPECT_EQ(cut.inner_station, tip_strip);
  EXPECT_EQ(cut.outer_station, tip_strip);
  EXPECT_EQ(cut.outer_weight, 0.0);
  for (size_t k = 0; k < cut.points.size(); ++k)
    EXPECT_NEAR(cut.points[k].cp, LocalCp(tip_strip, static_cast<int>(k)), 1e-12);
}

TEST(BladeChordwise, RefusesAComponentWhoseStripsDifferInPanels) {
  BladeField f = TwoBladesWithALinearField();
  f.mesh.components[0].strips[2].panels.pop_back();
  EXPECT_THROW(BladeChordwise(f.mesh, f.panels, f.cp, f.sections, kVRef, 0, kRadius, 0.5),
               std::invalid_argument);
}

}  // namespace
}  // namespace upanel
