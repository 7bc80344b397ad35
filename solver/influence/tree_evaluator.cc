#include "solver/influence/tree_evaluator.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "solver/influence/taylor_coefficients.h"
#include "solver/kernels/panel_kernels.h"

namespace upanel {

namespace {

constexpr double kInv4Pi = 1.0 / (4.0 * kPi);
constexpr int kMaxDepth = 40;  // coincident centres stop splitting here
// An accepted cell with this few sources is summed exactly: cheaper than its expansion.
constexpr int kExactBelow = 8;

const TaylorCoefficients& Coefficients() {
  // One order above the moments: the velocities are gradients of the expansion.
  static const TaylorCoefficients c(TreeEvaluator::kOrder + 1);
  return c;
}

enum class Kind { kSourcePanel, kDoubletPanel, kSegment };

// One source of a call, as the tree sees it.
struct Element {
  Kind kind;
  int index;         // into its batch
  Vec3 centre;       // centroid or midpoint: the point the tree sorts by
  double extent;     // farthest point of the source from `centre` [m]
  double reach;      // inside this distance from `centre` the source must be summed exactly [m]
};

}  // namespace

struct TreeEvaluator::Tree {
  struct Cell {
    Vec3 centre = Vec3::Zero();  // of the expansion: the members' mean centre
    double half = 0.0;     // half the box edge
    double radius = 0.0;   // max over members of |centre_j - c| + extent_j
    double reach = 0.0;    // max over members of |centre_j - c| + reach_j
    int begin = 0, end = 0;
    std::array<int, 8> child;
    bool leaf = true;
  };

  static constexpr int kMoments = (kOrder + 1) * (kOrder + 2) * (kOrder + 3) / 6;

  std::vector<Element> elements;
  std::vector<Cell> cells;
  // Per cell: kMoments scalar moments (point sources) and 3 x kMoments vector moments (vortex
  // elements in a velocity tree, point doublets in a potential tree).
  std::vector<double> scalar, vector;

  const PanelBatch* source_panels = nullptr;
  const PanelBatch* doublet_panels = nullptr;
  const VortexSegmentBatch* segments = nullptr;

  void Build() {
    cells.clear();
    if (elements.empty()) return;
    Vec3 lo = elements[0].centre, hi = lo;
    for (const Element& e : elements) {
      lo = lo.cwiseMin(e.centre);
      hi = hi.cwiseMax(e.centre);
    }
    const double half = 0.5 * (hi - lo).maxCoeff() * (1.0 + 1e-12) + 1e-300;
    std::vector<Element> scratch(elements.size());
    Split(0.5 * (lo + hi), half, 0, static_cast<int>(elements.size()), 0, scratch);
    ComputeMoments();
  }

  // Appends the cell of elements [begin, end) and, unless it is a leaf, its children. The
  // partition into octants is stable, so the layout depends on the input order only.
  int Split(const Vec3& centre, double half, int begin, int end, int depth,
            std::vector<Element>& scratch) {
    const int id = static_cast<int>(cells.size());
    cells.push_back({});
    Cell& c = cells[id];
    // The expansion centre is the members' mean centre, not the box centre: the radius, and
    // with it the distance a target needs before the cell is accepted, is smallest about it.
    Vec3 mean = Vec3::Zero();
    for (int j = begin; j < end; ++j) mean += elements[j].centre;
    c.centre = mean / (end - begin);
    c.half = half;
    c.begin = begin;
    c.end = end;
    c.child.fill(-1);
    for (int j = begin; j < end; ++j) {
      const double d = (elements[j].centre - c.centre).norm();
      c.radius = std::max(c.radius, d + elements[j].extent);
      c.reach = std::max(c.reach, d + elements[j].reach);
    }
    if (end - begin <= kLeafSize || depth >= kMaxDepth) return id;
    auto octant = [&](const Vec3& x) {
      return (x.x() >= centre.x() ? 1 : 0) | (x.y() >= centre.y() ? 2 : 0) |
             (x.z() >= centre.z() ? 4 : 0);
    };
    std::array<int, 9> start{};
    for (int j = begin; j < end; ++j) ++start[octant(elements[j].centre) + 1];
    for (int o = 0; o < 8; ++o) start[o + 1] += start[o];
    std::array<int, 8> fill{};
    for (int j = begin; j < end; ++j) {
      const int o = octant(elements[j].centre);
      scratch[begin + start[o] + fill[o]++] = elements[j];
    }
    std::copy(scratch.begin() + begin, scratch.begin() + end, elements.begin() + begin);
    cells[id].leaf = false;
    for (int o = 0; o < 8; ++o) {
      if (start[o + 1] == start[o]) continue;
      const Vec3 offset(o & 1 ? 0.5 : -0.5, o & 2 ? 0.5 : -0.5, o & 4 ? 0.5 : -0.5);
      const int child = Split(centre + half * offset, 0.5 * half, begin + start[o],
                              begin + start[o + 1], depth + 1, scratch);
      cells[id].child[o] = child;
    }
    return id;
  }

  // Each cell's moments straight from its members (no translation between levels): every source
  // enters depth-many cells, O(N log N) in all, and each cell's sum has one fixed order.
  void ComputeMoments() {
    const TaylorCoefficients& tc = Coefficients();
    const int n_cells = static_cast<int>(cells.size());
    scalar.assign(static_cast<size_t>(n_cells) * kMoments, 0.0);
    vector.assign(static_cast<size_t>(n_cells) * 3 * kMoments, 0.0);
    // Gauss-Legendre on [0, 1], 3 points: exact segment averages of polynomials to degree 5.
    const double g = 0.5 * std::sqrt(0.6);
    const std::array<double, 3> t = {0.5 - g, 0.5, 0.5 + g};
    const std::array<double, 3> w = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
#pragma omp parallel for schedule(dynamic, 4)
    for (int id = 0; id < n_cells; ++id) {
      const Cell& c = cells[id];
      double* q = &scalar[static_cast<size_t>(id) * kMoments];
      double* p = &vector[static_cast<size_t>(id) * 3 * kMoments];
      std::array<double, TaylorCoefficients::Count(kOrder + 1)> mono;
      auto add_vector = [&](const Vec3& s, const Vec3& at, double weight) {
        tc.Monomials(at - c.centre, mono.data());
        for (int i = 0; i < 3; ++i) {
          const double si = weight * s[i];
          for (int k = 0; k < kMoments; ++k) p[i * kMoments + k] += si * mono[k];
        }
      };
      for (int j = c.begin; j < c.end; ++j) {
        const Element& e = elements[j];
        switch (e.kind) {
          case Kind::kSourcePanel: {
            const Panel& panel = source_panels->panels[e.index];
            const double s = source_panels->strengths[e.index] * panel.area;
            tc.Monomials(panel.centroid - c.centre, mono.data());
            for (int k = 0; k < kMoments; ++k) q[k] += s * mono[k];
            break;
          }
          case Kind::kDoubletPanel: {
            const Panel& panel = doublet_panels->panels[e.index];
            add_vector(doublet_panels->strengths[e.index] * panel.area * panel.normal,
                       panel.centroid, 1.0);
            break;
          }
          case Kind::kSegment: {
            const VortexSegment& s = segments->segments[e.index];
            const Vec3 alpha = s.gamma * (s.b - s.a);
            for (int gp = 0; gp < 3; ++gp) add_vector(alpha, s.a + t[gp] * (s.b - s.a), w[gp]);
            break;
          }
        }
      }
    }
  }

  // The exact contributions of elements [begin, end) at x, by DirectEvaluator's kernel calls.
  void ExactVelocity(int begin, int end, const Vec3& x, double source_core, double far,
                     Vec3* u) const {
    for (int j = begin; j < end; ++j) {
      const Element& e = elements[j];
      if (e.kind == Kind::kSourcePanel) {
        *u += source_panels->strengths[e.index] *
              SourceVelocity(source_panels->panels[e.index], x, source_core, far);
      } else {
        const VortexSegment& s = segments->segments[e.index];
        *u += s.gamma * VortexSegmentVelocity(s.a, s.b, x, segments->core_radius);
      }
    }
  }

  void ExactPotential(int begin, int end, const Vec3& x, double far, double* phi) const {
    for (int j = begin; j < end; ++j) {
      const Element& e = elements[j];
      if (e.kind == Kind::kDoubletPanel) {
        *phi += doublet_panels->strengths[e.index] *
                DoubletPotential(doublet_panels->panels[e.index], x, far);
      } else {
        *phi += source_panels->strengths[e.index] *
                PanelPotentialsAt(source_panels->panels[e.index], x, false, far).source;
      }
    }
  }

  // Walks the tree for target x: `far_field(cell, R)` adds an accepted cell's expansion,
  // `exact(begin, end)` sums members directly.
  template <typename FarField, typename Exact>
  void Walk(const Vec3& x, double theta, FarField far_field, Exact exact) const {
    if (cells.empty()) return;
    std::array<int, 8 * kMaxDepth + 8> stack;
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Cell& c = cells[stack[--top]];
      const Vec3 r = x - c.centre;
      const double dist = r.norm();
      const bool accepted = c.radius < theta * dist && dist > c.reach;
      if (accepted && c.end - c.begin > kExactBelow) {
        far_field(static_cast<int>(&c - cells.data()), r);
      } else if (accepted || c.leaf) {
        exact(c.begin, c.end);
      } else {
        for (int o = 7; o >= 0; --o)
          if (c.child[o] >= 0) stack[top++] = c.child[o];
      }
    }
  }
};

std::vector<Vec3> TreeEvaluator::Velocity(const VelocitySources& sources,
                                          std::span<const Vec3> targets) const {
  const PanelBatch& sp = sources.source_panels;
  const VortexSegmentBatch& vs = sources.vortices;
  const double far = far_field_factor_;
  Tree tree;
  tree.source_panels = &sp;
  tree.segments = &vs;
  for (int j = 0; j < static_cast<int>(sp.panels.size()); ++j) {
    if (sp.strengths[j] == 0.0) continue;  // as DirectEvaluator: no contribution, not even 0 * inf
    const Panel& p = sp.panels[j];
    double extent = 0.0;
    for (const Vec3& corner : p.corners) extent = std::max(extent, (corner - p.centroid).norm());
    tree.elements.push_back({Kind::kSourcePanel, j, p.centroid, extent,
                             std::max(extent, far * p.diameter)});
  }
  for (int j = 0; j < static_cast<int>(vs.segments.size()); ++j) {
    const VortexSegment& s = vs.segments[j];
    if (s.gamma == 0.0) continue;
    const double half = 0.5 * (s.b - s.a).norm();
    tree.elements.push_back({Kind::kSegment, j, 0.5 * (s.a + s.b), half, half});
  }
  tree.Build();

  const TaylorCoefficients& tc = Coefficients();
  const int n = static_cast<int>(targets.size());
  std::vector<Vec3> v(n);
#pragma omp parallel for schedule(dynamic, 16)
  for (int i = 0; i < n; ++i) {
    const Vec3& x = targets[i];
    Vec3 u = sources.uniform;
    std::array<double, TaylorCoefficients::Count(kOrder + 1)> a;
    auto far_field = [&](int id, const Vec3& r) {
      tc.Evaluate(r, a.data());
      const double* q = &tree.scalar[static_cast<size_t>(id) * Tree::kMoments];
      const double* p = &tree.vector[static_cast<size_t>(id) * 3 * Tree::kMoments];
      // grad_x of sum_k m_k a_k is -sum_k m_k (k_b + 1) a_{k + e_b}.
      Vec3 grad_q = Vec3::Zero();
      Mat3 grad_p = Mat3::Zero();  // (i, b): d/dx_b of the i-th vector moment's expansion
      for (int k = 0; k < Tree::kMoments; ++k) {
        const std::array<int, 3>& idx = tc.Index(k);
        for (int b = 0; b < 3; ++b) {
          const double d = -(idx[b] + 1) * a[tc.Raised(k, b)];
          grad_q[b] += q[k] * d;
          for (int ii = 0; ii < 3; ++ii) grad_p(ii, b) += p[ii * Tree::kMoments + k] * d;
        }
      }
      // Point sources (paper sign, a positive sigma a sink): v = grad_x of sum q / (4 pi r).
      u += kInv4Pi * grad_q;
      // Vortex elements: v = -(1/4pi) alpha x grad_x(1/r), i.e. -eps_aib grad_p(i, b) / 4pi.
      u += -kInv4Pi * Vec3(grad_p(1, 2) - grad_p(2, 1), grad_p(2, 0) - grad_p(0, 2),
                           grad_p(0, 1) - grad_p(1, 0));
    };
    auto exact = [&](int begin, int end) {
      tree.ExactVelocity(begin, end, x, sources.source_core_radius, far, &u);
    };
    tree.Walk(x, theta_, far_field, exact);
    v[i] = u;
  }
  return v;
}

std::vector<double> TreeEvaluator::Potential(const PotentialSources& sources,
                                             std::span<const Vec3> targets) const {
  const PanelBatch& dp = sources.doublet_panels;
  const PanelBatch& sp = sources.source_panels;
  const double far = far_field_factor_;
  Tree tree;
  tree.source_panels = &sp;
  tree.doublet_panels = &dp;
  auto add_panels = [&](const PanelBatch& batch, Kind kind) {
    for (int j = 0; j < static_cast<int>(batch.panels.size()); ++j) {
      if (batch.strengths[j] == 0.0) continue;
      const Panel& p = batch.panels[j];
      double extent = 0.0;
      for (const Vec3& corner : p.corners) extent = std::max(extent, (corner - p.centroid).norm());
      tree.elements.push_back({kind, j, p.centroid, extent, std::max(extent, far * p.diameter)});
    }
  };
  add_panels(dp, Kind::kDoubletPanel);
  add_panels(sp, Kind::kSourcePanel);
  tree.Build();

  const TaylorCoefficients& tc = Coefficients();
  const int n = static_cast<int>(targets.size());
  std::vector<double> phi(n);
#pragma omp parallel for schedule(dynamic, 8)
  for (int i = 0; i < n; ++i) {
    const Vec3& x = targets[i];
    double s = 0.0;
    std::array<double, TaylorCoefficients::Count(kOrder + 1)> a;
    auto far_field = [&](int id, const Vec3& r) {
      tc.Evaluate(r, a.data());
      const double* q = &tree.scalar[static_cast<size_t>(id) * Tree::kMoments];
      const double* p = &tree.vector[static_cast<size_t>(id) * 3 * Tree::kMoments];
      double sum = 0.0;
      for (int k = 0; k < Tree::kMoments; ++k) {
        // Point source: q / r. Point doublet p: p.(x - y)/r^3 = -p.grad_x(1/r)
        //   = sum_k p_i,k (k_i + 1) a_{k + e_i}.
        sum += q[k] * a[k];
        const std::array<int, 3>& idx = tc.Index(k);
        for (int ii = 0; ii < 3; ++ii)
          sum += p[ii * Tree::kMoments + k] * (idx[ii] + 1) * a[tc.Raised(k, ii)];
      }
      s += kInv4Pi * sum;
    };
    auto exact = [&](int begin, int end) { tree.ExactPotential(begin, end, x, far, &s); };
    tree.Walk(x, theta_, far_field, exact);
    phi[i] = s;
  }
  return phi;
}

}  // namespace upanel
