// The influence evaluator seam: velocities are the gradient of the potentials it sums (so signs
// and batches agree), and the direct sums do not depend on the thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <stdexcept>

#include "solver/influence/influence_evaluator.h"

namespace upanel {
namespace {

// A small sheet of skewed, planar panels (2 x 3) in a tilted plane, with varied strengths.
// (Planar: the kernels project a warped panel onto its mean plane for the edge terms but not for
// the solid angle, so there the source velocity is the potential's gradient only approximately.)
std::vector<Panel> Sheet() {
  std::vector<Panel> out;
  auto node = [](int i, int j) {
    const double u = 0.4 * i + 0.02 * j * j, w = 0.3 * j + 0.05 * i;
    return Vec3(u, w, 0.2 * u - 0.1 * w);
  };
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 3; ++j)
      out.push_back(Panel::FromCorners({node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)}));
  return out;
}

const std::vector<double> kStrengths = {0.7, -0.2, 1.1, 0.4, -0.9, 0.3};

std::vector<Vec3> Targets() {
  return {Vec3(0.3, 0.4, 0.5), Vec3(-0.4, 1.2, -0.3), Vec3(1.5, 0.1, 0.2), Vec3(0.9, -0.6, 0.8)};
}

// The doublet sheet as vortex rings: each panel's ring carries -mu along its corner order.
std::vector<VortexSegment> Rings(const std::vector<Panel>& panels, const std::vector<double>& mu) {
  std::vector<VortexSegment> out;
  for (size_t p = 0; p < panels.size(); ++p)
    for (int k = 0; k < 4; ++k)
      out.push_back({panels[p].corners[k], panels[p].corners[(k + 1) % 4], -mu[p]});
  return out;
}

Vec3 GradientOfPotential(const InfluenceEvaluator& e, const PotentialSources& s, const Vec3& x) {
  const double h = 1e-5;
  std::vector<Vec3> pts;
  for (int d = 0; d < 3; ++d) {
    pts.push_back(x + h * Vec3::Unit(d));
    pts.push_back(x - h * Vec3::Unit(d));
  }
  const std::vector<double> phi = e.Potential(s, pts);
  return Vec3(phi[0] - phi[1], phi[2] - phi[3], phi[4] - phi[5]) / (2 * h);
}

TEST(DirectEvaluator, SourceVelocityIsTheGradientOfTheSourcePotential) {
  const auto e = InfluenceEvaluator::Create({InfluenceOptions::Method::kDirect, 1e9});
  const std::vector<Panel> panels = Sheet();
  PotentialSources pot;
  pot.source_panels = {panels, kStrengths};
  VelocitySources vel;
  vel.source_panels = {panels, kStrengths};
  const std::vector<Vec3> x = Targets();
  const std::vector<Vec3> v = e->Velocity(vel, x);
  for (size_t i = 0; i < x.size(); ++i) {
    const Vec3 g = GradientOfPotential(*e, pot, x[i]);
    EXPECT_LT((v[i] - g).norm(), 1e-8 * g.norm() + 1e-10) << "target " << i;
  }
}

TEST(DirectEvaluator, VortexRingVelocityIsTheGradientOfTheDoubletPotential) {
  const auto e = InfluenceEvaluator::Create({InfluenceOptions::Method::kDirect, 1e9});
  const std::vector<Panel> panels = Sheet();
  PotentialSources pot;
  pot.doublet_panels = {panels, kStrengths};
  const std::vector<VortexSegment> rings = Rings(panels, kStrengths);
  VelocitySources vel;
  vel.uniform = Vec3(1.0, -2.0, 0.5);
  vel.vortices = {rings, 0.0};
  const std::vector<Vec3> x = Targets();
  const std::vector<Vec3> v = e->Velocity(vel, x);
  for (size_t i = 0; i < x.size(); ++i) {
    const Vec3 g = GradientOfPotential(*e, pot, x[i]) + vel.uniform;
    EXPECT_LT((v[i] - g).norm(), 1e-7 * g.norm()) << "target " << i;
  }
}

TEST(DirectEvaluator, SumsDoNotDependOnTheThreadCount) {
  const auto e = InfluenceEvaluator::Create({});
  const std::vector<Panel> panels = Sheet();
  const std::vector<VortexSegment> rings = Rings(panels, kStrengths);
  VelocitySources vel;
  vel.source_panels = {panels, kStrengths};
  vel.source_core_radius = 0.01;
  vel.vortices = {rings, 0.02};
  PotentialSources pot;
  pot.doublet_panels = {panels, kStrengths};
  pot.source_panels = {panels, kStrengths};
  std::vector<Vec3> x;
  for (int i = 0; i < 200; ++i) x.push_back(Vec3(0.01 * i - 0.5, 0.013 * i, 0.2 - 0.002 * i));
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const std::vector<Vec3> v1 = e->Velocity(vel, x);
  const std::vector<double> p1 = e->Potential(pot, x);
  omp_set_num_threads(4);
  const std::vector<Vec3> v4 = e->Velocity(vel, x);
  const std::vector<double> p4 = e->Potential(pot, x);
  omp_set_num_threads(threads);
  for (size_t i = 0; i < x.size(); ++i) {
    EXPECT_EQ(v1[i], v4[i]) << i;
    EXPECT_EQ(p1[i], p4[i]) << i;
  }
}

TEST(InfluenceEvaluator, CreateRejectsAFarFieldFactorBelowOne) {
  EXPECT_THROW(InfluenceEvaluator::Create({InfluenceOptions::Method::kDirect, 0.5}),
               std::invalid_argument);
}

}  // namespace
}  // namespace upanel
