#include <catch2/catch.hpp>
#include <map>

#include "support/mesh_checks.h"

#include "geometry/tca_mesh.h"

using fact::Vec3;
using Catch::Matchers::WithinRel;

TEST_CASE("tcaMesh: three chambers cut from the cylinder, volume as computed by hand", "[mesh][tca]") {
  const double D = 0.0135, l = 0.12;
  const geometry::ChamberLayout ch = geometry::ChamberLayout::proportional(D);
  const int n = 40;
  const geometry::TriangleMesh m = geometry::tcaMesh(Vec3(0, 0, 0), Vec3(0, 0, l), D, ch, false, Vec3(1, 0, 0), n);
  CHECK(testing::closedAndOriented(m));
  // Polygonal cylinders: area (n/2) r^2 sin(2 pi / n). Chambers use n/2 sides and stop
  // 5% short of each end.
  const auto area = [](double r, int sides) { return 0.5 * sides * r * r * std::sin(2 * M_PI / sides); };
  const double expected = area(0.5 * D, n) * l - 3 * area(0.5 * ch.diameter, n / 2) * 0.9 * l;
  CHECK_THAT(geometry::enclosedVolume(m), WithinRel(expected, 1e-6));

  const geometry::TriangleMesh cut = geometry::tcaMesh(Vec3(0, 0, 0), Vec3(0, 0, l), D, ch, true, Vec3(1, 0.3, 0.5), n);
  CHECK(testing::closedAndOriented(cut));
  CHECK(geometry::enclosedVolume(cut) < 0.8 * expected);  // a quarter removed
  CHECK(geometry::enclosedVolume(cut) > 0.65 * expected);
}

TEST_CASE("tcaMesh: chambers that do not fit are refused", "[mesh][tca]") {
  geometry::ChamberLayout ch;
  ch.diameter = 0.01;
  ch.radialOffset = 0.01;
  CHECK_THROWS_AS(geometry::tcaMesh(Vec3(0, 0, 0), Vec3(0, 0, 0.1), 0.012, ch, false), std::runtime_error);
}

TEST_CASE("cutAway: an imported leg is opened on the side facing the viewer, as a generated TCA is", "[mesh][tca][parts]") {
  // A closed leg off the origin, split into separate triangles as an STL file has it.
  const Vec3 a(0.04, -0.01, 0.002), b = a + Vec3(0.01, 0.02, 0.11);
  const double R = 0.0067;
  const geometry::TriangleMesh solid = geometry::cylinder(a, b, R, 48);
  geometry::TriangleMesh soup;
  for (const auto& t : solid.triangles) {
    const auto base = static_cast<std::uint32_t>(soup.positions.size());
    for (const std::uint32_t v : t) soup.positions.push_back(solid.positions[v]);
    soup.triangles.push_back({base, base + 1, base + 2});
  }
  const Vec3 viewer = a + Vec3(1, -1, 0.3);
  const geometry::TriangleMesh cut = geometry::cutAway(soup, a, b, viewer);
  // A closed solid: CGAL's difference, closed again, about a quarter of it gone.
  CHECK(testing::closedAndOriented(cut));
  const double ratio = geometry::enclosedVolume(cut) / geometry::enclosedVolume(solid);
  CHECK(ratio > 0.70);
  CHECK(ratio < 0.76);
  // Nothing is left on the viewer's side of the axis, within the cut quarter.
  const Vec3 t = (b - a).normalized(), toViewer = ((viewer - a) - t * t.dot(viewer - a)).normalized();
  for (const auto& p : cut.positions) {
    const Vec3 d = p.cast<double>() - a, across = d - t * t.dot(d);
    if (across.norm() > 0.5 * R) CHECK(across.normalized().dot(toViewer) < std::cos(M_PI / 4) + 0.05);
  }
  // An open shell (no caps) cannot be cut as a solid: the triangles in that quarter go.
  geometry::TriangleMesh shell = soup;
  shell.triangles.erase(std::remove_if(shell.triangles.begin(), shell.triangles.end(), [&](const std::array<std::uint32_t, 3>& tri) {
                          const Vec3 c = (shell.positions[tri[0]] + shell.positions[tri[1]] + shell.positions[tri[2]]).cast<double>() / 3.0;
                          return std::abs(t.dot(c - a)) < 1e-9 || std::abs(t.dot(c - b)) < 1e-9 || (c - a - t * t.dot(c - a)).norm() < 0.9 * R;
                        }),
                        shell.triangles.end());
  const geometry::TriangleMesh opened = geometry::cutAway(shell, a, b, viewer);
  CHECK(opened.triangles.size() < shell.triangles.size());
  CHECK(opened.triangles.size() > shell.triangles.size() / 2);
}
