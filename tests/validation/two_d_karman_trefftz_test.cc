// Steady 2-D panel solution against an exact conformal-mapping solution: a cambered
// Karman-Trefftz airfoil at 5 deg.
//
// Mapping (Karman & Trefftz): z = n b (1 + r^n) / (1 - r^n), r = (zeta - b)/(zeta + b), takes the
// circle |zeta - zeta0| = a through zeta = b to an airfoil with trailing-edge angle (2 - n) pi.
// Here b = 1, zeta0 = -0.1 + 0.05i, n = 1.9 (18 deg TE angle): about 13 % thick with about 2.5 %
// camber. The flow about the circle is the uniform stream at the angle of attack plus a doublet
// and the circulation that puts the rear stagnation point at zeta = b (Kutta); its complex
// velocity divided by dz/dzeta gives the exact surface speed. The airfoil is put in body axes by
// its chord line (TE to the farthest contour point), chord 1.
//
// The panels' nodes lie on the exact contour at equal steps of the circle angle (which clusters
// them at both ends). Each panel centre is compared with the exact Cp at the nearest point of the
// exact contour (found by golden-section search on the panel's arc).
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "solver/two_d/simulation_2d.h"

namespace upanel::two_d {
namespace {

using Complex = std::complex<double>;
constexpr double kDeg = kPi / 180.0;

class KarmanTrefftz {
 public:
  KarmanTrefftz() {
    theta_te_ = std::arg(Complex(b_, 0.0) - zeta0_);
    z_te_ = Map(Zeta(theta_te_));
    // Leading edge: the contour point farthest from the TE.
    const double t = Maximise([this](double th) { return std::abs(Map(Zeta(th)) - z_te_); },
                              theta_te_ + 0.5 * kPi, theta_te_ + 1.5 * kPi);
    z_le_ = Map(Zeta(t));
    chord_ = std::abs(z_te_ - z_le_);
    chord_angle_ = std::arg(z_te_ - z_le_);
  }

  double theta_te() const { return theta_te_; }
  Complex Zeta(double theta) const { return zeta0_ + a_ * std::polar(1.0, theta); }
  // Contour point at circle angle theta in body axes (chord 1, LE at 0, TE at (1, 0)).
  Vec2 BodyPoint(double theta) const {
    const Complex w = (Map(Zeta(theta)) - z_le_) * std::polar(1.0, -chord_angle_) / chord_;
    return {w.real(), w.imag()};
  }
  // Complex velocity u - i w about the circle (unit speed) at incidence alpha to the chord line.
  Complex CircleVelocity(const Complex& zeta, double alpha) const {
    const double alpha_map = alpha + chord_angle_;
    const Complex d = zeta - zeta0_;
    return std::polar(1.0, -alpha_map) - a_ * a_ * std::polar(1.0, alpha_map) / (d * d) -
           Complex(0.0, 1.0) * Circulation(alpha) / (2.0 * kPi * d);
  }
  // Exact Cp on the contour at circle angle theta, for incidence alpha to the chord line.
  double Cp(double theta, double alpha) const {
    const Complex zeta = Zeta(theta);
    return 1.0 - std::norm(CircleVelocity(zeta, alpha) / MapDerivative(zeta));
  }
  // Counter-clockwise circulation (unit speed) satisfying Kutta at zeta = b; the lift is
  // -rho U Gamma_ccw.
  double Circulation(double alpha) const {
    return 4.0 * kPi * a_ * std::sin(theta_te_ - (alpha + chord_angle_));
  }
  double ExactCl(double alpha) const { return -2.0 * Circulation(alpha) / chord_; }

  // Selig-order airfoil with `panels` panels at equal circle-angle steps.
  Airfoil Section(int panels) const {
    Airfoil a;
    a.name = "Karman-Trefftz";
    for (int i = 0; i <= panels; ++i) a.points.push_back(BodyPoint(Theta(i, panels)));
    a.points.back() = a.points.front();
    return a;
  }
  double Theta(int i, int panels) const { return theta_te_ + 2.0 * kPi * i / panels; }

  static double Maximise(const std::function<double(double)>& f, double lo, double hi) {
    for (int it = 0; it < 200; ++it) {
      const double m1 = lo + 0.381966 * (hi - lo), m2 = lo + 0.618034 * (hi - lo);
      if (f(m1) > f(m2)) hi = m2; else lo = m1;
    }
    return 0.5 * (lo + hi);
  }

 private:
  Complex Map(const Complex& zeta) const {
    const Complex rn = std::pow((zeta - b_) / (zeta + b_), n_);
    return n_ * b_ * (1.0 + rn) / (1.0 - rn);
  }
  Complex MapDerivative(const Complex& zeta) const {
    const Complex r = (zeta - b_) / (zeta + b_), rn = std::pow(r, n_);
    return 4.0 * n_ * n_ * b_ * b_ * std::pow(r, n_ - 1.0) /
           ((1.0 - rn) * (1.0 - rn) * (zeta + b_) * (zeta + b_));
  }

  double b_ = 1.0, n_ = 1.9;
  Complex zeta0_{-0.1, 0.05};
  double a_ = std::abs(Complex(1.0, 0.0) - Complex(-0.1, 0.05));
  double theta_te_ = 0.0, chord_ = 1.0, chord_angle_ = 0.0;
  Complex z_te_, z_le_;
};

struct CpError {
  double max_away_from_te = 0.0;  // panels with centre x < 0.95 c
  double x_of_max = 0.0;
  double max_mid_chord = 0.0;     // panels with centre 0.05 c < x < 0.95 c
  double cl = 0.0, exact_cl = 0.0;
};

CpError Compare(const KarmanTrefftz& kt, int panels, double alpha) {
  const Airfoil section = kt.Section(panels);
  const Step2DResult r = Simulation2D::SolveSteady(section, alpha, Simulation2DOptions{});
  CpError e;
  e.cl = r.cl;
  e.exact_cl = kt.ExactCl(alpha);
  for (int j = 0; j < panels; ++j) {
    const Vec2 centre = 0.5 * (section.points[j] + section.points[j + 1]);
    const double theta = KarmanTrefftz::Maximise(
        [&](double th) { return -(kt.BodyPoint(th) - centre).squaredNorm(); }, kt.Theta(j, panels),
        kt.Theta(j + 1, panels));
    const double error = std::abs(r.cp[j] - kt.Cp(theta, alpha));
    if (centre.x() < 0.95 && error > e.max_away_from_te) {
      e.max_away_from_te = error;
      e.x_of_max = centre.x();
    }
    if (centre.x() > 0.05 && centre.x() < 0.95) e.max_mid_chord = std::max(e.max_mid_chord, error);
  }
  return e;
}

TEST(TwoDKarmanTrefftz, ExactSolutionIsSelfConsistent) {
  const KarmanTrefftz kt;
  EXPECT_NEAR(kt.BodyPoint(kt.theta_te()).x(), 1.0, 1e-12);
  EXPECT_NEAR(kt.BodyPoint(kt.theta_te()).y(), 0.0, 1e-12);
  // Kutta: the rear stagnation point of the circle flow is the TE's pre-image; Cp = 1 at the
  // front stagnation point.
  EXPECT_NEAR(std::abs(kt.CircleVelocity(Complex(1.0, 0.0), 5 * kDeg)), 0.0, 1e-14);
  double cp_max = -10.0;
  for (int i = 1; i < 4000; ++i) cp_max = std::max(cp_max, kt.Cp(kt.Theta(i, 4000), 5 * kDeg));
  EXPECT_NEAR(cp_max, 1.0, 1e-4);
}

TEST(TwoDKarmanTrefftz, PanelCpConvergesToTheMappingSolutionAtFiveDegrees) {
  const KarmanTrefftz kt;
  const double alpha = 5 * kDeg;
  const CpError e100 = Compare(kt, 100, alpha);
  const CpError e200 = Compare(kt, 200, alpha);
  const CpError e400 = Compare(kt, 400, alpha);
  // Measured: max |dCp| (x < 0.95 c) 100 panels 6.0e-2, 200 panels 2.4e-2, 400 panels 1.0e-2, the
  // largest at the leading-edge suction peak; over 0.05 c < x < 0.95 c 2.0e-2, 1.0e-2, 5.0e-3.
  EXPECT_LT(e200.max_away_from_te, 0.03);
  EXPECT_LT(e400.max_away_from_te, 0.013);
  EXPECT_GT(e100.max_away_from_te / e200.max_away_from_te, 2.0);
  EXPECT_GT(e200.max_away_from_te / e400.max_away_from_te, 2.0);
  EXPECT_LT(e400.max_mid_chord, 0.007);
  // Lift from the pressure integral (measured -2.3 %, -1.1 %, -0.52 %). It converges at first
  // order here: the error is set by how the discrete Kutta condition meets the wedge-flow mode of
  // a finite-angle trailing edge (with this method the order falls from about 1.3 for a cusped
  // Joukowski TE to about 0.75 for a 72 deg wedge), not by the panel-centre offset.
  EXPECT_NEAR(e100.cl / e100.exact_cl, 1.0, 0.03);
  EXPECT_NEAR(e200.cl / e200.exact_cl, 1.0, 0.014);
  EXPECT_NEAR(e400.cl / e400.exact_cl, 1.0, 0.007);
  EXPECT_GT((e100.cl - e100.exact_cl) / (e200.cl - e200.exact_cl), 1.8);
  RecordProperty("max_dcp_100", std::to_string(e100.max_away_from_te));
  RecordProperty("max_dcp_200", std::to_string(e200.max_away_from_te));
  RecordProperty("max_dcp_400", std::to_string(e400.max_away_from_te));
  std::printf("KT 5 deg: max |dCp| (x<0.95c) 100/200/400 panels = %.3e / %.3e / %.3e at x = "
              "%.4f / %.4f / %.4f; over 0.05c<x<0.95c %.3e / %.3e / %.3e; "
              "CL/CL_exact - 1 = %.2e / %.2e / %.2e (CL_exact %.5f)\n",
              e100.max_away_from_te, e200.max_away_from_te, e400.max_away_from_te, e100.x_of_max,
              e200.x_of_max, e400.x_of_max, e100.max_mid_chord, e200.max_mid_chord,
              e400.max_mid_chord,
              e100.cl / e100.exact_cl - 1, e200.cl / e200.exact_cl - 1,
              e400.cl / e400.exact_cl - 1, e100.exact_cl);
}

}  // namespace
}  // namespace upanel::two_d
