// Airfoil: the NACA 4-digit generator against its defining formula, resampling, the flat plate and
// the mean line, and the Selig reader's handling of good and malformed files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "solver/geometry/airfoil.h"

namespace upanel {
namespace {

// NACA 4-digit half thickness with the closed-TE coefficient (-0.1036), as Naca4 uses.
double NacaHalfThickness(double t, double x) {
  return 5.0 * t *
         (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
          0.1036 * x * x * x * x);
}

// z of a polyline surface (points in increasing x) at x, by linear interpolation.
double SurfaceAt(const std::vector<Vec2>& surface, double x) {
  for (size_t i = 1; i < surface.size(); ++i) {
    if (surface[i].x() >= x) {
      const double w = (x - surface[i - 1].x()) / (surface[i].x() - surface[i - 1].x());
      return (1.0 - w) * surface[i - 1].y() + w * surface[i].y();
    }
  }
  return surface.back().y();
}

// Thickness of a contour (Selig order) at x/c.
double ThicknessAt(const Airfoil& a, double x) {
  const int le = a.LeadingEdgeIndex();
  std::vector<Vec2> upper(a.points.begin(), a.points.begin() + le + 1);
  std::reverse(upper.begin(), upper.end());
  std::vector<Vec2> lower(a.points.begin() + le, a.points.end());
  return SurfaceAt(upper, x) - SurfaceAt(lower, x);
}

TEST(Naca4, ThicknessAtThirtyPercentChordIsTheDesignationThickness) {
  // Uniform spacing with 10 intervals puts a node at x = 0.3: the contour there is the formula.
  const Airfoil a = Airfoil::Naca4("0012", 10, Spacing::kUniform);
  const double formula = 2.0 * NacaHalfThickness(0.12, 0.3);
  EXPECT_NEAR(ThicknessAt(a, 0.3), formula, 1e-12);
  // The formula gives 0.12002 at x = 0.3 (the maximum, 0.12, is at x = 0.2998): 1e-4 tolerance.
  EXPECT_NEAR(ThicknessAt(a, 0.3), 0.12, 1e-4);
  // With cosine spacing x = 0.3 falls between nodes; 60 intervals interpolate it to 1e-4.
  const Airfoil c = Airfoil::Naca4("0012", 60, Spacing::kCosine);
  EXPECT_NEAR(ThicknessAt(c, 0.3), 0.12, 1e-4);
}

TEST(Naca4, ContourIsClosedAndRunsUpperTrailingEdgeToLowerTrailingEdge) {
  const Airfoil a = Airfoil::Naca4("2412", 20);
  ASSERT_EQ(a.points.size(), 41u);
  EXPECT_EQ(a.points.front(), a.points.back());
  EXPECT_EQ(a.points.front(), Vec2(1.0, a.points.front().y()));
  EXPECT_GT(a.points[10].y(), a.points[30].y());  // upper half first
  EXPECT_EQ(a.name, "NACA 2412");
}

TEST(Naca4, SymmetricSectionIsExactlySymmetricAboutTheChord) {
  const Airfoil a = Airfoil::Naca4("0012", 30);
  const int n = 30;
  EXPECT_EQ(a.points[0], Vec2(1.0, 0.0));
  EXPECT_EQ(a.points[n], Vec2(0.0, 0.0));
  for (int i = 0; i <= n; ++i) {
    EXPECT_EQ(a.points[i].x(), a.points[2 * n - i].x());
    EXPECT_EQ(a.points[i].y(), -a.points[2 * n - i].y());
  }
}

TEST(Naca4, RejectsMalformedDesignations) {
  EXPECT_THROW(Airfoil::Naca4("012", 10), std::invalid_argument);
  EXPECT_THROW(Airfoil::Naca4("00a2", 10), std::invalid_argument);
  EXPECT_THROW(Airfoil::Naca4("0000", 10), std::invalid_argument);
  EXPECT_THROW(Airfoil::Naca4("2012", 10), std::invalid_argument);  // camber without position
}

TEST(Airfoil, ResampledKeepsLeadingAndTrailingEdges) {
  const Airfoil fine = Airfoil::Naca4("0012", 200);
  const Airfoil r = fine.Resampled(16, Spacing::kCosine);
  ASSERT_EQ(r.points.size(), 33u);
  EXPECT_EQ(r.LeadingEdgeIndex(), 16);
  EXPECT_EQ(r.points[16], fine.points[fine.LeadingEdgeIndex()]);
  EXPECT_EQ(r.points.front(), fine.points.front());
  EXPECT_EQ(r.points.back(), fine.points.back());
  // Resampled points lie on the fine contour: the thickness at 30 % chord is still 0.12.
  EXPECT_NEAR(ThicknessAt(fine.Resampled(80, Spacing::kCosine), 0.3), 0.12, 2e-4);
}

// NACA 4-digit mean line z_c(x), written out from its definition.
double NacaMeanLine(double m, double p, double x) {
  return x < p ? m / (p * p) * (2.0 * p * x - x * x)
               : m / ((1.0 - p) * (1.0 - p)) * ((1.0 - 2.0 * p) + 2.0 * p * x - x * x);
}

TEST(Airfoil, FlatPlateIsTheChordLineTraversedTwice) {
  const Airfoil a = Airfoil::FlatPlate(4);
  EXPECT_EQ(a.name, "flat");
  ASSERT_EQ(a.points.size(), 9u);
  EXPECT_EQ(a.LeadingEdgeIndex(), 4);
  EXPECT_EQ(a.points.front(), Vec2(1.0, 0.0));
  EXPECT_EQ(a.points.back(), Vec2(1.0, 0.0));
  for (int i = 0; i <= 4; ++i) {
    EXPECT_EQ(a.points[i], a.points[8 - i]);
    EXPECT_EQ(a.points[i].y(), 0.0);
  }
  EXPECT_EQ(Airfoil::FlatPlate().points.size(), 5u);
  EXPECT_THROW(Airfoil::FlatPlate(1), std::invalid_argument);
  for (const Vec2& q : a.MeanLine(6, Spacing::kCosine)) EXPECT_EQ(q.y(), 0.0);
}

TEST(Airfoil, NacaMeanLineIsTheAnalyticCamberLine) {
  const Airfoil a = Airfoil::Naca4("2412", 12);
  const std::vector<double> s = SpacingParameters(30, Spacing::kCosine);
  for (const Airfoil& b : {a, a.Resampled(7, Spacing::kUniform)}) {  // kept by Resampled
    const std::vector<Vec2> mean = b.MeanLine(30, Spacing::kCosine);
    ASSERT_EQ(mean.size(), 31u);
    for (int i = 0; i <= 30; ++i) {
      EXPECT_EQ(mean[i].x(), s[i]);
      EXPECT_NEAR(mean[i].y(), NacaMeanLine(0.02, 0.4, s[i]), 1e-15);
    }
    EXPECT_EQ(mean.front(), Vec2(0.0, 0.0));
    EXPECT_EQ(mean.back(), Vec2(1.0, 0.0));
  }
  // The maximum camber is m at x = p.
  const std::vector<Vec2> uniform = a.MeanLine(10, Spacing::kUniform);
  EXPECT_NEAR(uniform[4].y(), 0.02, 1e-15);
}

TEST(Airfoil, MeanLineOfAContourIsTheMeanOfItsSurfaces) {
  // Upper (0, 0) (0.5, 0.08) (1, 0.01), lower (0, 0) (0.5, -0.02) (1, -0.004), LE -> TE; both
  // linear between points, so the mean at x is exact: 0.03 at x = 0.5, 0.015 at x = 0.25.
  Airfoil a;
  a.name = "kite";
  a.points = {{1.0, 0.01}, {0.5, 0.08}, {0.0, 0.0}, {0.5, -0.02}, {1.0, -0.004}};
  const std::vector<Vec2> mean = a.MeanLine(4, Spacing::kUniform);
  ASSERT_EQ(mean.size(), 5u);
  const double expected[] = {0.0, 0.015, 0.03, 0.5 * (0.045 - 0.012), 0.003};
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(mean[i].x(), 0.25 * i, 1e-15);
    EXPECT_NEAR(mean[i].y(), expected[i], 1e-15) << "point " << i;
  }
  // A fine NACA 2412 contour without its analytic line: the mean of the surfaces at one x differs
  // from the camber line because the thickness is laid off normal to that line (second order in
  // its slope): measured 3.5e-4 chord beyond 10 % chord, and 1.4e-3 near the nose, where the
  // contour's LE (its minimum-x point) lies off the camber line's origin.
  Airfoil naca = Airfoil::Naca4("2412", 400);
  naca.naca4_mean_line.reset();
  const std::vector<Vec2> from_contour = naca.MeanLine(20, Spacing::kCosine);
  for (const Vec2& q : from_contour) {
    EXPECT_NEAR(q.y(), NacaMeanLine(0.02, 0.4, q.x()), q.x() < 0.1 ? 2e-3 : 5e-4) << "x = " << q.x();
  }
  EXPECT_EQ(from_contour.back(), Vec2(1.0, 0.0));
  EXPECT_THROW(a.MeanLine(0, Spacing::kUniform), std::invalid_argument);
}

// A fresh temporary directory per test, removed afterwards.
class SeligFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           (std::string("upanel_selig_") + info->name() + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }

  std::filesystem::path dir_;
};

constexpr const char* kSmallSection =
    "Test section\n"
    "1.0  0.0\n"
    "0.5  0.06\n"
    "0.0  0.0\n"
    "0.5 -0.06\n"
    "1.0  0.0\n";

TEST_F(SeligFile, ReadsTitleAndPoints) {
  const Airfoil a = Airfoil::FromSeligFile(Write("ok.dat", kSmallSection));
  EXPECT_EQ(a.name, "Test section");
  ASSERT_EQ(a.points.size(), 5u);
  EXPECT_EQ(a.LeadingEdgeIndex(), 2);
  EXPECT_EQ(a.points[1], Vec2(0.5, 0.06));
}

TEST_F(SeligFile, AcceptsWindowsLineEndingsAndBlankLines) {
  const Airfoil a = Airfoil::FromSeligFile(
      Write("crlf.dat", "Test section\r\n1 0\r\n\r\n0.5 0.06\r\n0 0\r\n0.5 -0.06\r\n1 0\r\n"));
  EXPECT_EQ(a.name, "Test section");
  EXPECT_EQ(a.points.size(), 5u);
}

TEST_F(SeligFile, NamesFileAndLineOfAMalformedLine) {
  const std::string path =
      Write("bad.dat", "Test section\n1.0 0.0\n0.5 0.06\nzero zero\n0.5 -0.06\n1.0 0.0\n");
  try {
    Airfoil::FromSeligFile(path);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), path + ":4: expected two numbers 'x z', got 'zero zero'");
  }
}

TEST_F(SeligFile, NamesExtraTextOnALine) {
  const std::string path =
      Write("extra.dat", "Test section\n1.0 0.0\n0.5 0.06 0.1\n0.0 0.0\n0.5 -0.06\n1.0 0.0\n");
  try {
    Airfoil::FromSeligFile(path);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), path + ":3: expected two numbers 'x z', got extra text '0.1'");
  }
}

TEST_F(SeligFile, RejectsTooFewPoints) {
  const std::string path = Write("short.dat", "Test section\n1 0\n0 0\n1 0\n");
  try {
    Airfoil::FromSeligFile(path);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ": expected at least 5 coordinate lines in Selig format, got 3");
  }
}

TEST_F(SeligFile, RejectsLowerSurfaceFirst) {
  const std::string path =
      Write("lednicer.dat", "Test section\n1 0\n0.5 -0.06\n0 0\n0.5 0.06\n1 0\n");
  try {
    Airfoil::FromSeligFile(path);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              path +
                  ": the first half of the points lies below the second half; Selig order is "
                  "upper TE -> LE -> lower TE");
  }
}

TEST_F(SeligFile, RejectsAContourThatDoesNotTurnAtTheLeadingEdge) {
  const std::string path =
      Write("le.dat", "Test section\n0 0\n0.2 0.05\n0.5 0.06\n0.8 0.03\n1 0\n");
  try {
    Airfoil::FromSeligFile(path);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ": points must run upper TE -> LE -> lower TE (Selig order)");
  }
}

// Issue 12: contours that pass the Selig-order checks but fold onto themselves ran, with CL
// -0.076 (a zero-thickness tail) and -0.64 (the section given twice) at 5 deg in 2-D.
TEST_F(SeligFile, RefusesAContourThatRunsOverItself) {
  // A zero-thickness tail: the upper surface starts at x = 1.3, the lower ends there, both on z = 0.
  const std::string tail = Write("tail.dat",
                                 "Tailed section\n"
                                 "1.3 0.0\n1.0 0.0\n0.5 0.06\n0.0 0.0\n0.5 -0.06\n1.0 0.0\n"
                                 "1.3 0.0\n");
  try {
    Airfoil::FromSeligFile(tail);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              tail + ":7: the contour crosses or runs over itself: the segment from line 2 to "
                     "line 3 meets the one from line 7 to line 8; expected each surface once "
                     "(upper TE -> LE -> lower TE) with some thickness between them (a thin wing "
                     "takes the mean line of a thick section, or airfoil: flat)");
  }
  // The section given twice, and a lower surface that crosses the upper one.
  const std::string twice = Write("twice.dat",
                                  "Twice\n1.0 0.0\n0.5 0.06\n0.0 0.0\n0.5 -0.06\n1.0 0.0\n"
                                  "0.5 0.06\n0.0 0.0\n0.5 -0.06\n1.0 0.0\n");
  EXPECT_THROW(Airfoil::FromSeligFile(twice), std::runtime_error);
  const std::string crossed = Write("crossed.dat",
                                    "Crossed\n1.0 0.0\n0.6 0.05\n0.3 -0.02\n0.0 0.0\n"
                                    "0.3 0.03\n0.6 -0.05\n1.0 0.0\n");
  EXPECT_THROW(Airfoil::FromSeligFile(crossed), std::runtime_error);
}

TEST(FirstSelfIntersection, FindsCrossingsAndOverlapsButNotAClosedTrailingEdge) {
  EXPECT_EQ(FirstSelfIntersection(Airfoil::Naca4("2412", 40).points), std::make_pair(-1, -1));
  // A closed square: the first and last segments share the closing point.
  EXPECT_EQ(FirstSelfIntersection({{1, 0}, {1, 1}, {0, 1}, {0, 0}, {1, 0}}), std::make_pair(-1, -1));
  // A bow tie: segments 0 and 2 cross at (0.5, 0.5).
  EXPECT_EQ(FirstSelfIntersection({{0, 0}, {1, 1}, {1, 0}, {0, 1}}), std::make_pair(0, 2));
  // Back along the same line: segments 0 and 2 overlap on [0.5, 1] x {0}.
  EXPECT_EQ(FirstSelfIntersection({{0, 0}, {1, 0}, {1, 1}, {1, 0}, {0.5, 0}}), std::make_pair(0, 3));
}

TEST_F(SeligFile, ReportsAMissingFile) {
  const std::string path = (dir_ / "missing.dat").string();
  try {
    Airfoil::FromSeligFile(path);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot open airfoil file");
  }
}

}  // namespace
}  // namespace upanel

namespace upanel {
namespace {

// The bevelled plate: flat at +-t/2 between the bevels, sharp (z = 0) at both ends, exactly
// symmetric, its mean line the chord.
TEST(BevelledPlate, IsFlatBetweenItsBevelsAndSharpAtBothEdges) {
  const Airfoil a = Airfoil::BevelledPlate(0.02, 0.1, 20, Spacing::kUniform);
  ASSERT_EQ(a.points.size(), 41u);
  EXPECT_EQ(a.points.front(), Vec2(1.0, 0.0));
  EXPECT_EQ(a.points[20], Vec2(0.0, 0.0));
  EXPECT_EQ(a.points.back(), Vec2(1.0, 0.0));
  for (int i = 1; i < 20; ++i) {
    const Vec2& up = a.points[20 - i];
    const Vec2& low = a.points[20 + i];
    EXPECT_EQ(up.x(), low.x());
    EXPECT_EQ(up.y(), -low.y());
    const double x = up.x();
    const double expected = x < 0.1 ? 0.1 * x : x > 0.9 ? 0.1 * (1 - x) : 0.01;
    EXPECT_NEAR(up.y(), expected, 1e-15) << "x " << x;
  }
  for (const Vec2& m : a.MeanLine(8, Spacing::kUniform)) EXPECT_EQ(m.y(), 0.0);
  EXPECT_THROW(Airfoil::BevelledPlate(0.0, 0.1, 8), std::invalid_argument);
  EXPECT_THROW(Airfoil::BevelledPlate(0.02, 0.6, 8), std::invalid_argument);
}

}  // namespace
}  // namespace upanel
