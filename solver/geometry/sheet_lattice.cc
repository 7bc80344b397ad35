#include "solver/geometry/sheet_lattice.h"

#include <algorithm>
#include <cmath>

namespace upanel {

SheetLattice::SheetLattice(const Mesh& mesh, const std::vector<Panel>& panels) {
  const int n = static_cast<int>(panels.size());
  collocation_.resize(n);
  doublet_offset_.assign(n, Vec3::Zero());
  for (int i = 0; i < n; ++i) collocation_[i] = panels[i].centroid;
  std::vector<bool> sheds(n, false);
  for (const SheddingLine& line : mesh.shedding_lines)
    for (int p : line.upper_panels) sheds[p] = true;

  for (const Component& c : mesh.components) {
    if (!c.thin) continue;
    for (const Strip& st : c.strips) {
      const int count = static_cast<int>(st.panels.size());
      if (count == 0 || !sheds[st.panels.back()]) continue;
      // Quadrilaterals only: a triangle (a pointed tip's strip) has no chordwise extent to
      // speak of along its whole width, and a point moved along the chord can leave it.
      bool quads = true;
      for (int id : st.panels) {
        const auto& q = mesh.panels[id];
        for (int c4 = 0; c4 < 4; ++c4) quads &= q[c4] != q[(c4 + 1) % 4];
      }
      if (!quads) continue;
      // Each panel's chordwise midline: from the midpoint of its leading-side edge to that of its
      // trailing-side edge, the edges it shares with the strip's previous and next panels (the
      // first panel's front edge is the one opposite its back edge, the last panel's back edge
      // the one opposite its front). Its length is the panel's chordwise length h. Measured there,
      // not by the corners' extent along the chord or from the centroid: on a swept trapezoid the
      // area centroid sits off the midline, which the sweep turns into a chordwise offset larger
      // than a short panel's length.
      if (count < 2) continue;
      auto shared_edge = [&](int a, int b) {  // index e of panel a's edge (e, e+1) in panel b
        const auto& qa = mesh.panels[a];
        const auto& qb = mesh.panels[b];
        auto has = [&](int node) { return std::find(qb.begin(), qb.end(), node) != qb.end(); };
        for (int e = 0; e < 4; ++e)
          if (has(qa[e]) && has(qa[(e + 1) % 4])) return e;
        return -1;
      };
      std::vector<double> h(count);
      std::vector<Vec3> front(count), back(count);
      bool chained = true;
      for (int k = 0; k < count && chained; ++k) {
        const int id = st.panels[k];
        const int back_edge = k + 1 < count ? shared_edge(id, st.panels[k + 1])
                                            : (shared_edge(id, st.panels[k - 1]) + 2) % 4;
        const int front_edge = k > 0 ? shared_edge(id, st.panels[k - 1])
                                     : (shared_edge(id, st.panels[k + 1]) + 2) % 4;
        chained = back_edge >= 0 && front_edge >= 0 && (back_edge + 2) % 4 == front_edge;
        if (!chained) break;
        const auto& q = panels[id].corners;
        front[k] = 0.5 * (q[front_edge] + q[(front_edge + 1) % 4]);
        back[k] = 0.5 * (q[back_edge] + q[(back_edge + 1) % 4]);
        h[k] = (back[k] - front[k]).norm();
      }
      if (!chained) continue;  // not a chain of quadrilaterals: keep the centroids
      std::vector<double> element(count);
      element[count - 1] = 4.0 * h[count - 1] / 3.0;
      bool usable = element[count - 1] > 0.0;
      for (int k = count - 2; k >= 0 && usable; --k) {
        element[k] = 4.0 / 3.0 * (h[k] - element[k + 1] / 4.0);
        usable = element[k] > 0.0;
      }
      if (!usable) continue;  // a very uneven spacing: keep the centroids
      for (int k = 0; k < count; ++k) {
        const Panel& p = panels[st.panels[k]];
        if (!(h[k] > 0.0)) continue;
        const Vec3 unit = (back[k] - front[k]) / h[k];
        auto on_plane = [&](const Vec3& x) { return Vec3(x - (x - p.centroid).dot(p.normal) * p.normal); };
        collocation_[st.panels[k]] = on_plane(front[k] + 0.5 * element[k] * unit);
        // The chordwise part only: where along the midline the doublet sits, less the centroid's.
        const double centroid_at = (p.centroid - front[k]).dot(unit);
        doublet_offset_[st.panels[k]] = (0.75 * element[k] - centroid_at) * unit;
      }
    }
  }
}

}  // namespace upanel
