// Simulation2D, Body2D and Motion2D: options validation, kinematics and frames, the Dirichlet
// condition between collocation points, steady/unsteady consistency, Kelvin, wake bookkeeping.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "solver/simulation/circulation_check.h"
#include "solver/two_d/harmonic_fit.h"
#include "solver/two_d/simulation_2d.h"

namespace upanel::two_d {
namespace {

constexpr double kDeg = kPi / 180.0;

std::string ErrorOf(const Motion2DOptions& m) {
  std::string e;
  EXPECT_FALSE(m.IsValid(&e));
  return e;
}

std::string ErrorOf(const Simulation2DOptions& o) {
  std::string e;
  EXPECT_FALSE(o.IsValid(&e));
  return e;
}

TEST(TwoDOptions, DefaultsAreValid) {
  std::string e;
  EXPECT_TRUE(Motion2DOptions{}.IsValid(&e)) << e;
  EXPECT_TRUE(Simulation2DOptions{}.IsValid(&e)) << e;
}

TEST(TwoDOptions, RejectsBadValuesWithMessagesNamingThem) {
  Motion2DOptions m;
  m.speed = 0.0;
  EXPECT_NE(ErrorOf(m).find("speed"), std::string::npos);
  m = {};
  m.heave_omega = -1.0;
  EXPECT_NE(ErrorOf(m).find("omega"), std::string::npos);
  m = {};
  m.pitch_amplitude = NAN;
  EXPECT_NE(ErrorOf(m).find("finite"), std::string::npos);
  Simulation2DOptions o;
  o.chord = -1.0;
  EXPECT_NE(ErrorOf(o).find("chord"), std::string::npos);
  o = {};
  o.time_step = -0.1;
  EXPECT_NE(ErrorOf(o).find("time_step"), std::string::npos);
  o = {};
  o.core_radius = -1.0;
  EXPECT_NE(ErrorOf(o).find("core_radius"), std::string::npos);
  o = {};
  o.steps = -3;
  EXPECT_NE(ErrorOf(o).find("steps"), std::string::npos);

  const Airfoil a = Airfoil::Naca4("0012", 20);
  Motion2DOptions bad;
  bad.speed = -2.0;
  EXPECT_THROW(Simulation2D(a, bad, Simulation2DOptions{}), std::invalid_argument);
  Simulation2DOptions bad_o;
  bad_o.chord = 0.0;
  EXPECT_THROW(Simulation2D(a, Motion2DOptions{}, bad_o), std::invalid_argument);
  EXPECT_THROW(Simulation2D::SolveSteady(a, 0.1, bad_o), std::invalid_argument);
}

// The condition-estimate guard (body_system.h: kMaxConditionEstimate) in 2-D: a contour that runs
// round the section twice (points built here; a file like it is refused when read, airfoil.h)
// puts each panel twice with the same normal, so two rows of the influence matrix are equal.
TEST(TwoDBody, AContourGivenTwiceIsRefusedByTheConditionEstimate) {
  const Airfoil once = Airfoil::Naca4("0012", 20);
  Airfoil twice = once;
  twice.points.insert(twice.points.end(), once.points.begin() + 1, once.points.end());
  try {
    Simulation2D sim(twice, Motion2DOptions{}, Simulation2DOptions{});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("simulation 2-D: the airfoil's influence matrix is too ill-conditioned to "
                      "solve: condition estimate ", 0),
              0u)
        << m;
    EXPECT_NE(m.find(" (L1, from its LU factors) over the bound 1e+12, beyond which a solve keeps "
                     "fewer than four digits of the doublets; look for panels that coincide"),
              std::string::npos)
        << m;
  }
  // The section once is far from the bound, and runs.
  EXPECT_NO_THROW(Simulation2D(once, Motion2DOptions{}, Simulation2DOptions{}));
}

TEST(TwoDBody, RejectsAClockwiseContourAndAWideTrailingEdgeGap) {
  Airfoil a = Airfoil::Naca4("0012", 20);
  Airfoil reversed = a;
  std::reverse(reversed.points.begin(), reversed.points.end());
  EXPECT_THROW(Body2D(reversed, 1.0), std::invalid_argument);
  Airfoil open = a;
  open.points.front().y() += 0.03;
  EXPECT_THROW(Body2D(open, 1.0), std::invalid_argument);
}

TEST(TwoDBody, NormalsPointIntoTheFluidAndPanelsScaleWithChord) {
  const Body2D body(Airfoil::Naca4("0012", 30), 2.0);
  ASSERT_EQ(body.size(), 60);
  EXPECT_GT(body.panels()[15].normal.y(), 0.9);  // upper surface, mid-chord
  EXPECT_LT(body.panels()[45].normal.y(), -0.9);  // lower surface
  EXPECT_NEAR(body.trailing_edge().x(), 2.0, 1e-12);
  // Sum of the doublet influences of a closed contour at an inner point is -1.
  const Eigen::MatrixXd a = body.DoubletInfluence();
  for (int i = 0; i < body.size(); ++i) EXPECT_NEAR(a.row(i).sum(), -1.0, 1e-12);
}

TEST(TwoDMotion, PitchIsNoseUpAboutThePivotAndFramesInvert) {
  Motion2DOptions m;
  m.speed = 3.0;
  m.alpha0 = 4 * kDeg;
  m.pitch_amplitude = 5 * kDeg;
  m.pitch_omega = 2.0;
  m.pivot_x = 0.4;
  m.heave_amplitude = 0.2;
  m.heave_omega = 1.5;
  const Motion2D motion(m, 2.0);
  const BodyState2D s0 = motion.At(0.0);
  EXPECT_NEAR(s0.attitude, 4 * kDeg, 1e-15);
  EXPECT_NEAR(s0.attitude_rate, 10 * kDeg, 1e-15);
  // Nose (LE, ahead of the pivot) moves up relative to the pivot when pitching nose-up.
  const Vec2 nose = s0.BodyToInertialDirection(s0.BodyPointVelocity(Vec2::Zero())) -
                    s0.pivot_velocity_inertial;
  EXPECT_GT(nose.y(), 0.0);
  // The pivot moves with (-V, dZ/dt); the body axes are rotated nose-up by the attitude.
  EXPECT_NEAR((s0.BodyToInertialDirection(s0.BodyPointVelocity(s0.pivot_body)) -
               Vec2(-3.0, 0.3))
                  .norm(),
              0.0, 1e-14);
  const Vec2 nose_direction = s0.BodyToInertialDirection(Vec2(-1.0, 0.0));
  EXPECT_NEAR(nose_direction.y(), std::sin(4 * kDeg), 1e-15);
  // The steady flight-path incidence alpha0 gives body velocity -V (cos a0, sin a0).
  Motion2DOptions steady;
  steady.speed = 3.0;
  steady.alpha0 = 4 * kDeg;
  const BodyState2D s = Motion2D(steady, 2.0).At(1.7);
  EXPECT_NEAR((s.BodyPointVelocity(Vec2(0.7, 0.1)) +
               3.0 * Vec2(std::cos(4 * kDeg), std::sin(4 * kDeg)))
                  .norm(),
              0.0, 1e-14);
  const BodyState2D s1 = motion.At(0.8);
  const Vec2 x(0.3, -0.05);
  EXPECT_NEAR((s1.InertialToBody(s1.BodyToInertial(x)) - x).norm(), 0.0, 1e-15);
  // Body point velocity is the time derivative of its inertial position.
  const double h = 1e-6;
  const Vec2 fd = (motion.At(0.8 + h).BodyToInertial(x) - motion.At(0.8 - h).BodyToInertial(x)) /
                  (2 * h);
  EXPECT_NEAR((fd - s1.BodyToInertialDirection(s1.BodyPointVelocity(x))).norm(), 0.0, 1e-7);
}

TEST(TwoDSimulation, DerivedStepGivesFortyStepsPerChordAndSixtyFourPerPeriod) {
  const Airfoil a = Airfoil::Naca4("0012", 20);
  Motion2DOptions m;
  m.speed = 2.0;
  Simulation2DOptions o;
  o.chord = 0.5;
  EXPECT_NEAR(Simulation2D(a, m, o).time_step(), 0.5 / 40 / 2.0, 1e-15);
  EXPECT_NEAR(Simulation2D(a, m, o).core_radius(), 0.5 / 40, 1e-15);
  m.pitch_amplitude = 0.01;
  m.pitch_omega = 20.0;
  EXPECT_NEAR(Simulation2D(a, m, o).time_step(), 2 * kPi / (64 * 20.0), 1e-15);
}

TEST(TwoDSimulation, SteadySolutionOfNaca0012AtFiveDegrees) {
  const Airfoil a = Airfoil::Naca4("0012", 100);
  const Step2DResult r = Simulation2D::SolveSteady(a, 5 * kDeg, Simulation2DOptions{});
  // Physics: thin-airfoil 2 pi sin(alpha) raised by thickness (about 1 + 0.77 t/c).
  EXPECT_NEAR(r.cl, 2 * kPi * std::sin(5 * kDeg) * (1 + 0.77 * 0.12), 0.02 * r.cl);
  // Pinned: this discretisation's value (100 panels per side, cosine).
  EXPECT_NEAR(r.cl, 0.60000, 2e-4);
  EXPECT_NEAR(r.cl, 2 * r.bound_circulation, 0.003 * r.cl);  // Kutta-Joukowski, V = c = 1
  EXPECT_LT(std::abs(r.cd), 1e-4);                           // d'Alembert
  EXPECT_LT(std::abs(r.cm), 0.01);                           // c/4 is near the aerodynamic centre
  EXPECT_NEAR(r.bound_circulation + r.wake_circulation, 0.0, 1e-15);
  EXPECT_LT(r.relative_residual, 1e-12);
}

TEST(TwoDSimulation, DirichletConditionHoldsBetweenCollocationPoints) {
  Motion2DOptions m;
  m.alpha0 = 6 * kDeg;
  m.impulsive_start = false;  // the steady solution is the state at t = 0
  Simulation2DOptions o;
  const Simulation2D sim(Airfoil::Naca4("0012", 60), m, o);
  for (double x : {0.05, 0.2, 0.4, 0.6, 0.8, 0.95}) {
    EXPECT_NEAR(sim.PerturbationPotential(Vec2(x, 0.0)), 0.0, 1e-4) << "x = " << x;
  }
}

TEST(TwoDSimulation, FieldVelocityIsTheGradientOfTheFieldPotential) {
  // After some steps of heave and pitch the field holds sources, doublets and a curved wake.
  // (A small core, as the potential knows no core.)
  Motion2DOptions m;
  m.alpha0 = 3 * kDeg;
  m.heave_amplitude = 0.1;
  m.heave_omega = 1.0;
  m.pitch_amplitude = 3 * kDeg;
  m.pitch_omega = 1.0;
  Simulation2DOptions o;
  o.time_step = 0.05;
  o.rollup = false;
  o.core_radius = 1e-4;
  Simulation2D sim(Airfoil::Naca4("0012", 40), m, o);
  for (int k = 0; k < 40; ++k) sim.Step();
  const double h = 1e-6;
  for (const Vec2& x : {Vec2(0.3, 0.25), Vec2(-0.4, -0.1), Vec2(0.7, -0.3), Vec2(1.5, 0.6)}) {
    const Vec2 fd((sim.PerturbationPotential(x + Vec2(h, 0)) - sim.PerturbationPotential(x - Vec2(h, 0))) / (2 * h),
                  (sim.PerturbationPotential(x + Vec2(0, h)) - sim.PerturbationPotential(x - Vec2(0, h))) / (2 * h));
    const Vec2 v = sim.PerturbationVelocity(x);
    EXPECT_NEAR((fd - v).norm(), 0.0, 1e-6 + 1e-5 * v.norm()) << x.transpose();
  }
}

TEST(TwoDSimulation, SteadyStartHoldsTheSteadySolution) {
  // Flying on steadily from a steady prehistory must reproduce the steady Kutta solution.
  const Airfoil a = Airfoil::Naca4("0012", 60);
  Simulation2DOptions o;
  o.time_step = 0.05;
  o.rollup = false;
  const Step2DResult steady = Simulation2D::SolveSteady(a, 5 * kDeg, o);
  Motion2DOptions m;
  m.alpha0 = 5 * kDeg;
  m.impulsive_start = false;
  Simulation2D sim(a, m, o);
  for (int k = 0; k < 60; ++k) {
    const Step2DResult r = sim.Step();
    ASSERT_NEAR(r.cl / steady.cl, 1.0, 1e-3) << "step " << r.step;
    ASSERT_NEAR(r.cm, steady.cm, 1e-4);
  }
}

TEST(TwoDSimulation, KelvinHoldsOnTheVelocityFieldWithRollupHeaveAndPitch) {
  Motion2DOptions m;
  m.speed = 2.0;
  m.alpha0 = 3 * kDeg;
  m.heave_amplitude = 0.1;
  m.heave_omega = 2.0;
  m.pitch_amplitude = 6 * kDeg;
  m.pitch_omega = 2.6;
  m.pivot_x = 0.3;
  Simulation2DOptions o;
  o.chord = 0.5;
  o.rollup = true;
  o.steps = 150;
  Simulation2D sim(Airfoil::Naca4("0012", 40), m, o);
  std::vector<Step2DResult> history;
  const Simulation2DSummary summary = sim.Run(&history);
  ASSERT_EQ(summary.termination, Simulation2DSummary::Termination::kCompleted)
      << summary.BriefReport();
  ASSERT_EQ(history.size(), 150u);
  // Kelvin on the velocity field: the circulation around the airfoil and the newest vortices is
  // minus the rest of the wake, and around everything zero (bound + wake circulation in the
  // history is zero by the shedding bookkeeping alone; this is the independent check).
  const CirculationCheck2D c = CheckCirculation2D(sim);
  EXPECT_GT(c.crossing, 10);
  EXPECT_GT(std::abs(c.bound), 0.01);  // the check is not vacuous
  // Measured 9e-6: the default core (V dt) limits it where the loop crosses the wake.
  EXPECT_TRUE(c.Passed(3e-5)) << "Kutta " << c.kutta_error << ", Kelvin " << c.kelvin_error
                              << ", closed " << c.closed_error;
  EXPECT_EQ(summary.wake_vortices, 150);
  EXPECT_EQ(static_cast<int>(sim.WakeVortices().size()), 150);
  EXPECT_LT(summary.max_relative_residual, 1e-12);
  EXPECT_FALSE(summary.BriefReport().empty());
}

TEST(TwoDSimulation, FrozenWakeStaysWhereShedAndRollupMovesIt) {
  const Airfoil a = Airfoil::Naca4("0012", 40);
  Motion2DOptions m;
  m.alpha0 = 4 * kDeg;
  Simulation2DOptions o;
  o.time_step = 0.05;
  o.rollup = false;
  Simulation2D frozen(a, m, o);
  frozen.Step();
  const Vec2 first = frozen.WakeVortices().front();
  // The starting vortex is shed where the TE was at t = 0.
  const Vec2 te0 = Motion2D(m, o.chord).At(0.0).BodyToInertial(frozen.body().trailing_edge());
  EXPECT_NEAR((first - te0).norm(), 0.0, 1e-12);
  Step2DResult rf;
  for (int k = 0; k < 80; ++k) rf = frozen.Step();
  EXPECT_EQ(frozen.WakeVortices().front(), first);

  o.rollup = true;
  Simulation2D rolling(a, m, o);
  Step2DResult rr;
  for (int k = 0; k < 81; ++k) rr = rolling.Step();
  EXPECT_GT((rolling.WakeVortices().front() - first).norm(), 1e-3);
  // At small incidence the rolled-up wake barely changes the lift.
  EXPECT_NEAR(rr.cl / rf.cl, 1.0, 0.01);
}

TEST(TwoDSimulation, HeavingAirfoilMakesThrustAndLiftOpposesHeaveVelocity) {
  // Sign checks of CD (along the flight path, positive opposing the motion) and CL (up).
  Motion2DOptions m;
  m.heave_amplitude = 0.05;
  m.heave_omega = 1.0;  // k = 0.5
  Simulation2DOptions o;
  o.rollup = false;
  o.time_step = 2 * kPi / 64;
  o.steps = 3 * 64;
  Simulation2D sim(Airfoil::Naca4("0006", 40), m, o);
  std::vector<Step2DResult> history;
  sim.Run(&history);
  double mean_cd = 0.0;
  for (int i = 128; i < 192; ++i) mean_cd += history[i].cd / 64;
  EXPECT_LT(mean_cd, -1e-3);  // Knoller-Betz: a plunging airfoil is propelled
  // Mid-upstroke (z = 0, rising, at t = 4 pi): the flow comes from above, the lift is down.
  EXPECT_LT(history[127].cl, -0.05);
}

TEST(TwoDHarmonicFit, RecoversAmplitudePhaseAndTrend) {
  std::vector<double> t, y;
  const double w = 1.3;
  for (int i = 0; i < 200; ++i) {
    t.push_back(0.05 * i);
    y.push_back(0.4 + 0.01 * (t.back() - 4.975) + 2.5 * std::sin(w * t.back() - 0.7));
  }
  const HarmonicFit f = FitHarmonic(t, y, w);
  EXPECT_NEAR(f.amplitude, 2.5, 1e-12);
  EXPECT_NEAR(f.phase, -0.7, 1e-12);
  EXPECT_NEAR(f.mean, 0.4, 1e-12);
  EXPECT_NEAR(f.trend, 0.01, 1e-12);
  EXPECT_THROW(FitHarmonic({1, 2}, {1, 2}, 1.0), std::invalid_argument);
}

TEST(TwoDSimulation, ContinuingFromACheckpointIsBitIdentical) {
  Motion2DOptions m;
  m.alpha0 = 2 * kDeg;
  m.pitch_amplitude = 4 * kDeg;
  m.pitch_omega = 1.5;
  m.heave_amplitude = 0.05;
  m.heave_omega = 1.0;
  Simulation2DOptions o;
  o.rollup = true;
  const Airfoil a = Airfoil::Naca4("0012", 40);
  Simulation2D whole(a, m, o);
  std::vector<Step2DResult> reference;
  for (int k = 0; k < 40; ++k) reference.push_back(whole.Step());
  Simulation2D first(a, m, o);
  for (int k = 0; k < 25; ++k) first.Step();
  Simulation2D second(a, m, o);
  second.Restore(first.Checkpoint());
  for (int k = 25; k < 40; ++k) {
    const Step2DResult r = second.Step();
    EXPECT_EQ(r.step, reference[k].step);
    EXPECT_EQ(r.cl, reference[k].cl) << "step " << r.step;
    EXPECT_EQ(r.cm, reference[k].cm) << "step " << r.step;
    EXPECT_EQ(r.cp, reference[k].cp) << "step " << r.step;
    EXPECT_EQ(r.wake_circulation, reference[k].wake_circulation) << "step " << r.step;
  }
  EXPECT_EQ(second.WakeVortices(), whole.WakeVortices());
  Simulation2DOptions other = o;
  other.time_step = 2 * whole.time_step();
  Simulation2D coarser(a, m, other);
  EXPECT_THROW(coarser.Restore(first.Checkpoint()), std::invalid_argument);
}

}  // namespace
}  // namespace upanel::two_d
