// The large-deflection robot model: its small-load limit against the linear model, the
// paper's FEA (Tables 2 and 3), symmetry, convergence under refinement, limit points.

#include <catch2/catch.hpp>
#include <cmath>

#include "fact/analysis.h"
#include "fact/large_deflection.h"
#include "fact/point_twist.h"
#include "fact/tca.h"
#include "support/paper_mechanisms.h"

using namespace fact;
using testing::kInch;

namespace {

double relativeDifference(const Twist& a, const Twist& b, double s) { return (scaled(a, s) - scaled(b, s)).norm() / scaled(b, s).norm(); }

// The solved stage motion as a twist: the exact finite screw from rest.
Twist solvedTwist(const LargeDeflectionSolver& s) { return log(s.equilibrium().stage); }

struct SmallLoadCase {
  const char* name;
  Mechanism m;
};

// The loading of an axial force on constraint 0, per unit force.
RobotLoading unitAxial(const Mechanism& m, const RobotRods& rods) {
  RobotLoading l = RobotLoading::none(rods.rods.size());
  addLoad(l, m, rods, 0, 0, 1.0);
  return l;
}

}  // namespace

TEST_CASE("Small loads: the large-deflection twist tends to the linear one, to first order") {
  for (const SmallLoadCase& c : {SmallLoadCase{"Fig. 3", testing::threeWires()}, SmallLoadCase{"Fig. 10", testing::fig10Robot()},
                                 SmallLoadCase{"hexapod", testing::hexapod()}}) {
    const Analysis a = analyze(c.m);
    const double s = a.lengthScale;
    for (const bool ideal : {true, false}) {
      CAPTURE(c.name, ideal);
      RobotRods rods = robotRods(c.m);
      rods.idealActuator[0] = ideal;
      // Eq. (10) for an ideal actuator; Eq. (9) with the leg kept (its own stiffness resists).
      const Twist perUnit = ideal ? a.afs.loads[0].twist : *a.stiffness.solve(c.m.constraints[0].loadWrench(0));
      // The load of the 9.3 psi case: the one that turns the stage by 0.3693 rad (Table 2).
      const double big = 0.3693 / perUnit.angular().norm();
      double previous = 0.0;
      for (const double fraction : {1e-4, 1e-5}) {
        LargeDeflectionSolver solver(rods);
        REQUIRE(solver.solve(scaledLoading(unitAxial(c.m, rods), fraction * big)).converged);
        const double d = relativeDifference(solvedTwist(solver), perUnit * (fraction * big), s);
        CAPTURE(fraction, d);
        if (fraction == 1e-4) CHECK(d < 1e-3);
        else CHECK(previous / d == Approx(10.0).epsilon(0.2));  // first order: ten times less load, ten times closer
        previous = d;
      }
    }
  }
}

TEST_CASE("Fig. 10 against the paper's FEA (Tables 2 and 3), with the rotation matched as the paper did") {
  const Mechanism m = testing::fig10Robot();
  const Analysis a = analyze(m);
  const StagePoints posts = {Vec3(1.1549, -0.4784, 5.13) * kInch, Vec3(-0.9917, -0.7610, 5.13) * kInch, Vec3(-0.1632, 1.2393, 5.13) * kInch};
  const Vec3 reference = m.referencePoint;
  struct Row {
    const char* pressure;
    double dtheta, feaX, feaZ, tolerance;
  };
  // Table 2's FEA columns; 2 % at 5 psi and 10 % at 9.3 psi, in X' and Z'.
  for (const Row& row : {Row{"5 psi", 0.0299, -0.07553, 0.0228, 0.02}, Row{"9.3 psi", 0.3693, -0.9817, 0.1530, 0.10}}) {
    const double linearF = *loadForRotation(a.afs.loads[0], row.dtheta);
    const Twist linear = a.afs.loads[0].twist * linearF;
    const Vec3 linearAt = (linear.linear() + linear.angular().cross(reference)) / kInch;
    for (const bool ideal : {false, true}) {
      RobotRods rods = robotRods(m);
      rods.idealActuator[0] = ideal;
      LargeDeflectionSolver solver(rods);
      const RotationMatch match = matchRotation(solver, unitAxial(m, rods), row.dtheta, ideal ? linearF : 100 * linearF);
      REQUIRE(match.converged);
      // Measured like the FEA: the posts moved by the solved pose, through the paper's script.
      StagePoints moved;
      for (int k = 0; k < 3; ++k) moved[static_cast<std::size_t>(k)] = solver.equilibrium().stage.applyToPoint(posts[static_cast<std::size_t>(k)]);
      const Twist t = displacementTwist(posts, moved);
      CHECK(t.angular().norm() == Approx(row.dtheta).epsilon(1e-9));
      const Vec3 at = (t.linear() + t.angular().cross(reference)) / kInch;
      const double errX = (at.x() - row.feaX) / std::abs(row.feaX), errZ = (at.z() - row.feaZ) / std::abs(row.feaZ);
      const double linX = (linearAt.x() - row.feaX) / std::abs(row.feaX), linZ = (linearAt.z() - row.feaZ) / std::abs(row.feaZ);
      WARN(row.pressure << (ideal ? " leg 1 an ideal actuator" : " leg 1 a rod") << ": X' " << at.x() << " in (" << 100 * errX << " %), Z' " << at.z()
                        << " in (" << 100 * errZ << " %); linear X' " << 100 * linX << " %, Z' " << 100 * linZ << " %");
      if (!ideal) {
        // The leg modelled as what it is, a rod that its chambers lengthen.
        CHECK(std::abs(errX) <= row.tolerance);
        CHECK(std::abs(errZ) <= row.tolerance);
      }
    }
  }
}

TEST_CASE("Refining the rods changes the Fig. 10 9.3 psi result by less than 1e-4 in") {
  const Mechanism m = testing::fig10Robot();
  Vec3 tip[2];
  int k = 0;
  for (const int segments : {24, 96}) {
    RobotRods rods = robotRods(m, segments);
    LargeDeflectionSolver solver(rods);
    const double f = 1.87 * testing::kPoundForce;  // about the internal force matching 0.3693 rad
    REQUIRE(solver.solve(scaledLoading(unitAxial(m, rods), f)).converged);
    tip[k++] = solver.equilibrium().stage.applyToPoint(m.referencePoint);
  }
  CAPTURE((tip[0] - tip[1]).norm() / kInch);
  CHECK((tip[0] - tip[1]).norm() < 1e-4 * kInch);
}

TEST_CASE("Equal chamber pressures do not twist a TCA, turning the chambers by 120 deg turns the motion with them") {
  // A single TCA whose stage is its free end, leaning so that nothing lines up with the axes.
  Mechanism m;
  Constraint tca = testing::wire("tca", Vec3(0.01, -0.02, 0.0), Vec3(0.03, 0.0, 0.12), 0.5298 * kInch, 316e3, 117.55e3);
  tca.kind = ConstraintKind::Tca;
  m.constraints.push_back(tca);
  ChamberGeometry g;
  g.radialOffset = 0.13 * kInch;
  g.phase = 0.3;
  const double chamberForce = 0.5;  // N, each

  const auto solve = [&](const ChamberGeometry& geometry, const std::array<double, 3>& forces) {
    Mechanism mm = m;
    mm.constraints[0].loads = chamberLoads(mm.constraints[0], geometry);
    const RobotRods rods = robotRods(mm, 32);
    RobotLoading l = RobotLoading::none(1);
    for (std::size_t k = 0; k < 3; ++k) addLoad(l, mm, rods, 0, k, forces[k]);
    LargeDeflectionSolver solver(rods);
    REQUIRE(solver.solve(l).converged);
    return solver.equilibrium();
  };

  const RobotEquilibrium equal = solve(g, {chamberForce, chamberForce, chamberForce});
  const Vec3 axis = tca.axis();
  // Equal pressures: a pure stretch along the axis, no rotation, no torsion anywhere.
  CHECK(rotationLog(equal.stage.rotation()).norm() < 1e-12);
  CHECK(equal.stage.translation().dot(axis) == Approx(tca.length() * 3 * chamberForce / tca.section.EA).epsilon(1e-10));
  CHECK((equal.stage.translation() - equal.stage.translation().dot(axis) * axis).norm() < 1e-14);

  // One chamber: the TCA bends (large motion), and the phase turns the motion about the axis.
  const RobotEquilibrium one = solve(g, {chamberForce, 0, 0});
  ChamberGeometry turned = g;
  turned.phase += 2 * M_PI / 3;
  const RobotEquilibrium oneTurned = solve(turned, {chamberForce, 0, 0});
  CHECK(rotationLog(one.stage.rotation()).norm() > 0.2);
  // Q: 120 deg about the TCA's axis through its base.
  const Mat3 Q = Eigen::AngleAxisd(2 * M_PI / 3, axis).toRotationMatrix();
  const RigidTransform turn(Q, tca.groundEnd - Q * tca.groundEnd);
  const RigidTransform expected = turn * one.stage * turn.inverse();
  CHECK(oneTurned.stage.isApprox(expected, 1e-10));
}

namespace {
// A shallow arch of three wires, pushed down at its crown through the stage's weight.
Mechanism shallowArch() {
  Mechanism m;
  const double a = 0.05, h = 0.01, e = 0.002;
  m.constraints = {testing::wire("w1", {a, 0, 0}, {e, 0, h}), testing::wire("w2", {-a, 0, 0}, {-e, 0, h}), testing::wire("w3", {0, a, 0}, {0, e, h})};
  return m;
}
RobotLoading crownLoad(double F) {
  RobotLoading l = RobotLoading::none(3);
  l.deadForce = Vec3(0, 0, -F);
  l.deadPoint = Vec3(0, 0, 0.01);
  return l;
}
// The limit point on the path from rest, found by an independent solver under
// displacement control (the crown's height prescribed, the load its reaction).
constexpr double kArchLimit = 20.79;  // N
}  // namespace

TEST_CASE("A load past a limit point stops at the limit of the path from rest, never on another branch") {
  // Once: for 21.5-36 N a "converged" equilibrium of a branch not connected to rest
  // (22.4-36.37 N), reached in one load step; above it, a stop at that branch's fold.
  const RobotRods rods = robotRods(shallowArch());
  for (const double F : {21.5, 25.0, 36.0, 100.0}) {  // the far branch spans 22.4-36.37 N
    INFO("F = " << F << " N");
    LargeDeflectionSolver solver(rods);
    const RobotSolveReport r = solver.solve(crownLoad(F));
    CHECK_FALSE(r.converged);
    CHECK(r.message.find("a limit point at") != std::string::npos);
    CHECK(r.limitPoint * F == Approx(kArchLimit).epsilon(0.005));
    CHECK(r.loadReached * F <= r.limitPoint * F);
    CHECK(r.loadReached * F > 0.99 * kArchLimit);
    // The equilibrium kept is the one on the path: the same as a solve to that load.
    LargeDeflectionSolver check(rods);
    REQUIRE(check.solve(scaledLoading(crownLoad(F), r.loadReached)).converged);
    CHECK(check.equilibrium().stage.isApprox(solver.equilibrium().stage, 1e-8));
  }
  // Below the limit, the path from rest: the crown sinks, and keeps its load step's sense.
  LargeDeflectionSolver below(rods);
  REQUIRE(below.solve(crownLoad(20.0)).converged);
  CHECK(below.equilibrium().stage.translation().z() < 0.0);
  CHECK(below.equilibrium().stage.translation().z() > -0.0005);
}

TEST_CASE("With arc length the snap-through is followed past the limit point to the far branch, and said") {
  RobotSolverOptions o;
  o.followSnapThrough = true;
  LargeDeflectionSolver solver(robotRods(shallowArch()), o);
  const RobotSolveReport r = solver.solve(crownLoad(25.0));
  INFO(r.message);
  CHECK(r.converged);
  CHECK(r.snappedThrough);
  CHECK(r.limitPoint * 25.0 == Approx(kArchLimit).epsilon(0.005));
  CHECK(r.message.find("snapped through") != std::string::npos);
  // The arch has turned inside out: the crown, 10 mm above its base at rest, is below it.
  CHECK(solver.equilibrium().stage.translation().z() < -0.01);
  CHECK(r.residual <= 1e-9);
}

TEST_CASE("Stability: a column's stage stiffness vanishes at Euler's load, pi^2 EI / 4 L^2") {
  // A vertical cantilever with the stage's weight on its tip: a fixed-free column.
  const double L = 0.3, EI = 2.0;
  RobotRods rods;
  rods.rods.push_back(Rod::between(Vec3::Zero(), Vec3(0, 0, L), BeamSection{EI, EI, EI / 1.3, 1e9 * EI / (L * L)}, 48));
  rods.lengthScale = L;
  rods.forceScale = EI / (L * L);
  const double Pcr = M_PI * M_PI * EI / (4 * L * L);
  const auto at = [&](double ratio) {
    LargeDeflectionSolver s(rods);
    RobotLoading l = RobotLoading::none(1);
    l.deadForce = Vec3(0, 0, -ratio * Pcr);
    l.deadPoint = Vec3(0, 0, L);
    const RobotSolveReport r = s.solve(l);
    REQUIRE(r.converged);
    return r;
  };
  CHECK(at(0.0).stable);
  CHECK(at(0.98).stable);
  CHECK_FALSE(at(1.02).stable);
  // The lowest stiffness falls linearly with the load and crosses zero at Pcr (within 0.2 %).
  const double k0 = at(0.99).lowestStiffness, k1 = at(1.01).lowestStiffness;
  CHECK(0.99 + 0.02 * k0 / (k0 - k1) == Approx(1.0).margin(0.002));
  // Hung below its clamp, the same rod under the same load is stable.
  RobotRods hung = rods;
  hung.rods[0] = Rod::between(Vec3::Zero(), Vec3(0, 0, -L), BeamSection{EI, EI, EI / 1.3, 1e9 * EI / (L * L)}, 48);
  LargeDeflectionSolver s(hung);
  RobotLoading l = RobotLoading::none(1);
  l.deadForce = Vec3(0, 0, -5 * Pcr);
  l.deadPoint = Vec3(0, 0, -L);
  const RobotSolveReport r = s.solve(l);
  CHECK(r.converged);
  CHECK(r.stable);
}

TEST_CASE("Solves are deterministic") {
  const Mechanism m = testing::hexapod();
  const RobotRods rods = robotRods(m);
  RobotLoading l = RobotLoading::none(6);
  for (std::size_t i = 0; i < 6; ++i) addLoad(l, m, rods, i, 0, 0.01 * (1.0 + static_cast<double>(i)));
  LargeDeflectionSolver a(rods), b(rods);
  REQUIRE(a.solve(l).converged);
  REQUIRE(b.solve(l).converged);
  CHECK(a.equilibrium().stage.rotation() == b.equilibrium().stage.rotation());
  CHECK(a.equilibrium().stage.translation() == b.equilibrium().stage.translation());
}

TEST_CASE("Self-weight and stage weight: small loads match beam theory and K_TW") {
  // A horizontal cantilever under its own weight q: tip deflection q L^4 / 8 EI.
  const double L = 0.3, EI = 2.0, q = 1e-3 * EI / (L * L * L);
  RobotRods rods;
  rods.rods.push_back(Rod::between(Vec3::Zero(), Vec3(L, 0, 0), BeamSection{EI, EI, EI / 1.3, 1e9 * EI / (L * L)}, 48));
  rods.lengthScale = L;
  rods.forceScale = EI / (L * L);
  LargeDeflectionSolver solver(rods);
  RobotLoading w = RobotLoading::none(1);
  w.weightPerLength[0] = Vec3(0, 0, -q);
  REQUIRE(solver.solve(w).converged);
  const double tip = solver.equilibrium().stage.applyToPoint(Vec3(L, 0, 0)).z();
  CHECK(-tip == Approx(q * L * L * L * L / (8 * EI)).epsilon(1e-3));

  // The Fig. 10 stage's weight through its centre of mass: the linear limit is K_TW^-1 W.
  Mechanism m = testing::fig10Robot();
  m.gravity = Vec3(0, 0, -9.80665);
  m.stageMass = 1e-4;  // kg: small, so that the linear limit holds
  m.stageCentreOfMass = Vec3(0.4, 0.2, 4.9) * kInch;  // off the symmetric centre, so a wrong point would show
  const Analysis a = analyze(m);
  LargeDeflectionSolver robot(robotRods(m));
  REQUIRE(robot.solve(gravityLoading(m)).converged);
  const Twist expected = *a.stiffness.solve(Wrench::forceAlongLine(m.stageCentreOfMass, Vec3(0, 0, -1)) * (m.stageMass * 9.80665));
  CHECK(relativeDifference(log(robot.equilibrium().stage), expected, a.lengthScale) < 1e-3);
}

TEST_CASE("An ideal actuator leg is drawn as the rod that meets the stage, fed to the length it needs") {
  // Fig. 5(a): wire 1 driven at 0.3 rad; the stage lifts its end by about 10 mm.
  const Mechanism m = testing::threeWires();
  RobotRods rods = robotRods(m);
  rods.idealActuator[0] = true;
  LargeDeflectionSolver solver(rods);
  const double f = *loadForRotation(analyze(m).afs.loads[0], 0.3);
  REQUIRE(solver.solve(scaledLoading(unitAxial(m, rods), f)).converged);
  const RobotEquilibrium& e = solver.equilibrium();
  const LegEquilibrium& leg = e.legs[0];
  REQUIRE(leg.shapeSolved);
  CHECK_FALSE(leg.groundReaction);  // its load is the actuator's, not the rod's
  const Constraint& c = m.constraints[0];
  CHECK((leg.nodes.front().position - c.groundEnd).norm() < 1e-15);
  CHECK((leg.nodes.back().position - e.stage.applyToPoint(c.stageEnd)).norm() < 1e-9 * c.length());
  CHECK((leg.nodes.back().frame - e.stage.rotation() * rods.rods[0].frame).norm() < 1e-9);
  // Fed, not stretched: no axial force where the actuator feeds it, and longer than at rest.
  CHECK(std::abs(leg.nodes.front().force.dot(leg.nodes.front().frame.col(2))) < 1e-12 * f);
  CHECK(leg.nodes.back().s > c.length() * 1.05);
}
