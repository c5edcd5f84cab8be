// Eq. (2)-(9): wire stiffness, checked against the printed compliance and beam theory.
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "fact/analysis.h"
#include "support/fact_matchers.h"
#include "support/paper_mechanisms.h"

using namespace fact;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
Mat6 swapRows(const Mat6& K) {
  Mat6 D;
  D << K.bottomRows<3>(), K.topRows<3>();
  return D;
}
}  // namespace

TEST_CASE("wireStiffness: equals N Delta S^-1 N^-1 with S of Eq. (5) inverted numerically", "[stiffness]") {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const Vec3 from = testing::randomVec(rng, 0.05), to = from + testing::randomUnit(rng) * 0.04;
    const BeamSection s = BeamSection::roundRod(1e-3, 68e9, 25e9);
    const Mat3 n = frameAroundAxis((to - from).normalized());
    const Mat6 N = wireFrameMatrix(to, n);
    Mat6 Delta = Mat6::Zero();
    Delta.topRightCorner<3, 3>().setIdentity();
    Delta.bottomLeftCorner<3, 3>().setIdentity();
    const Mat6 expected = N * Delta * wireCompliance((to - from).norm(), s).inverse() * N.inverse();  // Eq. (2), S inverted
    const Mat6 K = wireStiffness(from, to, s).matrix();
    CHECK((K - expected).cwiseAbs().maxCoeff() <= 1e-9 * expected.cwiseAbs().maxCoeff());
  }
}

TEST_CASE("wireStiffness: [Delta] K is symmetric positive definite", "[stiffness]") {
  const Mat6 DK = swapRows(wireStiffness(Vec3(0, 0, 0), Vec3(0.01, 0.02, 0.05), BeamSection::roundRod(1e-3, 68e9, 25e9)).matrix());
  CHECK((DK - DK.transpose()).cwiseAbs().maxCoeff() <= 1e-9 * DK.cwiseAbs().maxCoeff());
  Eigen::SelfAdjointEigenSolver<Mat6> eig(DK);
  CHECK(eig.eigenvalues().minCoeff() > 0.0);
}

TEST_CASE("wireStiffness: a single wire deflects as a cantilever (beam-theory limits)", "[stiffness]") {
  // A wire clamped at the origin along z; its stage end carries the load.
  const double l = 0.05, d = 1e-3, E = 68e9, G = 25e9;
  const BeamSection s = BeamSection::roundRod(d, E, G);
  const double I = M_PI * std::pow(d, 4) / 64, J = 2 * I, A = M_PI * d * d / 4;
  const Vec3 tip(0, 0, l);
  const Stiffness K = wireStiffness(Vec3::Zero(), tip, s);

  const Twist lateral = *K.solve(Wrench::forceAlongLine(tip, Vec3(1, 0, 0)));
  CHECK_THAT(lateral.displacementAt(tip).x(), WithinRel(l * l * l / (3 * E * I), 1e-9));  // F l^3 / 3EI
  CHECK_THAT(lateral.angular().y(), WithinRel(l * l / (2 * E * I), 1e-9));                // F l^2 / 2EI

  const Twist axial = *K.solve(Wrench::forceAlongLine(tip, Vec3(0, 0, 1)));
  CHECK_THAT(axial.displacementAt(tip).z(), WithinRel(l / (E * A), 1e-9));

  const Twist twist = *K.solve(Wrench::pureMoment(Vec3(0, 0, 1)));
  CHECK_THAT(twist.angular().z(), WithinRel(l / (G * J), 1e-9));

  const Twist bend = *K.solve(Wrench::pureMoment(Vec3(1, 0, 0)));
  CHECK_THAT(bend.angular().x(), WithinRel(l / (E * I), 1e-9));
  CHECK_THAT(bend.displacementAt(tip).y(), WithinRel(-l * l / (2 * E * I), 1e-9));
}

TEST_CASE("wireStiffness: Table 1's bending stiffness implies a TCA diameter near 0.55 in", "[stiffness][paper]") {
  // Table 1 measured 0.0049 and 0.0047 N m/rad in bending. A solid silicone cylinder
  // (E = 316 kPa) of length 4.75 in has EI/l of that size for d ~ 0.55 in; the reference
  // notes say the same. Check our K's pure-moment compliance reproduces it within 5%.
  const double l = 4.75 * testing::kInch;
  const BeamSection s = BeamSection::roundRod(0.55 * testing::kInch, 316e3, 117.55e3);
  const Stiffness K = wireStiffness(Vec3::Zero(), Vec3(0, 0, l), s);
  const double angular = 1.0 / K.solve(Wrench::pureMoment(Vec3(1, 0, 0)))->angular().x();
  CHECK_THAT(angular, WithinRel(0.0048, 0.05));
}

TEST_CASE("systemStiffness: Eq. (9) sums the constraints, and zero-length legs are rejected", "[stiffness]") {
  const Mechanism m = testing::threeWires();
  std::vector<Stiffness> each;
  const Stiffness K = systemStiffness(m, &each);
  REQUIRE(each.size() == 3);
  CHECK(((each[0] + each[1] + each[2]).matrix() - K.matrix()).cwiseAbs().maxCoeff() == 0.0);

  Mechanism bad = m;
  bad.constraints[1].stageEnd = bad.constraints[1].groundEnd;
  try {
    systemStiffness(bad);
    FAIL("a zero-length leg was accepted");
  } catch (const MechanismError& e) {
    CHECK(e.constraint() == 1);
    CHECK_THAT(std::string(e.what()), Catch::Matchers::Contains("wire2") && Catch::Matchers::Contains("zero length"));
  }
}

TEST_CASE("Stiffness::solve: a singular stiffness gives no twist instead of NaN", "[stiffness]") {
  CHECK_FALSE(Stiffness().solve(Wrench(Vec3(1, 0, 0), Vec3::Zero())));
}

TEST_CASE("conditionNumber: independent of the length unit, and infinite for a free stage", "[stiffness]") {
  const fact::Mechanism mm = testing::threeWires(25.0, 50.0, 1.0), m = testing::threeWires(0.025, 0.05, 1e-3);
  // The same wires in mm (with moduli rescaled to N/mm^2) and in m.
  fact::Mechanism mmScaled = mm;
  for (auto& c : mmScaled.constraints) c.section = fact::BeamSection::roundRod(1.0, 68e9 * 1e-6, 25e9 * 1e-6);
  const double a = fact::conditionNumber(fact::systemStiffness(m), m.lengthScale());
  const double b = fact::conditionNumber(fact::systemStiffness(mmScaled), mmScaled.lengthScale());
  CHECK(a == Approx(b).epsilon(1e-9));
  CHECK(a > 1e3);  // axial over bending stiffness, about (l / d)^2 here
  CHECK(a < fact::kIllConditioned);
  // One wire alone leaves the stage free to move in five ways: infinitely ill-conditioned.
  fact::Mechanism one = m;
  one.constraints.resize(1);
  one.constraints[0].section.EI1 = one.constraints[0].section.EI2 = one.constraints[0].section.GJ = 1e-300;
  CHECK(fact::conditionNumber(fact::systemStiffness(one), one.lengthScale()) > 1e100);
}
