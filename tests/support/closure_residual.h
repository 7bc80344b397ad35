// The closure residual of a mesh for the geometry tests: |sum of panel area vectors| over the
// total panel area, zero (to round-off) for a closed surface, whatever its shape.
#pragma once

#include <vector>

#include "solver/geometry/panel.h"

namespace upanel::testing {

inline double ClosureResidual(const Mesh& m) {
  const std::vector<Panel> panels = BuildPanels(m, m.nodes_body);
  Vec3 sum = Vec3::Zero();
  double area = 0.0;
  for (const Panel& p : panels) {
    sum += p.area * p.normal;
    area += p.area;
  }
  return sum.norm() / area;
}

}  // namespace upanel::testing
