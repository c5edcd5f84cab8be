// Hulls and alpha shapes of point sets whose volumes are known: a cube, a zonotope (its
// volume by the sum over triples of generators, fact/workspace.h), an L-shaped solid that
// the hull overfills and the alpha shape follows.

#include <catch2/catch.hpp>
#include <random>

#include "fact/workspace.h"
#include "geometry/workspace_shape.h"

using fact::Vec3;

namespace {

// The volume a closed triangle surface encloses, by the divergence theorem: positive when
// its triangles face out.
double signedVolume(const geometry::TriangleMesh& m) {
  double v = 0.0;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d a = m.positions[t[0]].cast<double>(), b = m.positions[t[1]].cast<double>(), c = m.positions[t[2]].cast<double>();
    v += a.dot(b.cross(c)) / 6.0;
  }
  return v;
}

}  // namespace

TEST_CASE("The convex hull of a cube's corners and points inside it is the cube, its triangles facing out") {
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i) pts.emplace_back(1.0 + 2.0 * (i & 1), -0.5 + 2.0 * ((i >> 1) & 1), 3.0 + 2.0 * ((i >> 2) & 1));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 2.0);
  for (int k = 0; k < 500; ++k) pts.emplace_back(1.0 + u(rng), -0.5 + u(rng), 3.0 + u(rng));
  const geometry::WorkspaceShape h = geometry::convexHull(pts);
  CHECK(h.dimension == 3);
  CHECK(h.volume == Approx(8.0).epsilon(1e-12));
  CHECK(h.vertices == 8);
  CHECK(signedVolume(h.surface) == Approx(8.0).epsilon(1e-5));
  CHECK(geometry::hullVertices(pts).size() == 8);
}

TEST_CASE("The hull of a zonotope's vertex sums has the volume of the sum over triples of its generators") {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    const int m = 4 + trial;
    Eigen::Matrix3Xd g(3, m);
    for (int k = 0; k < m; ++k) g.col(k) = Vec3(u(rng), u(rng), u(rng));
    std::vector<Vec3> pts;
    const Vec3 origin(10.0 * u(rng), 10.0 * u(rng), 10.0 * u(rng));  // placed away from 0
    for (int s = 0; s < (1 << m); ++s) {
      Vec3 p = origin;
      for (int k = 0; k < m; ++k)
        if (s & (1 << k)) p += g.col(k);
      pts.push_back(p);
    }
    CHECK(geometry::convexHull(pts).volume == Approx(fact::zonotopeVolume(g)).epsilon(1e-10));
  }
}

TEST_CASE("An alpha shape follows an L-shaped solid that its hull overfills") {
  // Points on a 0.05 grid filling the L: [0,2]x[0,1]x[0,1] and [0,1]x[1,2]x[0,1], volume 3.
  std::vector<Vec3> pts;
  const double s = 0.1;
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j)
      for (int k = 0; k <= 10; ++k) {
        const Vec3 p(i * s, j * s, k * s);
        if (p.y() <= 1.0 + 1e-12 || p.x() <= 1.0 + 1e-12) pts.push_back(p + Vec3(0.3, -0.2, 0.7));
      }
  const geometry::WorkspaceShape hull = geometry::convexHull(pts);
  CHECK(hull.volume == Approx(3.5).epsilon(1e-12));  // the L and the triangle prism it spans
  const geometry::AlphaShape a = geometry::alphaShape(pts);
  CHECK(a.optimal);
  CHECK(a.components == 1);
  CHECK(a.volume == Approx(3.0).epsilon(0.02));
  CHECK(signedVolume(a.surface) == Approx(a.volume).epsilon(1e-4));
  // A given alpha is used as given.
  const geometry::AlphaShape b = geometry::alphaShape(pts, 100.0);
  CHECK_FALSE(b.optimal);
  CHECK(b.volume == Approx(hull.volume).epsilon(1e-9));  // a huge alpha carves nothing: the hull
}

TEST_CASE("Points that span less than a solid have no volume and no surface") {
  std::vector<Vec3> line, plane;
  for (int k = 0; k < 50; ++k) {
    line.emplace_back(0.1 + k * 0.01, 0.2 + k * 0.02, -0.3 + k * 0.005);
    plane.emplace_back(std::cos(k), std::sin(k * 1.7), 0.25);
  }
  CHECK(geometry::spannedDimension(line) == 1);
  CHECK(geometry::spannedDimension(plane) == 2);
  CHECK(geometry::convexHull(plane).volume == 0.0);
  CHECK(geometry::convexHull(plane).surface.empty());
  CHECK(geometry::alphaShape(line).volume == 0.0);
}
