// Imported parts in their frames: a leg mesh placed on any leg, checked over random legs
// far from the origin; bent along an exact circular arc; and the moved stage.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <random>

#include "fact/rigid_transform.h"
#include "geometry/figure.h"
#include "geometry/part_frames.h"
#include "support/fact_matchers.h"
#include "support/paper_mechanisms.h"

using fact::Vec3;

namespace {

// Axial coordinate and distance from the axis of every vertex, in the leg's terms.
struct AlongLeg {
  double lo = INFINITY, hi = -INFINITY, radial = 0.0;
};
AlongLeg along(const geometry::TriangleMesh& m, const fact::Constraint& c) {
  const Vec3 t = c.axis().normalized();
  AlongLeg a;
  for (const geometry::Point3& p : m.positions) {
    const Vec3 d = p.cast<double>() - c.groundEnd;
    a.lo = std::min(a.lo, d.dot(t)), a.hi = std::max(a.hi, d.dot(t));
    a.radial = std::max(a.radial, (d - t * d.dot(t)).norm());
  }
  return a;
}

}  // namespace

TEST_CASE("placeLegMesh: one leg mesh lands on any leg, stretched to its length", "[parts][property]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    // A leg anywhere, any way round: a symmetric leg at the origin would hide a wrong origin.
    const Vec3 from = testing::randomVec(rng, 0.5);
    const double length = 0.02 + 0.2 * u(rng), radius = 0.001 + 0.01 * u(rng);
    const fact::Constraint leg = testing::wire("leg", from, from + length * testing::randomUnit(rng), 2 * radius);
    // The file's leg: along +z from 0, modelled at a length within 2x of the leg's.
    const double modelled = length * (0.6 + 1.2 * u(rng));
    const geometry::TriangleMesh local = geometry::cylinder(Vec3::Zero(), Vec3(0, 0, modelled), radius, 24);
    const geometry::PlacedLeg placed = geometry::placeLegMesh(local, leg, radius);
    INFO("trial " << trial << ": " << placed.mismatch);
    CHECK(placed.mismatch.empty());
    const AlongLeg a = along(placed.mesh, leg);
    CHECK(std::abs(a.lo) <= 1e-6 * length);
    CHECK(std::abs(a.hi - length) <= 1e-6 * length);
    CHECK(std::abs(a.radial - radius) <= 1e-6 * length);
    // x of the leg frame is the TCA frame's n1: chamber 1 at phase 0 lies along it.
    const geometry::LegFrame f = geometry::legFrame(leg);
    CHECK((f.axes.transpose() * f.axes - fact::Mat3::Identity()).norm() < 1e-12);
    CHECK(f.axes.determinant() > 0);
    CHECK((f.axes.col(2) - leg.axis().normalized()).norm() < 1e-12);
  }
}

TEST_CASE("placeLegMesh: a mesh that does not fit its leg says how", "[parts]") {
  const fact::Constraint leg = testing::wire("leg2", Vec3(-0.02, 0.035, 0), Vec3(-0.02, 0.035, 0.12), 0.0135);
  const double r = 0.5 * 0.0135;
  // The old mistake: a leg drawn where leg 1 stands, in world coordinates.
  const geometry::TriangleMesh world = geometry::cylinder(Vec3(0.04, 0, 0), Vec3(0.04, 0, 0.12), r, 24);
  CHECK_THAT(geometry::placeLegMesh(world, leg, r).mismatch, Catch::Contains("off the leg's axis"));
  // A file in mm read as metres: 1000x too long, and too wide.
  const geometry::TriangleMesh mm = geometry::cylinder(Vec3::Zero(), Vec3(0, 0, 120), 1000 * r, 24);
  const std::string said = geometry::placeLegMesh(mm, leg, r).mismatch;
  CHECK_THAT(said, Catch::Contains("stretched") && Catch::Contains("from the axis"));
  // A leg modelled from its middle.
  const geometry::TriangleMesh centred = geometry::cylinder(Vec3(0, 0, -0.06), Vec3(0, 0, 0.06), r, 24);
  CHECK_THAT(geometry::placeLegMesh(centred, leg, r).mismatch, Catch::Contains("starts at z = 0"));
}

TEST_CASE("bentAlong: an imported leg follows an exact circular arc within its radius", "[parts]") {
  // A leg bent into a circular arc of curvature k in the plane of its axis t and n: the
  // centre line p(s) = A + sin(ks)/k t + (1 - cos ks)/k n, the frames turned by ks about b.
  const Vec3 A(0.03, -0.02, 0.01), t = Vec3(1, 2, 5).normalized();
  const Vec3 n = fact::frameAroundAxis(t).col(0), b = t.cross(n);
  const double length = 0.12, r = 0.0067, k = 1.0 / 0.1;  // about 69 deg of bend
  const fact::Constraint leg = testing::wire("leg", A, A + length * t, 2 * r);
  std::vector<fact::RodNode> arc;
  const int stations = 25;
  const fact::Mat3 R0 = geometry::legFrame(leg).axes;
  for (int i = 0; i < stations; ++i) {
    const double s = length * i / (stations - 1);
    fact::RodNode node;
    node.s = s;
    node.position = A + std::sin(k * s) / k * t + (1 - std::cos(k * s)) / k * n;
    node.frame = Eigen::AngleAxisd(k * s, b).toRotationMatrix() * R0;
    node.force = node.moment = Vec3::Zero();
    arc.push_back(node);
  }
  const geometry::TriangleMesh rest = geometry::placeLegMesh(geometry::cylinder(Vec3::Zero(), Vec3(0, 0, 1), r, 32), leg, r).mesh;
  const geometry::TriangleMesh bent = geometry::bentAlong(rest, leg, arc);
  REQUIRE(bent.positions.size() == rest.positions.size());
  // Between stations the centre line is a chord: it sags (ds)^2 k / 8 off the arc.
  const double ds = length / (stations - 1), sag = ds * ds * k / 8;
  const Vec3 C = A + n / k;  // the arc's centre of curvature
  double worst = 0.0;
  for (const geometry::Point3& p : bent.positions) {
    const Vec3 q = p.cast<double>() - C;
    const double h = q.dot(b), inPlane = (q - b * h).norm();
    worst = std::max(worst, std::hypot(inPlane - 1 / k, h));  // distance from the arc's circle
  }
  INFO("farthest vertex " << worst << " m from the arc; radius " << r << ", chord sag " << sag);
  CHECK(worst <= r + sag + 1e-7);
  CHECK(worst >= r - sag - 1e-7);  // the section is carried round, not squashed onto the line
  // The tip section sits where the arc ends, at the arc's tangent.
  const Vec3 tip = A + std::sin(k * length) / k * t + (1 - std::cos(k * length)) / k * n;
  double nearestTip = INFINITY;
  for (const geometry::Point3& p : bent.positions) nearestTip = std::min(nearestTip, (p.cast<double>() - tip).norm());
  CHECK(nearestTip <= r + 1e-6);
}

TEST_CASE("drawFigure: an animated frame carries the imported stage rigidly and bends the imported legs", "[parts]") {
  const fact::Mechanism m = testing::threeWires();
  const fact::Analysis a = fact::analyze(m);
  geometry::DrawOptions o;
  // A stage plate in world coordinates at rest, and a leg mesh on every leg.
  o.stageMesh = geometry::disk(Vec3(0, 0, 0.051), Vec3::UnitZ(), 0.032, 0.002, 48);
  for (const fact::Constraint& c : m.constraints)
    o.legMeshes.push_back(geometry::placeLegMesh(geometry::cylinder(Vec3::Zero(), Vec3(0, 0, 0.05), 0.0005, 16), c, 0.0005).mesh);
  // A rotation of 0.2 rad about the z axis through (0.004, -0.003): c + R (q - c).
  const Vec3 c(0.004, -0.003, 0), w(0, 0, 0.2);
  o.stageMotion = fact::Twist(w, -w.cross(c));
  const geometry::Figure f = geometry::drawFigure(m, a, o, geometry::extentOf(m, 0.3));
  const auto part = [&](const std::string& name) -> const geometry::Part& {
    for (const geometry::Part& p : f.parts)
      if (p.name == name) return p;
    FAIL("no part " << name);
    throw;
  };
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.2, Vec3::UnitZ()).toRotationMatrix();
  const geometry::Part& stage = part("stage");
  REQUIRE(stage.mesh.positions.size() == o.stageMesh.positions.size());
  for (std::size_t i = 0; i < stage.mesh.positions.size(); ++i) {
    const Vec3 expected = c + R * (o.stageMesh.positions[i].cast<double>() - c);
    CHECK((stage.mesh.positions[i].cast<double>() - expected).norm() < 1e-6);
  }
  // Each leg: its foot where it was, its head where the stage took the leg's end.
  for (std::size_t i = 0; i < m.constraints.size(); ++i) {
    const fact::Constraint& leg = m.constraints[i];
    const geometry::Part& drawn = part(leg.name);
    const Vec3 head = c + R * (leg.stageEnd - c);
    double nearFoot = INFINITY, nearHead = INFINITY;
    for (const geometry::Point3& p : drawn.mesh.positions) {
      nearFoot = std::min(nearFoot, (p.cast<double>() - leg.groundEnd).norm());
      nearHead = std::min(nearHead, (p.cast<double>() - head).norm());
    }
    CHECK(nearFoot <= 0.0005 + 1e-7);
    CHECK(nearHead <= 0.0005 + 1e-6);
  }
}
