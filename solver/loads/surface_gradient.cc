#include "solver/loads/surface_gradient.h"

#include <algorithm>
#include <cmath>

namespace upanel {

namespace {

// An edge seen from one panel: its midpoint, its direction and the unit vector from the edge
// towards the panel's centroid, all in the panel's mean plane.
struct EdgeFrame {
  Vec3 origin, along, inward;
};

EdgeFrame FrameOf(const Panel& p, const Vec3& a, const Vec3& b) {
  auto in_plane = [&](const Vec3& v) { return Vec3(v - v.dot(p.normal) * p.normal); };
  EdgeFrame f;
  f.origin = p.centroid + in_plane(0.5 * (a + b) - p.centroid);
  f.along = in_plane(b - a).normalized();
  Vec3 in = in_plane(p.centroid - f.origin);
  in -= in.dot(f.along) * f.along;
  f.inward = in.normalized();
  return f;
}

// A point of the `from` panel's plane carried into the `to` panel's plane by turning the `from`
// panel about the shared edge until the two lie flat, side by side (distances along the surface
// across the edge are kept).
Vec3 Unfold(const Vec3& x, const EdgeFrame& from, const EdgeFrame& to) {
  const Vec3 r = x - from.origin;
  return to.origin + r.dot(from.along) * to.along - r.dot(from.inward) * to.inward;
}

// A full-rank fit (the quadratics, the plane) is refused, and the caller falls back to a
// simpler one, when the scaled design's pivots fall below this fraction of the largest: such a
// fit multiplies the data's noise by more than the inverse. Near-collinear stencils do this: a
// fuselage panel beside a wing's wake path on a 7 m aircraft body had four of its seven
// quadratic points on one line through its centroid (pivot ratio 1.6e-4, accepted at the 1e-9
// used before), and a gradient of 59 per m where the linear fit of the same points gives 0.29
// (Cp -910).
constexpr double kFitConditioning = 1e-3;

// Rows of the weighted least-squares pseudo-inverse for the first two unknowns (the gradient),
// or an empty matrix when the design has fewer than `cols` independent columns.
Eigen::Matrix<double, 2, Eigen::Dynamic> GradientRows(const Eigen::MatrixXd& design,
                                                      const Eigen::VectorXd& weight,
                                                      bool require_full_rank) {
  const Eigen::Index cols = design.cols();
  // Column scaling makes the rank test independent of the panel's size and aspect ratio.
  Eigen::VectorXd scale(cols);
  for (Eigen::Index c = 0; c < cols; ++c) {
    const double s = design.col(c).cwiseAbs().maxCoeff();
    scale(c) = s > 0.0 ? 1.0 / s : 1.0;
  }
  Eigen::MatrixXd a = weight.cwiseSqrt().asDiagonal() * design * scale.asDiagonal();
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(a);
  cod.setThreshold(require_full_rank ? kFitConditioning : 1e-9);
  if (require_full_rank && cod.rank() < cols) return Eigen::Matrix<double, 2, Eigen::Dynamic>(2, 0);
  const Eigen::MatrixXd pinv = scale.asDiagonal() * cod.pseudoInverse() *
                               weight.cwiseSqrt().asDiagonal();
  return pinv.topRows(2);
}

// The largest miss (surface_gradient.h) at which an interior panel keeps Green-Gauss.
constexpr double kGreenGaussMiss = 0.01;
// The free-constant quadratic's weights are 1 / (d^2 + kFlatten A): inverse-square beyond about
// one centroid spacing (d^2 ~ 4 A on triangles), flat within it, so that no close neighbour
// dominates (4 against 1 or 16: the Gmsh sphere's worst |dCp| 0.139 / 0.163 / 0.130 at 0.10 R,
// 0.033 / 0.035 / 0.033 at 0.15 R).
constexpr double kFlatten = 4.0;
// The smallest cosine between a triangle's normal and every normal of its stencil at which the
// two-ring quadratic is used (30 degrees). The Gmsh spheres' errors are the same with and without
// the rule (at 0.22 R centroids two rings apart are about 15 degrees round the sphere).
constexpr double kSmoothCos = 0.866;

}  // namespace

SurfaceGradient::SurfaceGradient(const Mesh& mesh, const MeshTopology& topology,
                                 const std::vector<Panel>& panels)
    : panels_(panels) {
  const int n = static_cast<int>(panels.size());
  ids_.resize(n);
  offsets_.resize(n);
  weights_.resize(n);
  quadratic_.assign(n, false);
  self_.assign(n, Vec2::Zero());
  const std::vector<MeshEdge>& edges = topology.edges();
  const std::vector<bool> sheet = mesh.SheetPanels();
  // Node pairs of the shedding edges, either order.
  std::vector<std::pair<int, int>> shed_pairs;
  for (const SheddingLine& line : mesh.shedding_lines) {
    for (size_t k = 0; k + 1 < line.nodes.size(); ++k) {
      shed_pairs.emplace_back(std::min(line.nodes[k], line.nodes[k + 1]),
                              std::max(line.nodes[k], line.nodes[k + 1]));
    }
  }
  std::sort(shed_pairs.begin(), shed_pairs.end());
  auto frame = [&](int panel, int edge) {
    const MeshEdge& e = edges[edge];
    return FrameOf(panels[panel], mesh.nodes_body[e.a], mesh.nodes_body[e.b]);
  };

  for (int i = 0; i < n; ++i) {
    const Panel& p = panels[i];
    std::vector<int>& ids = ids_[i];
    std::vector<Vec2>& off = offsets_[i];
    auto add = [&](int id, const Vec3& x_in_plane) {
      if (id == i || std::find(ids.begin(), ids.end(), id) != ids.end()) return;
      const Vec3 d = x_in_plane - p.centroid;
      ids.push_back(id);
      off.emplace_back(d.dot(p.l), d.dot(p.m));
    };
    const std::vector<int>& ring1 = topology.Neighbours(i);
    const std::vector<int>& ring1_edges = topology.NeighbourEdges(i);
    // Does the panel have an edge without a neighbour (a shedding edge or an open edge)?
    int real_edges = 0;
    const auto& corners = mesh.panels[i];
    for (int c = 0; c < 4; ++c) real_edges += corners[c] != corners[(c + 1) % 4];
    const bool boundary = static_cast<int>(ring1.size()) < real_edges;

    for (size_t k = 0; k < ring1.size(); ++k) {
      const int j = ring1[k];
      add(j, Unfold(panels[j].centroid, frame(j, ring1_edges[k]), frame(i, ring1_edges[k])));
    }
    const size_t first_ring = ids.size();
    // How far the centroid-to-centroid lines miss the shared edges' midpoints, as a fraction of
    // the edge (see the header): beyond kGreenGaussMiss a weighted least-squares fit, exact for a
    // linear mu on any mesh (the plane, or a triangle's quadratic below), replaces Green-Gauss.
    double miss = 0.0;
    for (size_t k = 0; !boundary && k < ring1.size(); ++k) {
      const MeshEdge& e = edges[ring1_edges[k]];
      const Vec3 a3 = mesh.nodes_body[e.a] - p.centroid, b3 = mesh.nodes_body[e.b] - p.centroid;
      const Vec2 a(a3.dot(p.l), a3.dot(p.m)), ab = Vec2(b3.dot(p.l), b3.dot(p.m)) - a;
      // The neighbour unfolded as `add` placed it (off[] holds each neighbour once, so it need
      // not line up with ring1 where a panel is a neighbour across two edges).
      const Vec3 d3 = Unfold(panels[ring1[k]].centroid, frame(ring1[k], ring1_edges[k]),
                             frame(i, ring1_edges[k])) - p.centroid;
      const Vec2 d(d3.dot(p.l), d3.dot(p.m));
      const double cross = d.x() * ab.y() - d.y() * ab.x();  // t d = a + s ab, solved for s
      if (std::abs(cross) < 1e-12 * d.norm() * ab.norm()) continue;
      const double s = (d.y() * a.x() - d.x() * a.y()) / cross;
      miss = std::max(miss, std::abs(s - 0.5));
    }
    const bool missing = !boundary && !sheet[i] && miss > kGreenGaussMiss;
    // A triangle that misses takes the free-constant quadratic over two rings (the header says
    // why); a quadrilateral's plane through four edge neighbours, which face each other in
    // pairs, is a central difference already, and the quadratic would overshoot across a coarse
    // nose as at the boundary panels' (the swept AR 6 wing's lift slope on 8 chordwise panels
    // fell 7.6 % with it).
    bool triangle_fit = missing && real_edges == 3;
    // Second ring, for the quadratic fits: each edge neighbour's own neighbours, unfolded into
    // that neighbour's plane and then into this panel's. A boundary panel's neighbour reached
    // along two paths keeps the first; a triangle's takes the mean of the paths' placements,
    // which does not depend on the order the neighbours are stored in (so a mirror-symmetric
    // mesh gives mirror-symmetric stencils).
    std::vector<int> ring2_ids;
    std::vector<Vec3> ring2_sum;
    std::vector<int> ring2_count;
    for (size_t k = 0; (boundary || triangle_fit) && k < ring1.size(); ++k) {
      const int j = ring1[k];
      const EdgeFrame j_side = frame(j, ring1_edges[k]), i_side = frame(i, ring1_edges[k]);
      const std::vector<int>& ring2 = topology.Neighbours(j);
      const std::vector<int>& ring2_edges = topology.NeighbourEdges(j);
      for (size_t q = 0; q < ring2.size(); ++q) {
        const int id = ring2[q];
        if (id == i || std::find(ring1.begin(), ring1.end(), id) != ring1.end()) continue;
        const Vec3 in_j = Unfold(panels[id].centroid, frame(id, ring2_edges[q]),
                                 frame(j, ring2_edges[q]));
        const Vec3 in_i = Unfold(in_j, j_side, i_side);
        if (boundary) {
          add(id, in_i);
          continue;
        }
        const auto at = std::find(ring2_ids.begin(), ring2_ids.end(), id);
        if (at == ring2_ids.end()) {
          ring2_ids.push_back(id);
          ring2_sum.push_back(in_i);
          ring2_count.push_back(1);
        } else {
          ring2_sum[at - ring2_ids.begin()] += in_i;
          ++ring2_count[at - ring2_ids.begin()];
        }
      }
    }
    for (size_t q = 0; q < ring2_ids.size(); ++q) add(ring2_ids[q], ring2_sum[q] / ring2_count[q]);
    // The quadratic assumes a smooth surface over both rings: a triangle next to a fold (a tip
    // cap's corner, beside the blade's upper and lower surfaces) keeps the plane of its edge
    // neighbours, as before the quadratic (so the builder's wings and rotors, whose only
    // triangles sit there, are unchanged).
    for (size_t k = 0; triangle_fit && k < ids.size(); ++k) {
      if (panels[ids[k]].normal.dot(p.normal) < kSmoothCos) triangle_fit = false;
    }
    if (!boundary && !triangle_fit) {
      ids.resize(first_ring);
      off.resize(first_ring);
    }

    auto design_of = [&](size_t count, int cols) {
      Eigen::MatrixXd a = Eigen::MatrixXd::Zero(count, cols);
      Eigen::VectorXd w(count);
      for (size_t k = 0; k < count; ++k) {
        const Vec2& d = off[k];
        a(k, 0) = d.x();
        a(k, 1) = d.y();
        if (cols == 5) {
          a(k, 2) = 0.5 * d.x() * d.x();
          a(k, 3) = d.x() * d.y();
          a(k, 4) = 0.5 * d.y() * d.y();
        }
        w(k) = 1.0 / std::max(d.squaredNorm(), 1e-300);
      }
      return std::make_pair(a, w);
    };
    Eigen::Matrix<double, 2, Eigen::Dynamic> rows(2, 0);
    // Green-Gauss over the shared edges: grad mu = (1/A) sum_e L_e n_e mu_e, mu_e linear between
    // the two centroids along the unfolded line, measured relative to mu_i (the outward edge
    // normals of a closed polygon sum to zero).
    auto green_gauss_shared_edges = [&] {
      ids.resize(first_ring);
      off.resize(first_ring);
      rows.resize(2, static_cast<Eigen::Index>(ring1.size()));
      for (size_t k = 0; k < ring1.size(); ++k) {
        const EdgeFrame fi = frame(i, ring1_edges[k]), fj = frame(ring1[k], ring1_edges[k]);
        const MeshEdge& e = edges[ring1_edges[k]];
        Vec3 edge = mesh.nodes_body[e.b] - mesh.nodes_body[e.a];
        edge -= edge.dot(p.normal) * p.normal;
        const double di = (p.centroid - fi.origin).dot(fi.inward);
        const double dj = (panels[ring1[k]].centroid - fj.origin).dot(fj.inward);
        const Vec3 c = -fi.inward * (edge.norm() * di / (di + dj) / p.area);
        rows.col(static_cast<Eigen::Index>(k)) = Vec2(c.dot(p.l), c.dot(p.m));
      }
    };
    if (sheet[i]) {
      // A sheet: Green-Gauss over every edge. Shared edges as above; a shedding edge has
      // mu_e = mu_i (the wake continues the edge panel's doublet); a free edge has mu_e = 0.
      green_gauss_shared_edges();
      for (int c = 0; c < 4; ++c) {
        const int a = corners[c], b = corners[(c + 1) % 4];
        if (a == b) continue;
        bool shared = false;
        for (int e : ring1_edges) {
          shared |= (edges[e].a == a && edges[e].b == b) || (edges[e].a == b && edges[e].b == a);
        }
        if (shared || std::binary_search(shed_pairs.begin(), shed_pairs.end(),
                                          std::make_pair(std::min(a, b), std::max(a, b))))
          continue;
        const EdgeFrame f = FrameOf(p, mesh.nodes_body[a], mesh.nodes_body[b]);
        Vec3 edge = mesh.nodes_body[b] - mesh.nodes_body[a];
        edge -= edge.dot(p.normal) * p.normal;
        // (1/A) L n_out (0 - mu_i), n_out = -inward.
        const Vec3 w = f.inward * (edge.norm() / p.area);
        self_[i] += Vec2(w.dot(p.l), w.dot(p.m));
      }
      weights_[i] = rows;
      continue;
    }
    if (!boundary && !ring1.empty() && miss <= kGreenGaussMiss) {
      green_gauss_shared_edges();
    } else if (triangle_fit && off.size() >= 6) {
      // A quadratic with its constant free, mu - mu_i = c + g.x + x'Hx/2, through the two rings
      // and the panel itself: second order, and no single value (a sliver's, which a constant-
      // strength panel gets least accurately) pins it.
      const size_t m = off.size();
      Eigen::MatrixXd a(m + 1, 6);
      Eigen::VectorXd w(m + 1);
      a.topLeftCorner(static_cast<Eigen::Index>(m), 5) = design_of(m, 5).first;
      for (size_t k = 0; k < m; ++k) w(k) = 1.0 / (off[k].squaredNorm() + kFlatten * p.area);
      a.col(5).setOnes();
      a.row(static_cast<Eigen::Index>(m)) << 0.0, 0.0, 0.0, 0.0, 0.0, 1.0;
      w(static_cast<Eigen::Index>(m)) = 1.0 / (kFlatten * p.area);
      const Eigen::Matrix<double, 2, Eigen::Dynamic> r = GradientRows(a, w, true);
      // The panel's own row multiplies mu_i - mu_i = 0.
      if (r.cols() > 0) rows = r.leftCols(static_cast<Eigen::Index>(m));
    } else if (!boundary && ring1.size() >= 3) {
      ids.resize(first_ring);
      off.resize(first_ring);
      const auto [a, w] = design_of(first_ring, 2);
      rows = GradientRows(a, w, true);
    } else if (off.size() >= 6) {
      const auto [a, w] = design_of(off.size(), 5);
      rows = GradientRows(a, w, true);
      quadratic_[i] = rows.cols() > 0;
    }
    if (rows.cols() == 0 && first_ring > 0) {
      // Linear fit of the edge neighbours only (minimum-norm when they span one direction).
      ids.resize(first_ring);
      off.resize(first_ring);
      const auto [a, w] = design_of(off.size(), 2);
      rows = GradientRows(a, w, false);
    }
    if (rows.cols() == 0) {
      ids.clear();
      off.clear();
    }
    weights_[i] = rows;
  }
}

Vec3 SurfaceGradient::At(int i, const Eigen::VectorXd& values) const {
  Vec2 g = Vec2::Zero();
  const std::vector<int>& ids = ids_[i];
  for (size_t k = 0; k < ids.size(); ++k) g += weights_[i].col(k) * (values(ids[k]) - values(i));
  g += self_[i] * values(i);
  return g.x() * panels_[i].l + g.y() * panels_[i].m;
}

}  // namespace upanel
