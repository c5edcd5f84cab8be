#include <catch2/catch.hpp>
#include <map>

#include "support/mesh_checks.h"
#include <random>
#include <set>

#include "geometry/figure.h"
#include "support/paper_mechanisms.h"

using fact::Vec3;
using Catch::Matchers::WithinAbs;

namespace {
int count(const geometry::Figure& f, const std::string& prefix) {
  int n = 0;
  for (const auto& p : f.parts) n += p.name.rfind(prefix, 0) == 0;
  return n;
}
}  // namespace

TEST_CASE("mesh primitives are closed and consistently wound", "[mesh]") {
  CHECK(testing::closedAndOriented(geometry::cylinder(Vec3(0, 0, 0), Vec3(0, 0, 1), 0.1)));
  CHECK(testing::closedAndOriented(geometry::cone(Vec3(0, 0, 0), Vec3(1, 1, 1), 0.2)));
  CHECK(testing::closedAndOriented(geometry::box(Vec3(0, 0, 0), Vec3(1, 2, 3))));
  CHECK(testing::closedAndOriented(geometry::arrow(Vec3(0, 0, 0), Vec3(0, 2, 0), 0.05, 0.3)));
  CHECK(geometry::cylinder(Vec3(1, 1, 1), Vec3(1, 1, 1), 0.1).empty());  // zero length: nothing
}

TEST_CASE("clipLine and clipPlane: infinite families cut to the extent box", "[figure]") {
  const geometry::ExtentBox box{Vec3(-1, -1, -1), Vec3(1, 1, 1)};
  Vec3 a, b;
  REQUIRE(geometry::clipLine(Vec3(0, 0, 0.5), Vec3(1, 0, 0), box, a, b));
  CHECK_THAT((b - a).norm(), WithinAbs(2.0, 1e-12));
  CHECK_FALSE(geometry::clipLine(Vec3(0, 0, 3), Vec3(1, 0, 0), box, a, b));
  CHECK(geometry::clipPlane(Vec3(0, 0, 0.25), Vec3(0, 0, 1), box).size() == 4);  // a square
  CHECK(geometry::clipPlane(Vec3(0, 0, 0), Vec3(1, 1, 1), box).size() == 6);     // a hexagon
  CHECK(geometry::clipPlane(Vec3(0, 0, 5), Vec3(0, 0, 1), box).empty());
}

TEST_CASE("drawFigure: Fig. 3's spaces are drawn the paper's way", "[figure][paper]") {
  const fact::Mechanism m = testing::threeWires();
  const fact::Analysis a = fact::analyze(m);
  const geometry::ExtentBox box = geometry::extentOf(m, 0.3);
  geometry::DrawOptions o;
  o.freedomSpace = true;
  o.constraintSpace = true;
  o.afs = true;
  const geometry::Figure f = geometry::drawFigure(m, a, o, box);
  CHECK(count(f, "wire") == 6);                  // three legs and three constraint lines
  CHECK(count(f, "PFS rotation line") == 9);     // a lattice for the box of parallel lines
  CHECK(count(f, "PFS translation") == 6);       // a fan for the disk of translations
  CHECK(count(f, "AFS plane") == 1);             // the translucent plane half way down
  CHECK(count(f, "AFS translation") == 1);       // and the arrow perpendicular to it
  for (const auto& p : f.parts)
    if (p.name == "AFS plane") {
      CHECK(p.look.opacity < 1.0f);
      for (const auto& v : p.mesh.positions) CHECK_THAT(double(v.z()), WithinAbs(0.025, 1e-6));
    }
}

TEST_CASE("drawFigure: a constraint space is drawn with a spread of its own lines beside the legs", "[figure][paper]") {
  // Fig. 6(c): two parallel wires span a plane of parallel constraint lines.
  for (const fact::Mechanism& m : {testing::twoWires(), testing::threeWires(), testing::stewartPlatform()}) {
    const fact::Analysis a = fact::analyze(m);
    geometry::DrawOptions o;
    o.mechanism = false;
    o.constraintSpace = true;
    const geometry::Figure f = geometry::drawFigure(m, a, o, geometry::extentOf(m, 0.3));
    int extra = 0;
    for (const auto& p : f.parts) {
      if (p.name != "constraint space line") continue;
      ++extra;
      CHECK(p.look.opacity < 1.0f);
      // The cylinder's axis: its two end-cap centres are the mean of the farthest-apart ends.
      Vec3 c = Vec3::Zero();
      for (const auto& v : p.mesh.positions) c += v.cast<double>();
      c /= static_cast<double>(p.mesh.positions.size());
      Vec3 far = c;
      for (const auto& v : p.mesh.positions)
        if ((v.cast<double>() - c).norm() > (far - c).norm()) far = v.cast<double>();
      // Every drawn line is a pure force of the mechanism's constraint space (W^T Delta T = 0
      // against the PFS), up to the drawing's radius.
      const Vec3 axis = (far - c).normalized();
      const fact::Wrench w = fact::Wrench::forceAlongLine(c, axis);
      INFO(m.constraints.size() << " legs");
      CHECK(a.constraintSpace.contains(w, 0.05));
    }
    CHECK(extra >= 3);
  }
}

TEST_CASE("drawFigure: every freedom space from 1 to 5 wires gets a drawing", "[figure]") {
  // Lines through special points along special directions reach the degenerate FACT types.
  const std::vector<Vec3> dirs{Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(1, 1, 0), Vec3(0.3, 0.7, 0.2)};
  const std::vector<Vec3> pts{Vec3(0, 0, 0), Vec3(0, 0, 1), Vec3(0, 1, 0), Vec3(1, 1, 1), Vec3(0.2, -0.6, 0.9)};
  std::mt19937 rng(4);
  std::uniform_int_distribution<std::size_t> pick(0, dirs.size() - 1);
  std::set<std::string> types;
  for (int trial = 0; trial < 400; ++trial) {
    fact::Mechanism m;
    const int legs = 1 + trial % 5;
    for (int i = 0; i < legs; ++i) {
      const Vec3 p = pts[pick(rng)], d = dirs[pick(rng)].normalized();
      m.constraints.push_back(testing::wire("c" + std::to_string(i), p - 0.5 * d, p));
    }
    const fact::Analysis a = fact::analyze(m);
    if (a.overConstrained()) continue;
    geometry::DrawOptions o;
    o.mechanism = false;
    o.freedomSpace = true;
    const geometry::Figure f = geometry::drawFigure(m, a, o, geometry::ExtentBox{Vec3(-50, -50, -50), Vec3(50, 50, 50)});  // wide: some axes lie far out
    INFO(a.pfsType.name);
    CHECK(count(f, "PFS") > 0);
    types.insert(a.pfsType.name);
  }
  CHECK(types.size() >= 12);
}
