#include "solver/geometry/fuselage.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include "solver/geometry/option_messages.h"

namespace upanel {

namespace {

using option_messages::Fail;
using option_messages::Num;

// Monotone cubic (Fritsch-Carlson) through (xs, ys) with zero slope at both ends, so that the nose
// and base laws, which meet the end sections with zero slope, join it smoothly.
double Pchip(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  const size_t n = xs.size();
  if (x <= xs.front()) return ys.front();
  if (x >= xs.back()) return ys.back();
  const size_t k = static_cast<size_t>(std::upper_bound(xs.begin(), xs.end(), x) - xs.begin()) - 1;
  auto secant = [&](size_t i) { return (ys[i + 1] - ys[i]) / (xs[i + 1] - xs[i]); };
  auto slope = [&](size_t i) {
    if (i == 0 || i + 1 == n) return 0.0;
    const double d0 = secant(i - 1), d1 = secant(i);
    if (d0 * d1 <= 0.0) return 0.0;
    const double h0 = xs[i] - xs[i - 1], h1 = xs[i + 1] - xs[i];
    const double w0 = 2.0 * h1 + h0, w1 = h1 + 2.0 * h0;
    return (w0 + w1) / (w0 / d0 + w1 / d1);
  };
  const double h = xs[k + 1] - xs[k];
  const double t = (x - xs[k]) / h;
  const double m0 = slope(k) * h, m1 = slope(k + 1) * h;
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * ys[k] + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * ys[k + 1] +
         (t3 - t2) * m1;
}

// Scale of a and b in a pointed or rounded end at s = distance from the tip / end length.
double EndFactor(FuselageEnd end, double s) {
  s = std::clamp(s, 0.0, 1.0);
  const double f = s * (2.0 - s);
  return end == FuselageEnd::kRounded ? std::sqrt(f) : f;
}

double SignedPower(double v, double p) {
  if (v == 0.0) return 0.0;
  return std::copysign(std::pow(std::abs(v), p), v);
}

// Over how many line spacings (of the section there) a root's two lines part behind its TE and
// meet ahead of its LE (Build).
constexpr double kOpeningSpacings = 2.0;

// From 0 at t = 0 to 1 at t >= 1, leaving t = 0 with slope 2 (so the fuselage lines that close on a
// root's leading or trailing edge open at once, without sliver panels) and t = 1 with slope 0.
double OpeningBlend(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * (2.0 - t);
}

const char* EndName(FuselageEnd e) {
  switch (e) {
    case FuselageEnd::kPointed:
      return "pointed";
    case FuselageEnd::kRounded:
      return "rounded";
    case FuselageEnd::kFlat:
      return "flat";
  }
  return "?";
}

Vec3 MirrorY(const Vec3& x) { return Vec3(x.x(), -x.y(), x.z()); }

std::string Who(const std::vector<FuselageCutout>& cutouts, size_t c) {
  return cutouts[c].name.empty() ? "cutout " + std::to_string(c) : cutouts[c].name;
}

// One cutout as the fuselage grid sees it: the lower and upper root lines from LE (m = 0) to TE (m
// = n), on fuselage lines j_lower and j_lower + 1.
struct CutoutLines {
  int n = 0;
  int j_lower = 0;
  std::vector<double> theta_lower, theta_upper, x_lower, x_upper;
  double x_le = 0.0, x_te = 0.0;
  int first_station = 0;  // the fuselage station of m = 0
};

}  // namespace

bool FuselageOptions::IsValid(std::string* error) const {
  if (name.empty()) return Fail(error, "name must not be empty");
  if (sections.size() < 2) {
    return Fail(error, "sections: need at least 2, got " + std::to_string(sections.size()));
  }
  for (size_t k = 0; k < sections.size(); ++k) {
    const FuselageSection& s = sections[k];
    const std::string field = "sections[" + std::to_string(k) + "]";
    if (!std::isfinite(s.x) || !std::isfinite(s.z)) return Fail(error, field + " must be finite");
    if (k > 0 && !(s.x > sections[k - 1].x)) {
      return Fail(error, field + ".x (" + Num(s.x) +
                             ") must be strictly greater than the previous section's (" +
                             Num(sections[k - 1].x) + ")");
    }
    if (!(s.width > 0.0))
      return Fail(error, field + ".width must be positive, got " + Num(s.width));
    if (!(s.height > 0.0)) {
      return Fail(error, field + ".height must be positive, got " + Num(s.height));
    }
    if (!(s.exponent >= 1.0 && s.exponent <= 10.0)) {
      return Fail(error, field + ".exponent must be in [1, 10], got " + Num(s.exponent));
    }
  }
  auto check_end = [&](FuselageEnd e, double length, const std::string& field) {
    if (e == FuselageEnd::kFlat) {
      if (length != 0.0) {
        return Fail(error,
                    field + "_length must be 0 for a flat " + field + ", got " + Num(length));
      }
      return true;
    }
    if (!(length > 0.0) || !std::isfinite(length)) {
      return Fail(error, field + "_length must be positive for a " + EndName(e) + " " + field +
                             ", got " + Num(length));
    }
    return true;
  };
  if (!check_end(nose, nose_length, "nose") || !check_end(base, base_length, "base")) return false;
  if (axial_intervals < 4) {
    return Fail(error,
                "axial_intervals must be at least 4, got " + std::to_string(axial_intervals));
  }
  if (circumferential_intervals < 6 || circumferential_intervals % 2 != 0) {
    return Fail(error, "circumferential_intervals must be even and at least 6, got " +
                           std::to_string(circumferential_intervals));
  }
  if (disc_rings < 1) {
    return Fail(error, "disc_rings must be at least 1, got " + std::to_string(disc_rings));
  }
  if (shed_base && base != FuselageEnd::kFlat) {
    return Fail(error, "shed_base needs a flat base (its rim is where the wake leaves), got a " +
                           std::string(EndName(base)) + " base");
  }
  return true;
}

Fuselage::Fuselage(FuselageOptions options) : options_(std::move(options)) {
  std::string error;
  if (!options_.IsValid(&error)) throw std::invalid_argument("FuselageOptions: " + error);
  for (const FuselageSection& sec : options_.sections) {
    section_x_.push_back(sec.x);
    section_a_.push_back(0.5 * sec.width);
    section_b_.push_back(0.5 * sec.height);
    section_z_.push_back(sec.z);
  }
}

double Fuselage::NoseX() const { return options_.sections.front().x - options_.nose_length; }
double Fuselage::BaseX() const { return options_.sections.back().x + options_.base_length; }

FuselageShape Fuselage::ShapeAt(double x) const {
  const std::vector<FuselageSection>& s = options_.sections;
  auto section_shape = [](const FuselageSection& sec, double f) {
    return FuselageShape{f * 0.5 * sec.width, f * 0.5 * sec.height, sec.z, sec.exponent};
  };
  if (x <= s.front().x) {
    if (options_.nose == FuselageEnd::kFlat) return section_shape(s.front(), 1.0);
    return section_shape(s.front(), EndFactor(options_.nose, (x - NoseX()) / options_.nose_length));
  }
  if (x >= s.back().x) {
    if (options_.base == FuselageEnd::kFlat) return section_shape(s.back(), 1.0);
    return section_shape(s.back(), EndFactor(options_.base, (BaseX() - x) / options_.base_length));
  }
  const std::vector<double>& xs = section_x_;
  const size_t k = static_cast<size_t>(std::upper_bound(xs.begin(), xs.end(), x) - xs.begin()) - 1;
  const double w = (x - xs[k]) / (xs[k + 1] - xs[k]);
  return FuselageShape{Pchip(xs, section_a_, x), Pchip(xs, section_b_, x),
                       Pchip(xs, section_z_, x), (1.0 - w) * s[k].exponent + w * s[k + 1].exponent};
}

Vec3 Fuselage::PointAt(double x, double theta) const {
  const FuselageShape sh = ShapeAt(x);
  const double p = 2.0 / sh.exponent;
  return Vec3(x, sh.a * SignedPower(std::sin(theta), p),
              sh.z0 - sh.b * SignedPower(std::cos(theta), p));
}

double Fuselage::ThetaOf(const Vec3& x_body) const {
  const FuselageShape sh = ShapeAt(x_body.x());
  const double q = 0.5 * sh.exponent;
  const double s = SignedPower(x_body.y() / sh.a, q);
  const double c = SignedPower(-(x_body.z() - sh.z0) / sh.b, q);
  double theta = std::atan2(s, c);
  if (theta < 0.0) theta += 2.0 * kPi;
  return theta;
}

double Fuselage::Level(const Vec3& x_body) const {
  const double x = x_body.x();
  if (x < NoseX() || x > BaseX()) return 1.0;
  const FuselageShape sh = ShapeAt(x);
  if (!(sh.a > 0.0) || !(sh.b > 0.0)) return 1.0;
  return std::pow(std::abs(x_body.y() / sh.a), sh.exponent) +
         std::pow(std::abs((x_body.z() - sh.z0) / sh.b), sh.exponent) - 1.0;
}

Mesh Fuselage::Build(const std::vector<FuselageCutout>& cutouts, FuselageLayout* layout) const {
  const FuselageOptions& o = options_;
  const int half = o.circumferential_intervals / 2;  // starboard lines j = 0 (bottom) .. half (top)
  const int ring = 2 * half;
  const double dtheta = kPi / half;
  const double x_nose = NoseX(), x_base = BaseX();

  // The cutouts as root lines on the fuselage grid.
  std::vector<CutoutLines> lines(cutouts.size());
  for (size_t c = 0; c < cutouts.size(); ++c) {
    const std::vector<Vec3>& root = cutouts[c].root_body;
    const std::string who = Who(cutouts, c);
    if (root.size() < 4 || root.size() % 2 != 0) {
      throw std::invalid_argument(who +
                                  ": the root contour needs an even number (>= 4) of points, got " +
                                  std::to_string(root.size()));
    }
    CutoutLines& l = lines[c];
    l.n = static_cast<int>(root.size()) / 2;
    const int n = l.n, m_count = l.n + 1;
    double theta_sum = 0.0;
    for (const Vec3& p : root) {
      const double th = ThetaOf(p);
      if (!(p.y() > 0.0) || !(th > 0.0 && th < kPi)) {
        throw std::invalid_argument(
            who + ": a root point (" + Num(p.x()) + ", " + Num(p.y()) + ", " + Num(p.z()) +
            ") is not on the fuselage's starboard side (theta " + Num(th) +
            " rad): the wing root must meet the side of the body, clear of its top and bottom");
      }
      theta_sum += th;
    }
    for (int m = 0; m < m_count; ++m) {
      const Vec3& lower = root[(n + m) % (2 * n)];
      const Vec3& upper = root[n - m];
      l.theta_lower.push_back(ThetaOf(lower));
      l.theta_upper.push_back(ThetaOf(upper));
      l.x_lower.push_back(lower.x());
      l.x_upper.push_back(upper.x());
      if (m > 0 && !(l.x_lower[m] > l.x_lower[m - 1] && l.x_upper[m] > l.x_upper[m - 1])) {
        throw std::invalid_argument(who +
                                    ": the root contour's x must increase from the leading to the "
                                    "trailing edge on both surfaces (point " +
                                    std::to_string(m) + " from the LE does not)");
      }
      if (m > 0 && m < n && !(l.theta_lower[m] < l.theta_upper[m])) {
        throw std::invalid_argument(
            who +
            ": the root's lower surface lies above its upper surface on the fuselage at point " +
            std::to_string(m) + " from the LE");
      }
    }
    l.x_le = root[n].x();
    l.x_te = root[0].x();
    if (!(l.x_le > x_nose && l.x_te < x_base)) {
      throw std::invalid_argument(who + ": the root (x " + Num(l.x_le) + " to " + Num(l.x_te) +
                                  ") must lie between the nose (" + Num(x_nose) +
                                  ") and the base (" + Num(x_base) + ")");
    }
    const double theta_mid = theta_sum / static_cast<double>(root.size());
    l.j_lower = std::clamp(static_cast<int>(std::floor(theta_mid / dtheta)), 1, half - 2);
  }
  std::vector<size_t> order(lines.size());
  for (size_t c = 0; c < order.size(); ++c) order[c] = c;
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return lines[a].x_le < lines[b].x_le; });
  for (size_t k = 0; k + 1 < order.size(); ++k) {
    const CutoutLines& a = lines[order[k]];
    const CutoutLines& b = lines[order[k + 1]];
    if (!(a.x_te < b.x_le)) {
      throw std::invalid_argument(
          Who(cutouts, order[k]) + " and " + Who(cutouts, order[k + 1]) + " overlap in x (" +
          Num(a.x_le) + " to " + Num(a.x_te) + " and " + Num(b.x_le) + " to " + Num(b.x_te) +
          ") at their roots: the roots on one fuselage must lie one behind the other");
    }
  }

  // Axial stations: the free gaps (nose to the first root, between roots, last root to the base),
  // cosine-spaced with a count proportional to their length, and the roots' own points.
  struct StationPlan {
    int cutout = -1;  // -1: a free station at x
    int m = 0;
    double x = 0.0;
  };
  std::vector<StationPlan> plan;
  std::vector<double> gap_start = {x_nose}, gap_end;
  for (size_t k : order) {
    gap_end.push_back(lines[k].x_le);
    gap_start.push_back(lines[k].x_te);
  }
  gap_end.push_back(x_base);
  double free_length = 0.0;
  for (size_t g = 0; g < gap_start.size(); ++g) free_length += gap_end[g] - gap_start[g];
  for (size_t g = 0; g < gap_start.size(); ++g) {
    const double len = gap_end[g] - gap_start[g];
    const int intervals =
        std::max(2, static_cast<int>(std::lround(o.axial_intervals * len / free_length)));
    const std::vector<double> t = SpacingParameters(intervals, Spacing::kCosine);
    const int first = g == 0 ? 0 : 1;
    for (int i = first; i < intervals; ++i) {
      plan.push_back({-1, 0, gap_start[g] + len * t[i]});
    }
    if (g + 1 == gap_start.size()) {
      plan.push_back({-1, 0, x_base});
    } else {
      CutoutLines& l = lines[order[g]];
      l.first_station = static_cast<int>(plan.size());
      for (int m = 0; m <= l.n; ++m) plan.push_back({static_cast<int>(order[g]), m, l.x_lower[m]});
    }
  }
  plan.front().x = x_nose;
  const int n_stations = static_cast<int>(plan.size());

  // theta of every starboard line at a station: each root's two lines pinned (at its own stations
  // to the root points; elsewhere blended from its end point to the uniform positions over a root
  // chord), the lines between pinned ones uniform in theta.
  // Roots one behind the other may use the same lines; at a station the nearest root's pins win.
  auto line_thetas = [&](int station) {
    std::map<int, std::pair<double, double>> pins = {{0, {-1.0, 0.0}}, {half, {-1.0, kPi}}};
    auto pin = [&](int j, double distance, double theta) {
      const auto it = pins.find(j);
      if (it == pins.end() || distance < it->second.first) pins[j] = {distance, theta};
    };
    const StationPlan& sp = plan[station];
    for (size_t c = 0; c < lines.size(); ++c) {
      const CutoutLines& l = lines[c];
      double lo, up, distance = 0.0;
      if (sp.cutout == static_cast<int>(c)) {
        lo = l.theta_lower[sp.m];
        up = l.theta_upper[sp.m];
      } else {
        // Over two line spacings of the section at the root's end, or less where the nose or the
        // base is nearer: the lines are back at their uniform places at both ends, so a flat
        // nose's and base's rings are the same polygon scaled (an inlet and an exhaust of equal
        // shape balance exactly). The two lines meet at the root's LE and TE point, and between
        // them the first panel is about as wide as it is long only if they part that fast: over a
        // root chord (as before) a 7 m fuselage on 20 panels around had a panel of 0.0004 m^2
        // behind the wing's TE, beside the wake's path, with Cp -2812 and a fuselage CL of -0.53.
        const bool ahead = sp.x < l.x_le;
        const double end_x = ahead ? l.x_le : l.x_te;
        const FuselageShape end_shape = ShapeAt(end_x);
        const double spacing = dtheta * 0.5 * (end_shape.a + end_shape.b);
        const double end_theta = ahead ? l.theta_lower.front() : l.theta_lower.back();
        const double reach = std::min({l.x_te - l.x_le, kOpeningSpacings * spacing,
                                       ahead ? l.x_le - x_nose : x_base - l.x_te});
        distance = ahead ? l.x_le - sp.x : sp.x - l.x_te;
        const double w = OpeningBlend(distance / reach);
        lo = end_theta + w * (l.j_lower * dtheta - end_theta);
        up = end_theta + w * ((l.j_lower + 1) * dtheta - end_theta);
      }
      pin(l.j_lower, distance, lo);
      pin(l.j_lower + 1, distance, up);
    }
    std::vector<std::pair<int, double>> pinned;
    for (const auto& [j, value] : pins) pinned.push_back({j, value.second});
    std::vector<double> theta(half + 1, 0.0);
    for (size_t k = 0; k + 1 < pinned.size(); ++k) {
      const auto [ja, ta] = pinned[k];
      const auto [jb, tb] = pinned[k + 1];
      if (ja == jb) {
        if (ta == tb) continue;
        throw std::invalid_argument(
            "two roots claim fuselage line " + std::to_string(ja) + " at x " + Num(sp.x) +
            ": place the roots further apart in x or height, or use more circumferential panels");
      }
      const bool degenerate_ok = jb == ja + 1 && ta == tb;  // a root's LE or TE point
      if (!(tb > ta) && !degenerate_ok) {
        throw std::invalid_argument(
            "fuselage lines " + std::to_string(ja) + " and " + std::to_string(jb) + " cross at x " +
            Num(sp.x) + " (theta " + Num(ta) + " and " + Num(tb) +
            "): the roots are too close in height; use more circumferential panels");
      }
      for (int j = ja; j <= jb; ++j) theta[j] = ta + (tb - ta) * (j - ja) / (jb - ja);
    }
    return theta;
  };

  Mesh mesh;
  std::vector<std::vector<int>> id(n_stations, std::vector<int>(ring, -1));
  auto add_node = [&](const Vec3& x) {
    mesh.nodes_body.push_back(x);
    return mesh.NodeCount() - 1;
  };
  // The root points first, once each, starboard and mirrored.
  FuselageLayout out;
  for (size_t c = 0; c < cutouts.size(); ++c) {
    std::vector<int> star, port;
    for (const Vec3& p : cutouts[c].root_body) {
      star.push_back(add_node(p));
      port.push_back(add_node(MirrorY(p)));
    }
    out.cutout_starboard_nodes.push_back(std::move(star));
    out.cutout_port_nodes.push_back(std::move(port));
  }
  const bool pole_nose = o.nose != FuselageEnd::kFlat, pole_base = o.base != FuselageEnd::kFlat;
  for (int s = 0; s < n_stations; ++s) {
    const StationPlan& sp = plan[s];
    if ((s == 0 && pole_nose) || (s + 1 == n_stations && pole_base)) {
      const FuselageShape sh = ShapeAt(sp.x);
      const int tip = add_node(Vec3(sp.x, 0.0, sh.z0));
      std::fill(id[s].begin(), id[s].end(), tip);
      continue;
    }
    const std::vector<double> theta = line_thetas(s);
    const CutoutLines* own = sp.cutout >= 0 ? &lines[sp.cutout] : nullptr;
    for (int j = 0; j <= half; ++j) {
      if (own != nullptr && (j == own->j_lower || j == own->j_lower + 1)) {
        const int n = own->n;
        const int point = j == own->j_lower ? (n + sp.m) % (2 * n) : n - sp.m;
        id[s][j] = out.cutout_starboard_nodes[sp.cutout][point];
        if (j > 0 && j < half) id[s][ring - j] = out.cutout_port_nodes[sp.cutout][point];
        continue;
      }
      double x = sp.x;
      if (own != nullptr) x = j < own->j_lower ? own->x_lower[sp.m] : own->x_upper[sp.m];
      const FuselageShape sh = ShapeAt(x);
      Vec3 p;
      if (j == 0) {
        p = Vec3(x, 0.0, sh.z0 - sh.b);
      } else if (j == half) {
        p = Vec3(x, 0.0, sh.z0 + sh.b);
      } else {
        p = PointAt(x, theta[j]);
      }
      id[s][j] = add_node(p);
      if (j > 0 && j < half) id[s][ring - j] = add_node(MirrorY(p));
    }
  }

  // Wake paths: from each root's TE station aft along the one of its two lines that leaves the TE
  // point nearer the direction of the root's TE bisector (where the Kutta condition sends the
  // wake), to the base, or to the leading edge of a root further aft whose own lines it is (the
  // edge goes free there). Along the other line, bending away from the bisector, the newest wake
  // row's root panel is twisted (its root edge on the line, its outboard edge leaving along the
  // bisector), and the triangle between the two lines at the TE point read the sheet from the
  // wrong side: on the gallery aircraft with 24 panels around its doublet was the other surface's
  // (Cp -96).
  for (size_t c = 0; c < lines.size(); ++c) {
    const std::vector<Vec3>& root = cutouts[c].root_body;
    const Vec3 te = root.front();
    const Vec3 bisector = ((te - root[1]).normalized() + (te - root.back()).normalized()).normalized();
    const int s_te = lines[c].first_station + lines[c].n;
    auto along = [&](int j) {
      if (s_te + 1 >= n_stations) return 0.0;
      return (mesh.nodes_body[id[s_te + 1][j]] - te).normalized().dot(bisector);
    };
    const int jl = along(lines[c].j_lower) >= along(lines[c].j_lower + 1) ? lines[c].j_lower
                                                                            : lines[c].j_lower + 1;
    std::vector<int> star, port;
    for (int s = lines[c].first_station + lines[c].n; s < n_stations; ++s) {
      const int other = plan[s].cutout;
      if (other >= 0 && other != static_cast<int>(c) &&
          (lines[other].j_lower == jl || lines[other].j_lower + 1 == jl)) {
        break;
      }
      if (star.empty() || star.back() != id[s][jl]) star.push_back(id[s][jl]);
      if (port.empty() || port.back() != id[s][ring - jl]) port.push_back(id[s][ring - jl]);
    }
    out.cutout_starboard_wake_paths.push_back(std::move(star));
    out.cutout_port_wake_paths.push_back(std::move(port));
  }

  // Side panels: (s, j), (s, j+1), (s+1, j+1), (s+1, j) is counter-clockwise seen from outside (s
  // aft, theta from the bottom through starboard). A root's own strip between its two lines is left
  // out; a repeated node (a tip, a root's LE or TE point) makes a triangle.
  auto add_panel = [&](std::array<int, 4> q) {
    int distinct = 0;
    for (int k = 0; k < 4; ++k) distinct += q[k] != q[(k + 1) % 4] ? 1 : 0;
    if (distinct < 3) return -1;
    mesh.panels.push_back(TriangleLast(q));
    return mesh.PanelCount() - 1;
  };
  // The last band's panel j borders the base rim's edge j+1 -> j (a shed base's line panels).
  std::vector<int> rim_panels(ring, -1);
  for (int s = 0; s + 1 < n_stations; ++s) {
    const StationPlan& a = plan[s];
    const StationPlan& b = plan[s + 1];
    const bool inside_root = a.cutout >= 0 && a.cutout == b.cutout;
    for (int j = 0; j < ring; ++j) {
      if (inside_root) {
        const int jl = lines[a.cutout].j_lower;
        if (j == jl || j == ring - jl - 1) continue;
      }
      const int p =
          add_panel({id[s][j], id[s][(j + 1) % ring], id[s + 1][(j + 1) % ring], id[s + 1][j]});
      if (s + 2 == n_stations) rim_panels[j] = p;
    }
  }

  // Flat ends: a disc of rings about the centre node, normal -x at the nose and +x at the base.
  auto add_disc = [&](int s, bool nose, std::vector<int>* panels) {
    const double x = plan[s].x;
    const FuselageShape sh = ShapeAt(x);
    const Vec3 centre(x, 0.0, sh.z0);
    std::vector<std::vector<int>> rings = {id[s]};
    for (int k = 1; k < o.disc_rings; ++k) {
      const double f = 1.0 - static_cast<double>(k) / o.disc_rings;
      std::vector<int> r(ring);
      for (int j = 0; j <= half; ++j) {
        const Vec3& p = mesh.nodes_body[id[s][j]];
        const Vec3 q(x, f * p.y(), sh.z0 + f * (p.z() - sh.z0));
        r[j] = add_node(q);
        if (j > 0 && j < half) r[ring - j] = add_node(MirrorY(q));
      }
      rings.push_back(std::move(r));
    }
    rings.push_back(std::vector<int>(ring, add_node(centre)));
    for (size_t k = 0; k + 1 < rings.size(); ++k) {
      for (int j = 0; j < ring; ++j) {
        const int jn = (j + 1) % ring;
        // Looking from -x (the nose face) theta runs clockwise, so outer j -> j+1 -> inner is
        // counter-clockwise seen from the fluid ahead of the nose; the base takes the reverse.
        std::array<int, 4> q = {rings[k][j], rings[k + 1][j], rings[k + 1][jn], rings[k][jn]};
        if (!nose) q = {q[3], q[2], q[1], q[0]};
        const int p = add_panel(q);
        if (p >= 0) panels->push_back(p);
      }
    }
  };
  if (!pole_nose) add_disc(0, true, &out.nose_disc_panels);
  if (!pole_base) add_disc(n_stations - 1, false, &out.base_disc_panels);

  Component comp;
  comp.name = o.name;
  comp.first_panel = 0;
  comp.panel_count = mesh.PanelCount();
  comp.lifting = false;
  if (!out.nose_disc_panels.empty()) comp.faces.push_back({"nose", out.nose_disc_panels});
  if (!out.base_disc_panels.empty()) comp.faces.push_back({"base", out.base_disc_panels});
  mesh.components.push_back(std::move(comp));
  if (o.shed_base) {
    // Rim edge rim[(j + 1) % ring] -> rim[j] is traversed that way by its side panel
    // rim_panels[j], the line's upper panel.
    const std::vector<int>& rim = id[n_stations - 1];
    const auto rim_line = [&](const std::vector<int>& js, const std::string& side) {
      SheddingLine line;
      line.name = o.name + ".base_" + side;
      for (int j : js) line.nodes.push_back(rim[j]);
      for (size_t k = 0; k + 1 < js.size(); ++k) {
        const int p = rim_panels[js[k + 1]];
        if (p < 0) {
          throw std::invalid_argument("fuselage " + o.name + ": shed_base: the base rim's edge " +
                                      std::to_string(k) + " on the " + side +
                                      " side has no side panel (a wing root reaching the base?)");
        }
        line.upper_panels.push_back(p);
        line.lower_panels.push_back(-1);
      }
      line.open_base = true;
      line.open_face = out.base_disc_panels;
      mesh.shedding_lines.push_back(std::move(line));
    };
    std::vector<int> starboard, port;  // top down the starboard side; bottom up the port side
    for (int j = half; j >= 0; --j) starboard.push_back(j);
    for (int j = ring; j >= half; --j) port.push_back(j % ring);
    rim_line(starboard, "starboard");
    rim_line(port, "port");
  }
  if (layout != nullptr) *layout = std::move(out);
  return mesh;
}

}  // namespace upanel
