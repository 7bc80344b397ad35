// Test utility: a rotor blade's section cl at r/R, linear in r/R between its strips' centres, from
// Simulation::SectionLoads (cl on the local speed Omega r, as rotor experiments tabulate it), and
// the component indices of a case's first rotor's blades. Used by the Caradonna-Tung loading and
// refinement tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "solver/case_io/case_file.h"
#include "solver/loads/surface_loads.h"

namespace upanel::testing {

inline double BladeClAt(const std::vector<SectionLoad>& sections, int component, double radius,
                        double r_over_radius) {
  std::vector<std::pair<double, double>> strips;
  for (const SectionLoad& s : sections)
    if (s.component == component) strips.push_back({s.span_station / radius, s.cl});
  std::sort(strips.begin(), strips.end());
  for (size_t i = 0; i + 1 < strips.size(); ++i) {
    const auto [a, cla] = strips[i];
    const auto [b, clb] = strips[i + 1];
    if (r_over_radius >= a && r_over_radius <= b) return cla + (clb - cla) * (r_over_radius - a) / (b - a);
  }
  ADD_FAILURE() << "r/R " << r_over_radius << " outside the strip centres";
  return std::nan("");
}

// Component indices (mesh order) of the blades of the case's first rotor, blade 1 first.
inline std::vector<int> RotorBlades(const Case& c) {
  const CaseRotor& rotor = *c.FirstRotor();
  const std::vector<std::string> names = c.ComponentNames();
  std::vector<int> blades;
  for (int k = 1; k <= rotor.blades; ++k) {
    const auto at = std::find(names.begin(), names.end(), rotor.name + ".blade" + std::to_string(k));
    EXPECT_NE(at, names.end()) << "no component " << rotor.name << ".blade" << k;
    blades.push_back(static_cast<int>(at - names.begin()));
  }
  return blades;
}

}  // namespace upanel::testing
