#include "solver/case_io/case_limits.h"

#include <algorithm>

namespace upanel {

PanelShape MostElongatedPanel(const std::vector<Panel>& panels, int first, int count) {
  PanelShape worst;
  for (int i = first; i < first + count; ++i) {
    const Panel& p = panels[i];
    // CheckMesh has refused zero-area panels before this is asked.
    if (!(p.area > 0.0)) continue;
    const double ratio = p.diameter * p.diameter / p.area;
    if (worst.panel < 0 || ratio > worst.aspect_ratio) {
      worst = {i, ratio, p.diameter, p.area / p.diameter};
    }
  }
  return worst;
}

double MeshExtent(const Mesh& mesh) {
  if (mesh.nodes_body.empty()) return 0.0;
  Vec3 lo = mesh.nodes_body.front(), hi = lo;
  for (const Vec3& x : mesh.nodes_body) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  return (hi - lo).norm();
}

}  // namespace upanel
