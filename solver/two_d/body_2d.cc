#include "solver/two_d/body_2d.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace upanel::two_d {

Body2D::Body2D(const Airfoil& airfoil, double chord) : chord_(chord) {
  if (!(chord > 0.0) || !std::isfinite(chord)) {
    throw std::invalid_argument("Body2D: chord must be positive and finite, got " +
                                std::to_string(chord));
  }
  if (airfoil.points.size() < 5) {
    throw std::invalid_argument("Body2D: airfoil '" + airfoil.name +
                                "' needs at least 5 points (4 panels)");
  }
  for (const Vec2& p : airfoil.points) {
    if (!p.allFinite()) throw std::invalid_argument("Body2D: airfoil point is not finite");
    nodes_.push_back(chord * p);
  }
  const double gap = (nodes_.front() - nodes_.back()).norm();
  if (gap > 0.02 * chord) {
    throw std::invalid_argument("Body2D: trailing-edge gap of " + std::to_string(gap / chord) +
                                " chords is over the 0.02 the 2-D mode accepts");
  }
  double twice_area = 0.0;
  for (size_t j = 0; j + 1 < nodes_.size(); ++j) twice_area += Cross2(nodes_[j], nodes_[j + 1]);
  twice_area += Cross2(nodes_.back(), nodes_.front());
  if (!(twice_area > 0.0)) {
    throw std::invalid_argument(
        "Body2D: contour runs clockwise or encloses no area; expected Selig order "
        "(upper TE -> LE -> lower TE)");
  }
  double s = 0.0;
  for (size_t j = 0; j + 1 < nodes_.size(); ++j) {
    const LinePanel p = LinePanel::FromEnds(nodes_[j], nodes_[j + 1]);
    if (!(p.length > 1e-12 * chord)) {
      throw std::invalid_argument("Body2D: panel " + std::to_string(j) +
                                  " has zero length (repeated airfoil point)");
    }
    panels_.push_back(p);
    centres_.push_back(p.centre);
    arc_.push_back(s + 0.5 * p.length);
    s += p.length;
  }
  trailing_edge_ = 0.5 * (nodes_.front() + nodes_.back());
}

Eigen::MatrixXd Body2D::DoubletInfluence() const {
  const int n = size();
  Eigen::MatrixXd a(n, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      a(i, j) = i == j ? kDoubletSelfInner : DoubletPanelPotential(panels_[j], centres_[i]);
    }
  }
  return a;
}

Eigen::MatrixXd Body2D::SourceInfluence() const {
  const int n = size();
  Eigen::MatrixXd b(n, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) b(i, j) = SourcePanelPotential(panels_[j], centres_[i]);
  }
  return b;
}

Eigen::VectorXd Body2D::SegmentPotentialAtCentres(const Vec2& a, const Vec2& b) const {
  Eigen::VectorXd w(size());
  for (int i = 0; i < size(); ++i) w[i] = DoubletSegmentPotential(a, b, centres_[i]);
  return w;
}

Eigen::VectorXd Body2D::SurfaceDerivative(const Eigen::VectorXd& mu) const {
  const int n = size();
  Eigen::VectorXd d(n);
  for (int i = 0; i < n; ++i) {
    if (i == 0 || i == n - 1) {
      // One-sided quadratic through this centre and the next two towards the leading edge.
      const int k1 = i == 0 ? 1 : n - 2, k2 = i == 0 ? 2 : n - 3;
      const double h1 = arc_[k1] - arc_[i], h2 = arc_[k2] - arc_[k1];
      d[i] = -(2.0 * h1 + h2) / (h1 * (h1 + h2)) * mu[i] + (h1 + h2) / (h1 * h2) * mu[k1] -
             h1 / (h2 * (h1 + h2)) * mu[k2];
    } else {
      const double h1 = arc_[i] - arc_[i - 1], h2 = arc_[i + 1] - arc_[i];
      d[i] = -h2 / (h1 * (h1 + h2)) * mu[i - 1] + (h2 - h1) / (h1 * h2) * mu[i] +
             h1 / (h2 * (h1 + h2)) * mu[i + 1];
    }
  }
  return d;
}

Vec2 Body2D::InducedVelocity(const Vec2& x, const Eigen::VectorXd& sigma,
                             const Eigen::VectorXd& mu, double mu_wake_te,
                             double core_radius) const {
  const int n = size();
  Vec2 v = Vec2::Zero();
  for (int j = 0; j < n; ++j) v += sigma[j] * SourcePanelVelocity(panels_[j], x);
  // Panel j is a vortex +mu_j at node j+1 and -mu_j at node j.
  for (int k = 1; k < n; ++k) v += VortexVelocity(nodes_[k], mu[k - 1] - mu[k], core_radius, x);
  v += VortexVelocity(nodes_.front(), -mu[0], core_radius, x);
  v += VortexVelocity(nodes_.back(), mu[n - 1], core_radius, x);
  v += VortexVelocity(trailing_edge_, mu_wake_te, core_radius, x);
  return v;
}

BodyLoads2D Body2D::Integrate(const Eigen::VectorXd& cp, const Vec2& moment_reference) const {
  BodyLoads2D loads;
  for (int j = 0; j < size(); ++j) {
    const Vec2 f = -cp[j] * panels_[j].length * panels_[j].normal;
    const Vec2 r = centres_[j] - moment_reference;
    loads.force_body += f;
    loads.moment += r.y() * f.x() - r.x() * f.y();
  }
  loads.force_body /= chord_;
  loads.moment /= chord_ * chord_;
  return loads;
}

}  // namespace upanel::two_d
