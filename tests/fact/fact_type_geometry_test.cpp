// The classifier's geometry must be true of the robot it describes, wherever the robot
// stands: every FACT library entry, moved by random rigid motions and scales, reports a
// point, line directions, plane and principal screws whose rotation lines and screws are
// freedoms (reciprocal to every constraint line).

#include <catch2/catch.hpp>
#include <random>

#include "fact/fact_library.h"
#include "fact/fact_type.h"

using namespace fact;

namespace {

Mat3 randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

// The twist is a freedom: reciprocal to every constraint line (to round-off of its size).
bool isFreedom(const Twist& t, const std::vector<Wrench>& lines, double scale) {
  const double size = scaled(t, scale).norm();
  for (const Wrench& w : lines)
    if (std::abs(reciprocalProduct(w, t)) > 1e-7 * size * scaled(w, scale).norm()) return false;
  return true;
}

}  // namespace

TEST_CASE("Every library type, placed anywhere, reports geometry that is made of freedoms", "[fact_type][property]") {
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> u(-1.0, 1.0), logScale(-3.0, 3.0);
  int checked = 0;
  for (const LibraryEntry& e : factLibrary()) {
    if (!e.buildable || e.lines.empty()) continue;
    for (int trial = 0; trial < 50; ++trial) {
      const double scale = std::pow(10.0, logScale(rng));
      const Mat3 R = randomRotation(rng);
      const Vec3 p = scale * Vec3(u(rng), u(rng), u(rng)) * 3.0;
      std::vector<Wrench> lines;
      for (const ConstraintLine& l : e.lines) lines.push_back(Wrench::forceAlongLine(R * (scale * l.point) + p, R * l.direction));
      const double size = scale * 4.0 + p.norm();
      const ConstraintSpace cs = spanOf(lines, size);
      const FreedomSpace pfs = reciprocal(cs);
      const FactType ft = classify(pfs);
      CAPTURE(e.name, trial, scale);
      REQUIRE(ft.name == e.name);
      const auto& g = ft.geometry;
      for (const Vec3& d : g.translationDirections) CHECK(isFreedom(Twist::translation(d), lines, size));
      for (const auto& s : g.principalScrews) CHECK(isFreedom(Twist::screw(s.point, s.direction, s.pitch, 1.0), lines, size));
      if (g.point) {
        // Through the point: the fixed-pitch screws, and rotation lines along every
        // rotation direction that a translation runs along (they take every pitch).
        for (const auto& s : g.principalScrews) CHECK(isFreedom(Twist::screw(*g.point, s.direction, s.pitch, 1.0), lines, size));
        for (const Vec3& t : g.translationDirections) {
          double inSpan = 0.0;  // |projection of t onto the rotation directions|
          for (const Vec3& d : g.rotationDirections) inSpan += d.dot(t) * d.dot(t);
          if (inSpan > 1.0 - 1e-9) CHECK(isFreedom(Twist::rotation(*g.point, t, 1.0), lines, size));
        }
        if (e.name == "3DOF plane of rotation lines") {
          // Any point of the plane would do; the one reported is the foot of the perpendicular
          // from the origin (not round-off in the plane), and every line through it in the
          // plane is a rotation line.
          REQUIRE(g.planeNormal);
          CHECK(g.point->cross(*g.planeNormal).norm() < 1e-9 * size);
          const Vec3 n = *g.planeNormal, a = n.unitOrthogonal(), b = n.cross(a);
          const double turn = u(rng) * M_PI;
          CHECK(isFreedom(Twist::rotation(*g.point, std::cos(turn) * a + std::sin(turn) * b, 1.0), lines, size));
        }
        if (g.lineDirection && g.planeNormal) {
          // A plane of parallel lines (of the fixed pitch): lines through any point of it.
          double pitch = 0.0;
          for (const auto& s : g.principalScrews)
            if (s.direction.cross(*g.lineDirection).norm() < 1e-9) pitch = s.pitch;
          const Vec3 n = *g.planeNormal, a = n.unitOrthogonal(), b = n.cross(a);
          for (int k = 0; k < 3; ++k) {
            const Vec3 q = *g.point + scale * (u(rng) * a + u(rng) * b);
            CHECK(isFreedom(Twist::screw(q, *g.lineDirection, pitch, 1.0), lines, size));
          }
        }
      }
      ++checked;
    }
  }
  CHECK(checked >= 50 * 20);
}

TEST_CASE("Two wires meeting at (10, 20, 30) are a sphere of rotation lines about that point", "[fact_type]") {
  // The example: the point was reported as (0, 0, 30), its projection onto the translation.
  const Vec3 P(10, 20, 30);
  const std::vector<Wrench> lines{Wrench::forceAlongLine(P, Vec3(1, 0, 0)), Wrench::forceAlongLine(P, Vec3(0, 1, 0))};
  const FactType ft = classify(reciprocal(spanOf(lines, 50.0)));
  REQUIRE(ft.name == "4DOF Type 1");
  REQUIRE(ft.geometry.point);
  CHECK((*ft.geometry.point - P).norm() < 1e-9 * P.norm());
}

TEST_CASE("3DOF parallel lines and a cylinder: the plane of the lines is normal to the translation", "[fact_type]") {
  // The library's wires for the type, moved off the origin: the plane holds the parallel
  // rotation lines, so its normal is the translation (not the normal of the rotation directions).
  for (const LibraryEntry& e : factLibrary()) {
    if (e.name != "3DOF parallel lines and a cylinder") continue;
    std::vector<Wrench> lines;
    for (const ConstraintLine& l : e.lines) lines.push_back(Wrench::forceAlongLine(l.point + Vec3(3, -2, 5), l.direction));
    const FactType ft = classify(reciprocal(spanOf(lines, 10.0)));
    REQUIRE(ft.name == e.name);
    REQUIRE(ft.geometry.planeNormal);
    REQUIRE(ft.geometry.translationDirections.size() == 1);
    CHECK(std::abs(ft.geometry.planeNormal->dot(ft.geometry.translationDirections[0])) == Approx(1.0).epsilon(1e-12));
    REQUIRE(ft.geometry.lineDirection);
    CHECK(std::abs(ft.geometry.lineDirection->dot(*ft.geometry.planeNormal)) < 1e-12);
  }
}

TEST_CASE("A plane of rotation lines off by round-off reports the plane's point nearest the origin", "[fact_type]") {
  // Fig. 10's AFS: its lines are exact only to the solve's round-off, which left the point
  // wandering 1e-4 in within the plane from one way of writing the legs to another.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int checked = 0;
  for (const LibraryEntry& e : factLibrary()) {
    if (e.name != "3DOF plane of rotation lines" || !e.buildable) continue;
    for (int trial = 0; trial < 20; ++trial) {
      const Mat3 R = randomRotation(rng);
      const Vec3 p = Vec3(u(rng), u(rng), u(rng)) * 3.0;
      std::vector<Wrench> lines;
      for (const ConstraintLine& l : e.lines) {
        const Vec3 jitter = 1e-9 * Vec3(u(rng), u(rng), u(rng));
        lines.push_back(Wrench::forceAlongLine(R * l.point + p + jitter, (R * l.direction + jitter).normalized()));
      }
      const FactType ft = classify(reciprocal(spanOf(lines, 5.0)));
      REQUIRE(ft.name == e.name);
      REQUIRE(ft.geometry.point);
      REQUIRE(ft.geometry.planeNormal);
      const Vec3 n = *ft.geometry.planeNormal;
      // The plane holds p + R * (the library's plane point); its nearest point to the origin is along n.
      CHECK(ft.geometry.point->cross(n).norm() < 1e-6);
      ++checked;
    }
  }
  CHECK(checked == 20);
}
