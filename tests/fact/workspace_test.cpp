// The workspace's model-free parts (samples, paths through them, the zonotope) and the
// actuated robot's warm steps: the Kronecker sequence against the golden ratio and the
// plastic number, the Hilbert order's adjacency, the rod's and the robot's sensitivity to
// actuation against finite differences, and warm steps against solves from rest.

#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>
#include <random>
#include <set>

#include "fact/large_deflection.h"
#include "fact/rod.h"
#include "fact/tca.h"
#include "fact/workspace.h"
#include "support/paper_mechanisms.h"

using namespace fact;
using testing::kInch;

TEST_CASE("The Kronecker sequence steps by the powers of 1/phi_d: the golden ratio in 1-D, the plastic number in 2-D") {
  const double golden = (1.0 + std::sqrt(5.0)) / 2.0;
  for (std::uint64_t n : {1u, 2u, 17u, 1000u}) {
    const double v = 0.5 + static_cast<double>(n) / golden;
    CHECK(kroneckerPoint(n, 1)[0] == Approx(v - std::floor(v)).margin(1e-12));
  }
  // The plastic number: the real root of x^3 = x + 1.
  const double plastic = std::cbrt((9.0 + std::sqrt(69.0)) / 18.0) + std::cbrt((9.0 - std::sqrt(69.0)) / 18.0);
  const Eigen::VectorXd p = kroneckerPoint(3, 2);
  const double a = 0.5 + 3.0 / plastic, b = 0.5 + 3.0 / (plastic * plastic);
  CHECK(p[0] == Approx(a - std::floor(a)).margin(1e-12));
  CHECK(p[1] == Approx(b - std::floor(b)).margin(1e-12));
  // Every point lies in the unit box, in 9 and 18 dimensions alike.
  for (int d : {9, 18})
    for (std::uint64_t n = 0; n < 2000; ++n) {
      const Eigen::VectorXd x = kroneckerPoint(n, d);
      REQUIRE(x.minCoeff() >= 0.0);
      REQUIRE(x.maxCoeff() < 1.0);
    }
}

TEST_CASE("The Hilbert order visits a grid's cells so that each is next to the one before it") {
  for (int d : {2, 3}) {
    const int n = d == 2 ? 16 : 8;
    const int count = static_cast<int>(std::pow(n, d));
    Eigen::MatrixXd pts(d, count);
    std::vector<Eigen::VectorXi> cell(static_cast<std::size_t>(count));
    // Shuffled, so that the order found is the curve's and not the input's.
    std::vector<int> perm(static_cast<std::size_t>(count));
    std::iota(perm.begin(), perm.end(), 0);
    std::shuffle(perm.begin(), perm.end(), std::mt19937(7));
    for (int j = 0; j < count; ++j) {
      int rest = perm[static_cast<std::size_t>(j)];
      Eigen::VectorXi c(d);
      for (int k = 0; k < d; ++k) {
        c[k] = rest % n;
        rest /= n;
        pts(k, j) = (c[k] + 0.5) / n;
      }
      cell[static_cast<std::size_t>(j)] = c;
    }
    const std::vector<std::size_t> order = hilbertOrder(pts);
    REQUIRE(std::set<std::size_t>(order.begin(), order.end()).size() == static_cast<std::size_t>(count));
    for (std::size_t k = 1; k < order.size(); ++k) {
      const Eigen::VectorXi step = cell[order[k]] - cell[order[k - 1]];
      INFO("d = " << d << ", step " << k);
      REQUIRE(step.cwiseAbs().sum() == 1);
    }
  }
}

TEST_CASE("The serpentine order of a grid steps one level of one axis at a time, and visits every point once") {
  for (const std::pair<int, int>& grid : {std::pair{3, 4}, std::pair{2, 9}, std::pair{5, 2}}) {
    const int n = grid.first, d = grid.second;  // levels, axes (named, not bound: the lambda below takes them)
    const std::vector<std::size_t> order = serpentineOrder(n, d);
    const auto total = static_cast<std::size_t>(std::pow(n, d));
    REQUIRE(order.size() == total);
    REQUIRE(std::set<std::size_t>(order.begin(), order.end()).size() == total);
    const auto digits = [&](std::size_t i) {
      std::vector<int> out;
      for (int k = 0; k < d; ++k, i /= static_cast<std::size_t>(n)) out.push_back(static_cast<int>(i % static_cast<std::size_t>(n)));
      return out;
    };
    for (std::size_t k = 1; k < total; ++k) {
      const auto a = digits(order[k - 1]), b = digits(order[k]);
      int changed = 0;
      for (int j = 0; j < d; ++j) changed += std::abs(a[static_cast<std::size_t>(j)] - b[static_cast<std::size_t>(j)]);
      REQUIRE(changed == 1);
    }
  }
}

TEST_CASE("A zonotope's volume: a box's is its product, and a cube swept along its diagonal adds the hexagon it casts times the sweep") {
  Eigen::Matrix3Xd box(3, 3);
  box << 2, 0, 0, 0, 3, 0, 0, 0, 0.5;
  CHECK(zonotopeVolume(box) == Approx(3.0).epsilon(1e-15));
  // The unit cube plus the segment w = (1, 1, 1): 1 + |w| * (the cube's shadow along w, a
  // regular hexagon of area sqrt(3)) = 1 + sqrt(3) * sqrt(3) = 4.
  Eigen::Matrix3Xd g(3, 4);
  g << 1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1;
  CHECK(zonotopeVolume(g) == Approx(4.0).epsilon(1e-15));
  // Coplanar generators span no volume.
  Eigen::Matrix3Xd flat(3, 4);
  flat << 1, 0, 1, 2, 0, 1, 1, -1, 0, 0, 0, 0;
  CHECK(zonotopeVolume(flat) == 0.0);
}

TEST_CASE("A rod's tip moves with its actuation as finite differences of its integration say", "[property]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Vec3 base(0.01 * u(rng), 0.01 * u(rng), 0.0), tip = base + Vec3(0.03 * u(rng), 0.03 * u(rng), 0.1 + 0.02 * u(rng));
    const BeamSection s{2e-4 * (1.5 + u(rng)), 2e-4 * (1.5 + u(rng)), 1.5e-4, 30.0 * (1.5 + u(rng))};
    const Rod rod = Rod::between(base, tip, s, 16);
    RodActuation a;
    a.axialForce = 0.3 * u(rng);
    a.moment = Vec3(0.01 * u(rng), 0.01 * u(rng), 0.002 * u(rng));
    const Vec3 n0(0.2 * u(rng), 0.2 * u(rng), 0.5 * u(rng)), m0(0.01 * u(rng), 0.01 * u(rng), 0.002 * u(rng));
    const RodTipSensitivity t = integrateRodWithSensitivity(rod, a, n0, m0);
    const RodNode plain = integrateRod(rod, a, n0, m0);
    CHECK((t.tip.position - plain.position).norm() == 0.0);
    for (int c = 0; c < 4; ++c) {
      const double h = c == 0 ? 1e-5 : 1e-7;
      RodActuation ap = a, am = a;
      if (c == 0) {
        ap.axialForce += h;
        am.axialForce -= h;
      } else {
        ap.moment[c - 1] += h;
        am.moment[c - 1] -= h;
      }
      const RodNode p = integrateRod(rod, ap, n0, m0), m = integrateRod(rod, am, n0, m0);
      const Vec3 dp = (p.position - m.position) / (2 * h);
      // The frame's derivative as the rotation it is to first order (vee of dR R^T), as the
      // sensitivity states it: exact for the RK4 map, whose frames are orthogonal to 1e-4 here.
      const Mat3 W = (p.frame - m.frame) / (2 * h) * t.tip.frame.transpose();
      const Vec3 dphi = 0.5 * Vec3(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1));
      const Vec3 dn = (p.force - m.force) / (2 * h), dm = (p.moment - m.moment) / (2 * h);
      INFO("trial " << trial << ", column " << c);
      CHECK((t.dActuation.block<3, 1>(0, c) - dp).norm() <= 1e-6 * (dp.norm() + 1e-3));
      CHECK((t.dActuation.block<3, 1>(3, c) - dphi).norm() <= 1e-6 * (dphi.norm() + 1e-2));
      CHECK((t.dActuation.block<3, 1>(6, c) - dn).norm() <= 1e-9);
      CHECK((t.dActuation.block<3, 1>(9, c) - dm).norm() <= 1e-6 * (dm.norm() + 1e-3));
    }
  }
}

namespace {

// Fig. 10 with chamber loads on its three TCAs (the scene's chamber offset, 0.13 in) and
// the actuation basis of its nine chambers (a newton each).
struct ActuatedFig10 {
  Mechanism m = testing::fig10Robot();
  RobotRods rods;
  ActuationBasis basis;
  ActuatedFig10() {
    ChamberGeometry g;
    g.radialOffset = 0.13 * kInch;
    for (Constraint& c : m.constraints) c.loads = chamberLoads(c, g);
    rods = robotRods(m);
    basis.base = RobotLoading::none(3);
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t k = 0; k < 3; ++k) {
        RobotLoading l = RobotLoading::none(3);
        addLoad(l, m, rods, i, k, 1.0);
        basis.directions.push_back(l);
      }
  }
  // The equilibrium at alpha solved from rest by load continuation.
  RobotEquilibrium cold(const Eigen::VectorXd& alpha) const {
    LargeDeflectionSolver s(rods);
    REQUIRE(s.solve(basis.at(alpha)).converged);
    return s.equilibrium();
  }
};

}  // namespace

TEST_CASE("Warm steps through Fig. 10's chamber forces land where solves from rest do, and the pose moves as their sensitivity says", "[property]") {
  const ActuatedFig10 f;
  ActuatedRobot robot(LargeDeflectionSolver(f.rods), f.basis);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 2.5);  // N per chamber: up to ~0.6 rad of tilt
  Eigen::VectorXd alpha = Eigen::VectorXd::Zero(9);
  int warm = 0;
  for (int k = 0; k < 12; ++k) {
    // A random walk: each step changes every chamber force a little.
    for (Eigen::Index j = 0; j < 9; ++j) alpha[j] = std::clamp(alpha[j] + 0.4 * (u(rng) - 1.25), 0.0, 2.5);
    const ActuatedEquilibrium e = robot.solve(alpha);
    REQUIRE(e.report.converged);
    warm += e.warm;
    const RobotEquilibrium c = f.cold(alpha);
    INFO("step " << k);
    CHECK((robot.stage().translation() - c.stage.translation()).norm() <= 1e-9 * f.rods.lengthScale);
    CHECK(rotationLog(robot.stage().rotation() * c.stage.rotation().transpose()).norm() <= 1e-9);
    // The sensitivity against central differences of solves from rest, in a random direction.
    Eigen::VectorXd dir(9);
    for (Eigen::Index j = 0; j < 9; ++j) dir[j] = u(rng) - 1.25;
    const double h = 1e-4;
    const RobotEquilibrium p = f.cold(alpha + h * dir), m = f.cold(alpha - h * dir);
    Vec6 fd;
    fd << rotationLog(p.stage.rotation() * m.stage.rotation().transpose()) / (2 * h), (p.stage.translation() - m.stage.translation()) / (2 * h);
    const Vec6 predicted = e.poseSensitivity * dir;
    CHECK((predicted - fd).norm() <= 1e-5 * fd.norm());
  }
  CHECK(warm >= 6);  // most of a short walk is taken in single steps
}
