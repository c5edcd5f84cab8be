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
  std::map<SurfaceMesh::Vertex_index, std::uint32_t> index;
  for (const SurfaceMesh::Vertex_index v : hull.vertices()) {
    index[v] = static_cast<std::uint32_t>(out.surface.positions.size());
    const Point& p = hull.point(v);
    out.surface.positions.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
  }
  const Point o = hull.point(*hull.vertices().begin());
  for (const SurfaceMesh::Face_index f : hull.faces()) {
    std::vector<SurfaceMesh::Vertex_index> v;
    for (const SurfaceMesh::Vertex_index u : CGAL::vertices_around_face(hull.halfedge(f), hull)) v.push_back(u);
    // A hull face may be a polygon of coplanar points: fanned from its first vertex.
    for (std::size_t k = 1; k + 1 < v.size(); ++k) {
      out.surface.triangles.push_back({index[v[0]], index[v[k]], index[v[k + 1]]});
      out.volume += CGAL::to_double(CGAL::volume(o, hull.point(v[0]), hull.point(v[k]), hull.point(v[k + 1])));
    }
  }
  out.volume = std::abs(out.volume);
  out.vertices = out.surface.positions.size();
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
  for (auto c = shape.finite_cells_begin(); c != shape.finite_cells_end(); ++c)
    if (shape.classify(c) == Alpha::INTERIOR)
      out.volume += tetraVolume(c->vertex(0)->point(), c->vertex(1)->point(), c->vertex(2)->point(), c->vertex(3)->point());
  // The boundary: each REGULAR facet, seen from its interior cell so that it faces out.
  std::vector<Alpha::Facet> facets;
  shape.get_alpha_shape_facets(std::back_inserter(facets), Alpha::REGULAR);
  std::map<Delaunay::Vertex_handle, std::uint32_t> index;
  const auto vertexOf = [&](Delaunay::Vertex_handle v) {
    const auto [it, added] = index.emplace(v, static_cast<std::uint32_t>(out.surface.positions.size()));
    if (added) out.surface.positions.emplace_back(static_cast<float>(v->point().x()), static_cast<float>(v->point().y()), static_cast<float>(v->point().z()));
    return it->second;
  };
  for (Alpha::Facet f : facets) {
    if (shape.classify(f.first) != Alpha::INTERIOR) f = shape.mirror_facet(f);
    const Delaunay::Cell_handle c = f.first;
    const int i = f.second;
    // The facet opposite vertex i of a positively oriented cell, ordered to face away from it.
    std::array<int, 3> v{(i + 1) & 3, (i + 2) & 3, (i + 3) & 3};
    if (i % 2 == 1) std::swap(v[0], v[1]);
    out.surface.triangles.push_back({vertexOf(c->vertex(v[0])), vertexOf(c->vertex(v[1])), vertexOf(c->vertex(v[2]))});
  }
  out.vertices = out.surface.positions.size();
  return out;
}

}  // namespace geometry
