// The second translation unit that includes CGAL: hulls and alpha shapes (Delaunay), kept
// apart from the corefinement of tca_mesh_cgal.cpp so that each compiles alone.
#include <CGAL/Alpha_shape_3.h>
#include <CGAL/Alpha_shape_cell_base_3.h>
#include <CGAL/Alpha_shape_vertex_base_3.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <Eigen/SVD>
#include <iterator>
#include <algorithm>
#include <array>
#include <map>

#include "geometry/workspace_shape.h"

namespace geometry {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
using Vb = CGAL::Alpha_shape_vertex_base_3<Kernel>;
using Fb = CGAL::Alpha_shape_cell_base_3<Kernel>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Fb>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, Tds, CGAL::Fast_location>;
using Alpha = CGAL::Alpha_shape_3<Delaunay>;

std::vector<Point> toCgal(const std::vector<fact::Vec3>& points) {
  std::vector<Point> out;
  out.reserve(points.size());
  for (const fact::Vec3& p : points) out.emplace_back(p.x(), p.y(), p.z());
  return out;
}

double tetraVolume(const Point& a, const Point& b, const Point& c, const Point& d) {
  return std::abs(CGAL::to_double(CGAL::volume(a, b, c, d)));
}

using Triangle = std::array<Point, 3>;

// A surface and its volume that do not depend on the order CGAL hands out its faces (which
// follows where its cells sit in memory, so it changes from run to run): each triangle turned
// to start at its least point (lexicographic), the triangles sorted, the volume summed in
// that order about the least point of all, the vertices numbered as they first appear.
void canonicalSurface(std::vector<Triangle> triangles, WorkspaceShape& out, bool volumeFromSurface) {
  const auto less = [](const Point& a, const Point& b) { return CGAL::compare_xyz(a, b) == CGAL::SMALLER; };
  for (Triangle& t : triangles) {
    const int k = less(t[1], t[0]) ? (less(t[2], t[1]) ? 2 : 1) : (less(t[2], t[0]) ? 2 : 0);
    std::rotate(t.begin(), t.begin() + k, t.end());
  }
  std::sort(triangles.begin(), triangles.end(), [&](const Triangle& a, const Triangle& b) {
    for (int i = 0; i < 3; ++i) {
      if (less(a[i], b[i])) return true;
      if (less(b[i], a[i])) return false;
    }
    return false;
  });
  std::map<Point, std::uint32_t, decltype(less)> index(less);
  double volume = 0.0;
  for (const Triangle& t : triangles) {
    std::array<std::uint32_t, 3> tri{};
    for (int i = 0; i < 3; ++i) {
      const auto [it, added] = index.emplace(t[i], static_cast<std::uint32_t>(out.surface.positions.size()));
      if (added) out.surface.positions.emplace_back(static_cast<float>(t[i].x()), static_cast<float>(t[i].y()), static_cast<float>(t[i].z()));
      tri[i] = it->second;
    }
    out.surface.triangles.push_back(tri);
    if (volumeFromSurface) volume += CGAL::to_double(CGAL::volume(triangles.front()[0], t[0], t[1], t[2]));
  }
  if (volumeFromSurface) out.volume = std::abs(volume);
  out.vertices = out.surface.positions.size();
}

}  // namespace

int spannedDimension(const std::vector<fact::Vec3>& points, double tolerance) {
  if (points.empty()) return 0;
  fact::Vec3 mean = fact::Vec3::Zero();
  for (const fact::Vec3& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  double extent = 0.0;
  for (const fact::Vec3& p : points) {
    scatter += (p - mean) * (p - mean).transpose();
    extent = std::max(extent, (p - mean).norm());
  }
  if (!(extent > 0.0)) return 0;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(scatter / static_cast<double>(points.size()));
  int d = 0;
  for (int k = 0; k < 3; ++k) d += std::sqrt(svd.singularValues()[k]) > tolerance * extent;
  return d;
}

WorkspaceShape convexHull(const std::vector<fact::Vec3>& points) {
  WorkspaceShape out;
  out.dimension = spannedDimension(points);
  if (out.dimension < 3) return out;
  const std::vector<Point> pts = toCgal(points);
  SurfaceMesh hull;
  CGAL::convex_hull_3(pts.begin(), pts.end(), hull);
  std::vector<Triangle> triangles;
  for (const SurfaceMesh::Face_index f : hull.faces()) {
    std::vector<Point> v;
    for (const SurfaceMesh::Vertex_index u : CGAL::vertices_around_face(hull.halfedge(f), hull)) v.push_back(hull.point(u));
    // A hull face may be a polygon of coplanar points: fanned from its least vertex.
    const auto first = std::min_element(v.begin(), v.end(), [](const Point& a, const Point& b) { return CGAL::compare_xyz(a, b) == CGAL::SMALLER; });
    std::rotate(v.begin(), first, v.end());
    for (std::size_t k = 1; k + 1 < v.size(); ++k) triangles.push_back({v[0], v[k], v[k + 1]});
  }
  canonicalSurface(std::move(triangles), out, true);
  return out;
}

std::vector<fact::Vec3> hullVertices(const std::vector<fact::Vec3>& points) {
  if (spannedDimension(points) < 3) return points;
  const std::vector<Point> pts = toCgal(points);
  std::vector<Point> extreme;
  CGAL::extreme_points_3(pts, std::back_inserter(extreme));
  std::vector<fact::Vec3> out;
  out.reserve(extreme.size());
  for (const Point& p : extreme) out.emplace_back(p.x(), p.y(), p.z());
  return out;
}

AlphaShape alphaShape(const std::vector<fact::Vec3>& points, std::optional<double> alpha) {
  AlphaShape out;
  out.dimension = spannedDimension(points);
  if (out.dimension < 3) return out;
  const std::vector<Point> pts = toCgal(points);
  Alpha shape(pts.begin(), pts.end(), 0, Alpha::REGULARIZED);
  if (alpha) {
    out.alpha = *alpha;
  } else {
    out.optimal = true;
    const auto it = shape.find_optimal_alpha(1);
    out.alpha = it == shape.alpha_end() ? 0.0 : CGAL::to_double(*it);
  }
  shape.set_alpha(out.alpha);
  out.components = shape.number_of_solid_components(out.alpha);
  // The interior cells' volumes summed smallest first: the same sum whatever order the
  // triangulation keeps its cells in.
  std::vector<double> cells;
  for (auto c = shape.finite_cells_begin(); c != shape.finite_cells_end(); ++c)
    if (shape.classify(c) == Alpha::INTERIOR) cells.push_back(tetraVolume(c->vertex(0)->point(), c->vertex(1)->point(), c->vertex(2)->point(), c->vertex(3)->point()));
  std::sort(cells.begin(), cells.end());
  for (double v : cells) out.volume += v;
  // The boundary: each REGULAR facet, seen from its interior cell so that it faces out.
  std::vector<Alpha::Facet> facets;
  shape.get_alpha_shape_facets(std::back_inserter(facets), Alpha::REGULAR);
  std::vector<Triangle> triangles;
  for (Alpha::Facet f : facets) {
    if (shape.classify(f.first) != Alpha::INTERIOR) f = shape.mirror_facet(f);
    const Delaunay::Cell_handle c = f.first;
    const int i = f.second;
    // The facet opposite vertex i of a positively oriented cell, ordered to face away from it.
    std::array<int, 3> v{(i + 1) & 3, (i + 2) & 3, (i + 3) & 3};
    if (i % 2 == 1) std::swap(v[0], v[1]);
    triangles.push_back({c->vertex(v[0])->point(), c->vertex(v[1])->point(), c->vertex(v[2])->point()});
  }
  canonicalSurface(std::move(triangles), out, false);
  return out;
}

}  // namespace geometry
