// The TCA chamber model: calibration, chamber loads, symmetry, bounded pressure solves.
#include "fact/analysis.h"
#include "fact/rigid_transform.h"
#include "fact/screw.h"
#include "fact/tca.h"
#include "support/fact_matchers.h"
#include "support/paper_mechanisms.h"

using namespace fact;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
constexpr double kPsi = 6894.757293168;
const ChamberGeometry kChambers{0.12 * testing::kInch, 0.0};

// The Fig. 10 default calibration: 0 psi gives no force, 5 psi the force that matches the
// FEA's 0.0299 rad, 9.3 psi 0.0118 lbf (Sec. 6).
PressureCalibration fig10Calibration(const Analysis& a) {
  const double f5 = *loadForRotation(a.afs.loads[0], 0.0299);
  return PressureCalibration({0.0, 5 * kPsi, 9.3 * kPsi}, {0.0, f5, 0.0118 * testing::kPoundForce});
}
}  // namespace

TEST_CASE("chamberWrench: equal pressures give a pure axial force, no moment about the TCA axis", "[tca]") {
  const Mechanism m = testing::fig10Robot();
  const Analysis a = analyze(m);
  const PressureCalibration cal = fig10Calibration(a);
  const Constraint& leg = m.constraints[0];
  const Wrench w = chamberWrench(leg, kChambers, cal, {5 * kPsi, 5 * kPsi, 5 * kPsi});
  const Wrench axial = Wrench::forceAlongLine(leg.stageEnd, leg.axis()) * cal.force(5 * kPsi);
  CHECK_THAT(w, testing::WrenchNear(axial, 1e-15));
  // Its moment about the TCA's own axis line is zero.
  CHECK_THAT((w.moment() - leg.stageEnd.cross(w.force())).dot(leg.axis()), WithinAbs(0.0, 1e-18));
}

TEST_CASE("Fig. 10 at 5 psi under the default calibration reproduces Table 2's 0.0010 lbf column", "[tca][paper]") {
  const Mechanism m = testing::fig10Robot();
  const Analysis a = analyze(m);
  const PressureCalibration cal = fig10Calibration(a);
  const Wrench w = chamberWrench(m.constraints[0], kChambers, cal, {5 * kPsi, 5 * kPsi, 5 * kPsi});
  const Twist T = *(a.stiffness - a.constraintStiffness[0]).solve(w);  // Eq. (10)
  const Twist inches(T.angular(), T.linear() / testing::kInch);
  const ScrewParameters s = decompose(inches, 5.0);
  const double tol = testing::printedTolerance(4);
  CHECK_THAT(cal.force(5 * kPsi) / testing::kPoundForce, WithinAbs(0.0010, tol));
  CHECK_THAT(s.magnitude, WithinAbs(0.0299, tol));
  CHECK_THAT(s.pointOnPlane({Vec3(0, 1, 0), 0})->x(), WithinAbs(-0.7862, tol));
  CHECK_THAT(s.pointOnPlane({Vec3(0, 1, 0), 0})->z(), WithinAbs(2.3750, tol));
  CHECK_THAT(inches.displacementAt(Vec3(0, 0, 4.88)).x(), WithinAbs(-0.0749, tol));
  CHECK_THAT(inches.displacementAt(Vec3(0, 0, 4.88)).z(), WithinAbs(0.0235, tol));
}

TEST_CASE("one pressurised chamber bends the TCA toward the other two", "[tca]") {
  const Mechanism m = testing::fig10Robot();
  const Analysis a = analyze(m);
  const PressureCalibration cal = fig10Calibration(a);
  const Constraint& leg = m.constraints[0];
  const Stiffness others = a.stiffness - a.constraintStiffness[0];
  const Twist one = *others.solve(chamberWrench(leg, kChambers, cal, {5 * kPsi, 0, 0}));
  const Twist equal = *others.solve(chamberWrench(leg, kChambers, cal, {5 * kPsi, 5 * kPsi, 5 * kPsi}));
  const Twist bending = one - equal * (1.0 / 3.0);  // what the offset of chamber 1 adds
  const Vec3 o1 = chamberOffset(leg, kChambers, 0);
  // The tip turns about o1 x axis: it swings away from chamber 1, toward chambers 2 and 3.
  CHECK(bending.angular().dot(o1.cross(leg.axis()).normalized()) > 0.0);
  CHECK(bending.displacementAt(leg.stageEnd).dot(-o1.normalized()) > 0.0);
}

TEST_CASE("turning the chamber phase by 120 deg turns the predicted motion by 120 deg about the TCA axis", "[tca]") {
  // A central TCA inside three wires at 0/120/240 deg: symmetric about the TCA's axis.
  Mechanism m = testing::threeWires(0.03, 0.06);
  Constraint tca = testing::wire("tca", Vec3(0, 0, 0), Vec3(0, 0, 0.06), 0.0135, 316e3, 117.55e3);
  tca.kind = ConstraintKind::Tca;
  m.constraints.push_back(tca);
  const Analysis a = analyze(m);
  const PressureCalibration cal({0.0, 1e5}, {0.0, 2.0});
  const Stiffness others = a.stiffness - a.constraintStiffness[3];
  ChamberGeometry g{0.003, 0.2};
  const Twist before = *others.solve(chamberWrench(tca, g, cal, {5e4, 1e4, 0.0}));
  g.phase += 2.0 * M_PI / 3.0;
  const Twist after = *others.solve(chamberWrench(tca, g, cal, {5e4, 1e4, 0.0}));
  const RigidTransform turn(Eigen::AngleAxisd(2.0 * M_PI / 3.0, Vec3::UnitZ()).toRotationMatrix(), Vec3::Zero());
  CHECK_THAT(after, testing::TwistNear(turn.apply(before), 1e-9 * before.vector().cwiseAbs().maxCoeff()));
  CHECK(before.angular().norm() > 0.0);
}

TEST_CASE("solveBoundedLoads: chamber forces stay non-negative, a pull is out of reach", "[tca]") {
  Mechanism m = testing::fig10Robot();
  for (Constraint& c : m.constraints) c.loads = chamberLoads(c, kChambers);
  const Analysis a = analyze(m);
  REQUIRE(a.afs.loads.size() == 9);
  CHECK(a.afs.dimension() == 3);  // parallel chamber lines add no new directions here
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(9), hi = Eigen::VectorXd::Constant(9, 0.1);
  // The motion of leg 1 pushing with 1 mN in all chambers: reachable with non-negative forces.
  Eigen::VectorXd f = Eigen::VectorXd::Zero(9);
  f.head<3>().setConstant(1e-3 / 3.0);
  const Twist want = motionFor(a.afs, f);
  const BoundedLoadSolution ok = solveBoundedLoads(a.afs, want, lo, hi);
  CHECK(ok.reachable);
  CHECK(ok.magnitudes.minCoeff() >= 0.0);
  // The regularisation that picks equal chamber forces moves the fit by ~1e-8 relative.
  CHECK_THAT(ok.achieved, testing::TwistNear(want, 1e-7 * want.vector().cwiseAbs().maxCoeff()));
  // Pulling the stage down needs negative chamber forces: out of reach.
  const BoundedLoadSolution pull = solveBoundedLoads(a.afs, Twist::translation(Vec3(0, 0, -1e-4)), lo, hi);
  CHECK_FALSE(pull.reachable);
  CHECK(pull.relativeResidual > 0.5);
  CHECK(pull.atBound.size() == 9);
}

TEST_CASE("PressureCalibration: monotonic interpolation, inverse, and clear errors", "[tca]") {
  const PressureCalibration c({0, 1, 2, 4}, {0, 1, 1.5, 4});
  CHECK_THAT(c.force(2.0), WithinAbs(1.5, 1e-15));  // exact at the table
  double last = -1;
  for (double p = 0; p <= 4.0; p += 0.01) {
    const double f = c.force(p);
    CHECK(f >= last - 1e-15);  // never decreases
    last = f;
  }
  CHECK_THAT(c.pressure(c.force(2.7)), WithinRel(2.7, 1e-9));
  CHECK_THROWS_WITH(PressureCalibration({0, 1, 2}, {0, 2, 1}), Contains("not monotonic"));
  CHECK_THROWS_WITH(PressureCalibration({0, 2, 1}, {0, 1, 2}), Contains("increase strictly"));
  CHECK_THROWS_WITH(c.force(5.0), Contains("outside the calibration"));
  const PressureCalibration clamp({0, 1}, {0, 1}, PressureCalibration::Outside::Clamp);
  CHECK_THAT(clamp.force(3.0), WithinAbs(1.0, 1e-15));
  const Mechanism m = testing::fig10Robot();
  CHECK_THROWS_WITH(chamberWrench(m.constraints[0], kChambers, c, {-1.0, 0, 0}), Contains("cannot be negative"));
}

TEST_CASE("PressureCalibration: a force a rounding error past the table's top is its top, not an error", "[tca]") {
  // Once exit 3 in `loads --pressures`: a chamber force clamped to the table, scaled by 3 and
  // back, landed 1 ulp outside ("force ... lies outside the calibration table").
  const fact::PressureCalibration cal({0.0, 1000.0, 2000.0}, {0.0, 0.4, 1.0});
  const double top = cal.force(cal.maxPressure());
  CHECK(cal.pressure(top * (1 + 1e-13)) == Approx(2000.0));
  CHECK(cal.pressure(-1e-16) == Approx(0.0));
  CHECK_THROWS_AS(cal.pressure(top * 1.01), fact::CalibrationError);
}
