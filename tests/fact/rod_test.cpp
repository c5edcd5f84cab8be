// The rod model against exact solutions: the elastica (Bisshopp and Drucker 1945), a
// circular arc under an end moment, pure stretching; and its own Jacobian against finite
// differences.

#include <catch2/catch.hpp>
#include <cmath>

#include "fact/large_deflection.h"
#include "fact/rod.h"

using fact::Mat3;
using fact::Vec3;

namespace {

// A rod of length L along +x clamped at the origin, with a stage at its tip that carries
// only what is applied to it: a cantilever whose free end is the "stage".
struct Cantilever {
  double L = 0.3, EI = 2.0;
  fact::RobotRods robot(int segments, double EA) const {
    fact::RobotRods r;
    fact::BeamSection s{EI, EI, EI / 1.3, EA};
    r.rods.push_back(fact::Rod::between(Vec3::Zero(), Vec3(L, 0, 0), s, segments));
    r.lengthScale = L;
    r.forceScale = EI / (L * L);
    return r;
  }
};

// Bisshopp and Drucker's exact solution for an inextensible cantilever with a transverse
// end load, alpha = P L^2 / EI, through Legendre's elliptic integrals: the tip slope theta0
// solves sqrt(alpha) = K(k) - F(phi1, k) with k^2 = (1 + sin theta0) / 2 and
// sin phi1 = 1 / (k sqrt 2); then delta / L = 1 - 2 (E(k) - E(phi1, k)) / sqrt(alpha) and
// x / L = sqrt(2 sin theta0 / alpha).
struct Elastica {
  double theta0, deflection, reach;
};
Elastica elastica(double alpha) {
  const auto gap = [&](double theta0) {
    const double k = std::sqrt((1.0 + std::sin(theta0)) / 2.0);
    const double phi1 = std::asin(1.0 / (k * std::sqrt(2.0)));
    return std::comp_ellint_1(k) - std::ellint_1(k, phi1) - std::sqrt(alpha);
  };
  double lo = 1e-9, hi = M_PI / 2 - 1e-12;
  for (int i = 0; i < 200; ++i) (gap(0.5 * (lo + hi)) < 0 ? lo : hi) = 0.5 * (lo + hi);
  const double theta0 = 0.5 * (lo + hi);
  const double k = std::sqrt((1.0 + std::sin(theta0)) / 2.0);
  const double phi1 = std::asin(1.0 / (k * std::sqrt(2.0)));
  const double delta = 1.0 - 2.0 * (std::comp_ellint_2(k) - std::ellint_2(k, phi1)) / std::sqrt(alpha);
  return {theta0, delta, std::sqrt(2.0 * std::sin(theta0) / alpha)};
}

}  // namespace

TEST_CASE("The exact elliptic-integral elastica reproduces Bisshopp and Drucker's table") {
  // Their Table 1 (tip deflection / L): 0.3017 at alpha = 1, 0.4935 at 2, 0.7138 at 5, 0.8106 at 10.
  CHECK(elastica(1).deflection == Approx(0.3017).margin(5e-5));
  CHECK(elastica(2).deflection == Approx(0.4935).margin(5e-5));
  CHECK(elastica(5).deflection == Approx(0.7138).margin(5e-5));
  CHECK(elastica(10).deflection == Approx(0.8106).margin(5e-5));
}

TEST_CASE("A cantilever under a large end load bends into the elastica (0.1 %)") {
  const Cantilever c;
  for (double alpha : {1.0, 2.0, 5.0, 10.0}) {
    CAPTURE(alpha);
    // EA / (EI / L^2) = 1e9: inextensible to within far less than the tolerance.
    fact::LargeDeflectionSolver solver(c.robot(64, 1e9 * c.EI / (c.L * c.L)));
    fact::RobotLoading load = fact::RobotLoading::none(1);
    load.deadForce = Vec3(0, 0, -alpha * c.EI / (c.L * c.L));
    load.deadPoint = Vec3(c.L, 0, 0);
    const fact::RobotSolveReport rep = solver.solve(load);
    REQUIRE(rep.converged);
    const Vec3 tip = solver.equilibrium().stage.applyToPoint(Vec3(c.L, 0, 0));
    const Elastica e = elastica(alpha);
    CHECK(-tip.z() / c.L == Approx(e.deflection).epsilon(1e-3));
    CHECK(tip.x() / c.L == Approx(e.reach).epsilon(1e-3));
    const double slope = std::atan2(-solver.equilibrium().legs[0].nodes.back().frame.col(2).z(), solver.equilibrium().legs[0].nodes.back().frame.col(2).x());
    CHECK(slope == Approx(e.theta0).epsilon(1e-3));
  }
}

TEST_CASE("An end moment bends a rod into a circular arc (1e-6 relative)") {
  const Cantilever c;
  fact::LargeDeflectionSolver solver(c.robot(48, 1e6));
  const double M = 1.5 * c.EI / c.L;  // bends the rod through 1.5 rad
  fact::RobotLoading load = fact::RobotLoading::none(1);
  load.follower = fact::Wrench(Vec3::Zero(), Vec3(0, -M, 0));  // about -y: the tip curls up towards +z
  REQUIRE(solver.solve(load).converged);
  const double radius = c.EI / M, angle = c.L / radius;
  const Vec3 tip = solver.equilibrium().stage.applyToPoint(Vec3(c.L, 0, 0));
  CHECK(tip.x() == Approx(radius * std::sin(angle)).epsilon(1e-6));
  CHECK(tip.z() == Approx(radius * (1 - std::cos(angle))).epsilon(1e-6));
  CHECK(std::abs(tip.y()) < 1e-12);
  CHECK(fact::rotationLog(solver.equilibrium().stage.rotation()).y() == Approx(-angle).epsilon(1e-6));
  // Every node lies on the circle.
  for (const fact::RodNode& n : solver.equilibrium().legs[0].nodes)
    CHECK((n.position - Vec3(0, 0, radius)).norm() == Approx(radius).epsilon(1e-6));
}

TEST_CASE("Pure axial load stretches a rod by l F / EA") {
  const Cantilever c;
  const double EA = 50.0, F = 3.0;
  fact::LargeDeflectionSolver solver(c.robot(8, EA));
  fact::RobotLoading load = fact::RobotLoading::none(1);
  load.deadForce = Vec3(F, 0, 0);
  load.deadPoint = Vec3(c.L, 0, 0);
  REQUIRE(solver.solve(load).converged);
  CHECK(solver.equilibrium().stage.translation().x() == Approx(c.L * F / EA).epsilon(1e-12));
  CHECK(solver.equilibrium().stage.translation().tail<2>().norm() < 1e-14);
  // The ground holds the rod back with -F.
  CHECK(solver.equilibrium().legs[0].groundReaction->force().x() == Approx(-F).epsilon(1e-12));
}

TEST_CASE("The rod's shooting Jacobian agrees with finite differences") {
  fact::Rod rod = fact::Rod::between(Vec3(0.01, -0.02, 0), Vec3(0.03, 0.01, 0.1), fact::BeamSection{2e-3, 3e-3, 1e-3, 40.0}, 12);
  fact::RodActuation a;
  a.addChamber(Vec3(0.003, 0.001, 0), 0.4);
  const Vec3 n0(0.05, -0.02, 0.3), m0(0.004, 0.002, -0.001);
  const fact::RodTipJacobian J = fact::integrateRodWithJacobian(rod, a, n0, m0);
  const fact::RodNode base = fact::integrateRod(rod, a, n0, m0);
  CHECK((J.tip.position - base.position).norm() < 1e-15);
  for (int c = 0; c < 6; ++c) {
    const double h = c < 3 ? 1e-6 : 1e-7;
    Vec3 dn = Vec3::Zero(), dm = Vec3::Zero();
    (c < 3 ? dn : dm)[c % 3] = h;
    const fact::RodNode p = fact::integrateRod(rod, a, n0 + dn, m0 + dm), q = fact::integrateRod(rod, a, n0 - dn, m0 - dm);
    Eigen::Matrix<double, 12, 1> fd;
    const Mat3 dR = (p.frame - q.frame) / (2 * h), W = dR * base.frame.transpose();
    fd << (p.position - q.position) / (2 * h), 0.5 * Vec3(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)),
        (p.force - q.force) / (2 * h), (p.moment - q.moment) / (2 * h);
    CAPTURE(c);
    CHECK((fd - J.d.col(c)).norm() <= 1e-8 * J.d.col(c).norm());  // central differences: O(h^2) and round-off only
  }
}

TEST_CASE("A pressurised chamber lengthens a free rod and curls it away from the chamber") {
  // Free rod (no stage loads): the elastic walls carry the chamber force as tension
  // F / EA and as a moment r F, so the rod is an arc of curvature r F / EI.
  const double l = 0.12, EI = 5e-4, EA = 45.0, r = 0.003, F = 0.2;
  fact::Rod rod = fact::Rod::between(Vec3::Zero(), Vec3(0, 0, l), fact::BeamSection{EI, EI, EI / 1.35, EA}, 32);
  fact::RodActuation a;
  a.addChamber(r * Vec3::UnitX(), F);  // at +d1
  std::vector<fact::RodNode> nodes;
  const fact::RodNode tip = fact::integrateRod(rod, a, Vec3::Zero(), Vec3::Zero(), &nodes);
  // Curvature per unit length at rest is r F / EI; each unit of it is stretched to 1 + F / EA.
  const double angle = l * r * F / EI, radius = (1 + F / EA) * l / angle;
  const Vec3 d1 = rod.frame.col(0), d3 = rod.frame.col(2);
  // Curls towards -d1, away from the chamber.
  CHECK(tip.position.dot(d3) == Approx(radius * std::sin(angle)).epsilon(1e-8));
  CHECK(tip.position.dot(d1) == Approx(-radius * (1 - std::cos(angle))).epsilon(1e-8));
  CHECK(std::abs(tip.position.dot(rod.frame.col(1))) < 1e-15);
}
