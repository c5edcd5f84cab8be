// Active constraints, Eq. (10)-(16): twists of active loads, the AFS, and load solving.
#include <Eigen/LU>

#include "fact/analysis.h"
#include "fact/screw.h"
#include "support/fact_matchers.h"
#include "support/paper_mechanisms.h"

using namespace fact;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using testing::VecNear;

TEST_CASE("activeFreedomSpace: Eq. (13) agrees with an independent solve of K T = W", "[actuation]") {
  const Mechanism m = testing::stewartPlatform();
  const Analysis a = analyze(m);
  REQUIRE(a.afs.loads.size() == 6);
  for (const LoadTwist& lt : a.afs.loads) {
    // Second method: full-pivot LU on the raw (unscaled) matrix, then check equilibrium.
    const Mat6 Kother = (a.stiffness - a.constraintStiffness[lt.constraint]).matrix();
    const Vec6 T = Kother.fullPivLu().solve(lt.wrench.vector());
    CHECK((T - lt.twist.vector()).cwiseAbs().maxCoeff() <= 1e-9 * T.cwiseAbs().maxCoeff());
    CHECK_THAT(Stiffness(Kother) * lt.twist, testing::WrenchNear(lt.wrench, 1e-9));  // equilibrium with the load
  }
}

TEST_CASE("Fig. 3/4: actuating wire (1) rotates the stage about a line half way down wires (2) and (3)", "[actuation][paper]") {
  const double R = 0.025, l = 0.05, d = 1e-3;
  const Analysis a = analyze(testing::threeWires(R, l, d));
  CHECK(a.dof() == 3);
  CHECK(a.pfsType.name == "3DOF Type 2");
  const ScrewParameters s = decompose(a.afs.loads[0].twist, a.lengthScale);
  REQUIRE(s.isScrew());
  CHECK_THAT(s.pitch, WithinAbs(0.0, 1e-12));  // a pure rotation
  // The axis is parallel to the line joining wires (2) and (3), at half their length...
  CHECK_THAT(s.direction, VecNear(Vec3(0, -1, 0), 1e-9));
  CHECK_THAT(s.point.z(), WithinAbs(l / 2, 1e-12));
  // ...and passes through them: its offset from their midpoints is of order (d/l)^2 of
  // the spacing (the wires' own bending stiffness), here under 1e-3 of R.
  CHECK_THAT(s.point.x(), WithinAbs(-R / 2, 1e-3 * R));
}

TEST_CASE("Fig. 5: the AFS is the plane of rotation lines half way down, plus the perpendicular translation", "[actuation][paper]") {
  const double l = 0.05;
  const Analysis a = analyze(testing::threeWires(0.025, l));
  CHECK(a.afs.dimension() == 3);
  CHECK(a.afsType.name == "3DOF plane of rotation lines");
  REQUIRE(a.afsType.geometry.planeNormal);
  CHECK_THAT(*a.afsType.geometry.planeNormal, VecNear(Vec3::UnitZ(), 1e-9));
  REQUIRE(a.afsType.geometry.point);
  CHECK_THAT(*a.afsType.geometry.point, VecNear(Vec3(0, 0, l / 2), 1e-9));
  REQUIRE(a.afsType.geometry.translationDirections.size() == 1);
  CHECK_THAT(a.afsType.geometry.translationDirections[0], VecNear(Vec3::UnitZ(), 1e-9));
  // Each wire's twist is a rotation line in that plane.
  for (const LoadTwist& lt : a.afs.loads) {
    const ScrewParameters s = decompose(lt.twist, a.lengthScale);
    CHECK_THAT(s.point.z(), WithinAbs(l / 2, 1e-12));
    CHECK_THAT(s.direction.z(), WithinAbs(0.0, 1e-12));
  }
}

TEST_CASE("Eq. (16): a translation along the AFS arrow needs loads in the ratio 1:1:1", "[actuation][paper]") {
  const Analysis a = analyze(testing::threeWires());
  const LoadSolution s = solveLoads(a.afs, Twist::translation(Vec3(0, 0, 1e-3)));  // 1 mm up
  CHECK(s.inSpace);
  CHECK(s.relativeResidual < 1e-9);
  REQUIRE(s.magnitudes.size() == 3);
  CHECK_THAT(s.magnitudes[1] / s.magnitudes[0], WithinRel(1.0, 1e-9));
  CHECK_THAT(s.magnitudes[2] / s.magnitudes[0], WithinRel(1.0, 1e-9));
  CHECK(s.magnitudes[0] > 0.0);  // the wires push up
}

TEST_CASE("Eq. (16): a twist outside the AFS is reported with its residual", "[actuation]") {
  const Analysis a = analyze(testing::threeWires());
  // A rotation about the wires' direction is a passive freedom, not an actuated motion.
  const LoadSolution s = solveLoads(a.afs, Twist::rotation(Vec3::Zero(), Vec3::UnitZ(), 0.01));
  CHECK_FALSE(s.inSpace);
  CHECK_THAT(s.relativeResidual, WithinAbs(1.0, 1e-9));  // orthogonal to the AFS
}

TEST_CASE("Fig. 6: two wires give 4 DOF, 2 constraints and a 2DOF Type 2 AFS half way down", "[actuation][paper]") {
  const double l = 0.04;
  const Analysis a = analyze(testing::twoWires(0.015, l));
  CHECK(a.dof() == 4);
  CHECK(a.independentConstraints() == 2);
  CHECK(a.pfsType.name == "4DOF Type 2");
  CHECK(a.afs.dimension() == 2);
  CHECK(a.afsType.name == "2DOF Type 2");
  REQUIRE(a.afsType.geometry.point);
  CHECK_THAT(a.afsType.geometry.point->z(), WithinAbs(l / 2, 1e-9));
  // Both desired motions of Example 1 are in the AFS: the rotation about the line half way
  // down, parallel to y, and the perpendicular translation.
  CHECK(solveLoads(a.afs, Twist::rotation(Vec3(0.003, 0, l / 2), Vec3::UnitY(), 1e-3)).inSpace);
  CHECK(solveLoads(a.afs, Twist::translation(Vec3(0, 0, 1e-4))).inSpace);
}

TEST_CASE("Fig. 7: the Stewart platform has 0 DOF and an AFS of every twist, Eq. (16) is exact", "[actuation][paper]") {
  const Analysis a = analyze(testing::stewartPlatform());
  CHECK(a.dof() == 0);
  CHECK(a.pfsType.name == "0DOF Type 1");
  CHECK(a.afs.dimension() == 6);
  CHECK(a.afsType.name == "6DOF Type 1");
  std::mt19937 rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    const Twist want(testing::randomVec(rng, 1e-3), testing::randomVec(rng, 1e-5));
    const LoadSolution s = solveLoads(a.afs, want);
    CHECK(s.inSpace);
    CHECK_THAT(s.achieved, testing::TwistNear(want, 1e-12));
  }
}

TEST_CASE("activeFreedomSpace: the only constraint cannot be actuated (K_TW - K_i is singular)", "[actuation]") {
  Mechanism m;
  m.constraints.push_back(testing::wire("lonely", Vec3::Zero(), Vec3(0, 0, 0.05)));
  const Analysis a = analyze(m);
  CHECK(a.afs.loads.empty());
  REQUIRE(a.afs.issues.size() == 1);
  CHECK_THAT(a.afs.issues[0].message, Catch::Matchers::Contains("only constraint") && Catch::Matchers::Contains("lonely"));
  CHECK(a.afs.dimension() == 0);
}

TEST_CASE("activeFreedomSpace: several loads per constraint, including a pure moment (the j subscript)", "[actuation]") {
  Mechanism m = testing::threeWires();
  LoadSpec moment;
  moment.kind = LoadSpec::Kind::Moment;
  moment.direction = Vec3::UnitZ();
  m.constraints[0].loads = {LoadSpec{}, moment};
  const Analysis a = analyze(m);
  REQUIRE(a.afs.loads.size() == 4);
  CHECK(a.afs.loads[1].load == 1);
  CHECK_THAT(a.afs.loads[1].wrench, testing::WrenchNear(Wrench::pureMoment(Vec3::UnitZ()), 1e-15));
  // A torque about the wire axis turns the stage about a vertical line: a PFS direction.
  CHECK(a.afs.dimension() == 4);
  const ScrewParameters s = decompose(a.afs.loads[1].twist, a.lengthScale);
  CHECK_THAT(s.direction, VecNear(Vec3::UnitZ(), 1e-9));
}

TEST_CASE("loadForRotation: the force that gives a wanted rotation (how the paper picked f)", "[actuation]") {
  const Analysis a = analyze(testing::fig10Robot());
  const double f = *loadForRotation(a.afs.loads[0], 0.0299);
  CHECK_THAT((a.afs.loads[0].twist * f).angular().norm(), WithinAbs(0.0299, 1e-15));
  LoadTwist none;
  none.twist = Twist::translation(Vec3(0, 0, 1));
  CHECK_FALSE(loadForRotation(none, 0.1));
}
