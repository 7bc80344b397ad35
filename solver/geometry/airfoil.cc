#include "solver/geometry/airfoil.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace upanel {

std::vector<double> SpacingParameters(int intervals, Spacing spacing) {
  std::vector<double> s(intervals + 1);
  for (int i = 0; i <= intervals; ++i) {
    const double u = static_cast<double>(i) / intervals;
    s[i] = spacing == Spacing::kCosine ? 0.5 * (1.0 - std::cos(kPi * u)) : u;
  }
  s.front() = 0.0;
  s.back() = 1.0;
  return s;
}

namespace {

// NACA 4-digit mean line z_c and its slope at x in [0, 1]: two parabolas meeting at the
// maximum camber m at x = p.
void Naca4Camber(double m, double p, double x, double* yc, double* dyc) {
  *yc = 0.0;
  *dyc = 0.0;
  if (!(m > 0.0)) return;
  if (x < p) {
    *yc = m / (p * p) * (2.0 * p * x - x * x);
    *dyc = 2.0 * m / (p * p) * (p - x);
  } else {
    *yc = m / ((1 - p) * (1 - p)) * ((1 - 2 * p) + 2 * p * x - x * x);
    *dyc = 2.0 * m / ((1 - p) * (1 - p)) * (p - x);
  }
}

// NACA 4-digit surface points at x in [0, 1]: the closed-TE thickness laid off normal to the mean
// line.
void Naca4Point(double m, double p, double t, double x, double* x_upper, double* z_upper,
                double* x_lower, double* z_lower) {
  const double yt = 5.0 * t *
                    (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
                     0.1036 * x * x * x * x);
  double yc, dyc;
  Naca4Camber(m, p, x, &yc, &dyc);
  const double th = std::atan(dyc);
  *x_upper = x - yt * std::sin(th);
  *z_upper = yc + yt * std::cos(th);
  *x_lower = x + yt * std::sin(th);
  *z_lower = yc - yt * std::cos(th);
}

}  // namespace

Airfoil Airfoil::Naca4(const std::string& digits, int points_per_side, Spacing spacing) {
  if (digits.size() != 4 || digits.find_first_not_of("0123456789") != std::string::npos) {
    throw std::invalid_argument("NACA 4-digit designation must be four digits, got '" + digits +
                                "'");
  }
  if (points_per_side < 2) throw std::invalid_argument("NACA points_per_side must be >= 2");
  const double m = (digits[0] - '0') / 100.0;
  const double p = (digits[1] - '0') / 10.0;
  const double t = std::stod(digits.substr(2)) / 100.0;
  if (t <= 0.0) throw std::invalid_argument("NACA " + digits + ": zero thickness");
  if (m > 0.0 && p <= 0.0) {
    throw std::invalid_argument("NACA " + digits + ": camber without a camber position");
  }
  Airfoil a;
  a.name = "NACA " + digits;
  a.naca4_mean_line = Naca4MeanLine{m, p};
  const std::vector<double> s = SpacingParameters(points_per_side, spacing);
  std::vector<Vec2> upper(points_per_side + 1), lower(points_per_side + 1);
  for (int i = 0; i <= points_per_side; ++i) {
    double xu, zu, xl, zl;
    Naca4Point(m, p, t, s[i], &xu, &zu, &xl, &zl);
    upper[i] = Vec2(xu, zu);
    lower[i] = Vec2(xl, zl);
  }
  // The closed-TE polynomial gives zero thickness at x = 1 and the mean line ends at z = 0, but
  // evaluated in floating point they leave about 1e-17; make the TE exactly (1, 0), one point, so
  // a symmetric section stays exactly symmetric about z = 0.
  upper.back() = lower.back() = Vec2(1.0, 0.0);
  lower.front() = upper.front() = Vec2(0.0, 0.0);
  for (int i = points_per_side; i >= 0; --i) a.points.push_back(upper[i]);
  for (int i = 1; i <= points_per_side; ++i) a.points.push_back(lower[i]);
  return a;
}

Airfoil Airfoil::FlatPlate(int points_per_side) {
  if (points_per_side < 2) throw std::invalid_argument("flat plate points_per_side must be >= 2");
  Airfoil a;
  a.name = "flat";
  a.naca4_mean_line = Naca4MeanLine{};
  const std::vector<double> s = SpacingParameters(points_per_side, Spacing::kUniform);
  for (int i = points_per_side; i >= 0; --i) a.points.emplace_back(s[i], 0.0);
  for (int i = 1; i <= points_per_side; ++i) a.points.emplace_back(s[i], 0.0);
  return a;
}

Airfoil Airfoil::BevelledPlate(double thickness, double bevel, int points_per_side,
                               Spacing spacing) {
  if (!(thickness > 0.0 && thickness <= 0.2)) {
    throw std::invalid_argument("bevelled plate thickness must be in (0, 0.2] of the chord");
  }
  if (!(bevel > 0.0 && bevel <= 0.5)) {
    throw std::invalid_argument("bevelled plate bevel must be in (0, 0.5] of the chord");
  }
  if (points_per_side < 2) throw std::invalid_argument("bevelled plate points_per_side must be >= 2");
  Airfoil a;
  std::ostringstream name;
  name << "bevelled plate t/c " << thickness << ", bevel " << bevel;
  a.name = name.str();
  a.naca4_mean_line = Naca4MeanLine{};
  const std::vector<double> s = SpacingParameters(points_per_side, spacing);
  auto half = [&](double x) { return 0.5 * thickness * std::min({1.0, x / bevel, (1.0 - x) / bevel}); };
  // Exactly 0 at both ends (the sharp edges), and exactly symmetric about z = 0.
  for (int i = points_per_side; i >= 0; --i) a.points.emplace_back(s[i], i == 0 || i == points_per_side ? 0.0 : half(s[i]));
  for (int i = 1; i <= points_per_side; ++i) a.points.emplace_back(s[i], i == points_per_side ? 0.0 : -half(s[i]));
  return a;
}

namespace {

double Orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

// Whether segments pq and rs cross at an interior point of both, or lie on one line and share a
// stretch of positive length. Touching at a single point is not counted: a closed trailing edge's
// first and last segments share their end (a pinch elsewhere is rare and harmless enough).
bool SegmentsMeet(const Vec2& p, const Vec2& q, const Vec2& r, const Vec2& s) {
  const double o1 = Orientation(p, q, r), o2 = Orientation(p, q, s);
  const double o3 = Orientation(r, s, p), o4 = Orientation(r, s, q);
  if (((o1 > 0.0 && o2 < 0.0) || (o1 < 0.0 && o2 > 0.0)) &&
      ((o3 > 0.0 && o4 < 0.0) || (o3 < 0.0 && o4 > 0.0))) {
    return true;
  }
  if (o1 != 0.0 || o2 != 0.0) return false;
  // Collinear: overlap of the two parameter ranges along pq.
  const Vec2 d = q - p;
  const double length2 = d.squaredNorm();
  if (!(length2 > 0.0)) return false;
  const double t0 = (r - p).dot(d) / length2, t1 = (s - p).dot(d) / length2;
  const double lo = std::max(0.0, std::min(t0, t1)), hi = std::min(1.0, std::max(t0, t1));
  return hi - lo > 1e-12;
}

}  // namespace

std::pair<int, int> FirstSelfIntersection(const std::vector<Vec2>& points) {
  const int segments = static_cast<int>(points.size()) - 1;
  for (int j = 0; j < segments; ++j) {
    for (int k = j + 2; k < segments; ++k) {
      if (SegmentsMeet(points[j], points[j + 1], points[k], points[k + 1])) return {j, k};
    }
  }
  return {-1, -1};
}

Airfoil Airfoil::FromSeligFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open airfoil file");
  return FromSelig(in, path);
}

Airfoil Airfoil::FromSelig(std::istream& in, const std::string& path) {
  Airfoil a;
  std::string line;
  int line_no = 0;
  std::vector<int> lines;  // each point's line in the file
  while (std::getline(in, line)) {
    ++line_no;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    std::istringstream ss(line);
    double x, z;
    if (!(ss >> x >> z)) {
      if (a.points.empty() && a.name.empty()) {  // the title line
        a.name = line.substr(first);
        while (!a.name.empty() && (a.name.back() == '\r' || a.name.back() == ' ')) a.name.pop_back();
        continue;
      }
      throw std::runtime_error(path + ":" + std::to_string(line_no) +
                               ": expected two numbers 'x z', got '" + line + "'");
    }
    std::string rest;
    if (ss >> rest) {
      throw std::runtime_error(path + ":" + std::to_string(line_no) +
                               ": expected two numbers 'x z', got extra text '" + rest + "'");
    }
    a.points.emplace_back(x, z);
    lines.push_back(line_no);
  }
  if (a.points.size() < 5) {
    throw std::runtime_error(path + ": expected at least 5 coordinate lines in Selig format, got " +
                             std::to_string(a.points.size()));
  }
  const int le = a.LeadingEdgeIndex();
  if (le == 0 || le == static_cast<int>(a.points.size()) - 1) {
    throw std::runtime_error(path + ": points must run upper TE -> LE -> lower TE (Selig order)");
  }
  if (a.points[le / 2].y() < a.points[(le + a.points.size()) / 2].y()) {
    throw std::runtime_error(path +
                             ": the first half of the points lies below the second half; Selig "
                             "order is upper TE -> LE -> lower TE");
  }
  // A contour that crosses or runs back over itself (a surface given twice, a zero-thickness tail
  // of coincident upper and lower points) passes the checks above and gives nonsense loads.
  const auto [first, second] = FirstSelfIntersection(a.points);
  if (first >= 0) {
    throw std::runtime_error(
        path + ":" + std::to_string(lines[second]) + ": the contour crosses or runs over itself: "
        "the segment from line " + std::to_string(lines[first]) + " to line " +
        std::to_string(lines[first + 1]) + " meets the one from line " +
        std::to_string(lines[second]) + " to line " + std::to_string(lines[second + 1]) +
        "; expected each surface once (upper TE -> LE -> lower TE) with some thickness between "
        "them (a thin wing takes the mean line of a thick section, or airfoil: flat)");
  }
  return a;
}

int Airfoil::LeadingEdgeIndex() const {
  int le = 0;
  for (int i = 1; i < static_cast<int>(points.size()); ++i) {
    if (points[i].x() < points[le].x()) le = i;
  }
  return le;
}

namespace {

// Points at parameters s in [0,1] along a polyline, by arc length fraction.
std::vector<Vec2> SampleByArcLength(const std::vector<Vec2>& poly, const std::vector<double>& s) {
  std::vector<double> len(poly.size(), 0.0);
  for (size_t i = 1; i < poly.size(); ++i) len[i] = len[i - 1] + (poly[i] - poly[i - 1]).norm();
  std::vector<Vec2> out;
  size_t seg = 1;
  for (double u : s) {
    const double target = u * len.back();
    while (seg < poly.size() - 1 && len[seg] < target) ++seg;
    const double d = len[seg] - len[seg - 1];
    const double w = d > 0.0 ? (target - len[seg - 1]) / d : 0.0;
    out.push_back((1.0 - w) * poly[seg - 1] + w * poly[seg]);
  }
  out.front() = poly.front();
  out.back() = poly.back();
  return out;
}

// z of a surface polyline (LE first) at x: linear in x on the first segment, from the LE, whose
// x range holds x; the nearer end point's z when x lies outside the surface's range (an open TE
// whose two ends sit at slightly different x).
double SurfaceZAt(const std::vector<Vec2>& surface, double x) {
  for (size_t i = 1; i < surface.size(); ++i) {
    const Vec2& a = surface[i - 1];
    const Vec2& b = surface[i];
    if ((x - a.x()) * (x - b.x()) > 0.0) continue;
    const double d = b.x() - a.x();
    const double w = d != 0.0 ? (x - a.x()) / d : 0.0;
    return (1.0 - w) * a.y() + w * b.y();
  }
  const Vec2& le = surface.front();
  const Vec2& te = surface.back();
  return std::abs(x - le.x()) < std::abs(x - te.x()) ? le.y() : te.y();
}

}  // namespace

Airfoil Airfoil::Resampled(int points_per_side, Spacing spacing) const {
  const int le = LeadingEdgeIndex();
  // Both surfaces LE -> TE.
  std::vector<Vec2> upper(points.begin(), points.begin() + le + 1);
  std::reverse(upper.begin(), upper.end());
  std::vector<Vec2> lower(points.begin() + le, points.end());
  const std::vector<double> s = SpacingParameters(points_per_side, spacing);
  const std::vector<Vec2> u = SampleByArcLength(upper, s);
  const std::vector<Vec2> l = SampleByArcLength(lower, s);
  Airfoil a;
  a.name = name;
  a.naca4_mean_line = naca4_mean_line;
  for (int i = points_per_side; i >= 0; --i) a.points.push_back(u[i]);
  for (int i = 1; i <= points_per_side; ++i) a.points.push_back(l[i]);
  return a;
}

std::vector<Vec2> Airfoil::MeanLine(int intervals, Spacing spacing) const {
  if (intervals < 1) throw std::invalid_argument("mean line intervals must be >= 1");
  const std::vector<double> s = SpacingParameters(intervals, spacing);
  std::vector<Vec2> out;
  out.reserve(s.size());
  if (naca4_mean_line) {
    const double m = naca4_mean_line->max_camber, p = naca4_mean_line->camber_position;
    for (double x : s) {
      double yc, dyc;
      Naca4Camber(m, p, x, &yc, &dyc);
      out.emplace_back(x, yc);
    }
    // As in Naca4: the closed form leaves about 1e-17 at x = 1; the TE is exactly on the chord.
    out.back() = Vec2(1.0, 0.0);
    return out;
  }
  if (points.size() < 3) {
    throw std::invalid_argument("airfoil '" + name + "': a mean line needs at least 3 points, got " +
                                std::to_string(points.size()));
  }
  const int le = LeadingEdgeIndex();
  std::vector<Vec2> upper(points.begin(), points.begin() + le + 1);
  std::reverse(upper.begin(), upper.end());
  std::vector<Vec2> lower(points.begin() + le, points.end());
  const Vec2 leading_edge = points[le];
  const Vec2 trailing_edge = 0.5 * (points.front() + points.back());
  for (double u : s) {
    const double x = (1.0 - u) * leading_edge.x() + u * trailing_edge.x();
    out.emplace_back(x, 0.5 * (SurfaceZAt(upper, x) + SurfaceZAt(lower, x)));
  }
  out.front() = leading_edge;
  out.back() = trailing_edge;
  return out;
}

}  // namespace upanel
