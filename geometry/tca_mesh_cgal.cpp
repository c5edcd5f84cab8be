// The one translation unit that includes CGAL (corefinement is heavy to compile).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <map>
#include <stdexcept>

#include "fact/stiffness.h"
#include "fact/tca.h"
#include "geometry/tca_mesh.h"

namespace geometry {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

SurfaceMesh toCgal(const TriangleMesh& m) {
  SurfaceMesh out;
  std::vector<SurfaceMesh::Vertex_index> v;
  v.reserve(m.positions.size());
  for (const auto& p : m.positions) v.push_back(out.add_vertex(Kernel::Point_3(p.x(), p.y(), p.z())));
  for (const auto& t : m.triangles) out.add_face(v[t[0]], v[t[1]], v[t[2]]);
  return out;
}

TriangleMesh fromCgal(SurfaceMesh& m) {
  PMP::triangulate_faces(m);
  TriangleMesh out;
  std::vector<std::uint32_t> index(m.number_of_vertices() + m.number_of_removed_vertices(), 0);
  for (auto v : m.vertices()) {
    index[v.idx()] = static_cast<std::uint32_t>(out.positions.size());
    const auto& p = m.point(v);
    out.positions.emplace_back(float(CGAL::to_double(p.x())), float(CGAL::to_double(p.y())), float(CGAL::to_double(p.z())));
  }
  for (auto f : m.faces()) {
    std::array<std::uint32_t, 3> tri{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m))
      if (k < 3) tri[static_cast<std::size_t>(k++)] = index[v.idx()];
    if (k == 3) out.triangles.push_back(tri);
  }
  return out;
}

void subtract(SurfaceMesh& solid, SurfaceMesh tool, const char* what) {
  SurfaceMesh result;
  if (!PMP::corefine_and_compute_difference(solid, tool, result)) throw std::runtime_error(std::string("TCA mesh: CGAL could not cut ") + what);
  solid = std::move(result);
}

// The quarter of the space around a leg of radius R that faces `viewer`, over its whole
// length: a box in the TCA frame, turned by an angle that keeps its faces off the chamber
// and cylinder vertices (coincident vertices make the corefinement degenerate).
TriangleMesh quarterFacing(const fact::Vec3& a, const fact::Vec3& b, double R, const fact::Vec3& viewer) {
  const double l = (b - a).norm();
  const fact::Mat3 frame = fact::chamberFrame((b - a) / l);
  const fact::Vec3 toViewer = frame.transpose() * (viewer - a);
  const double facing = std::atan2(toViewer.y(), toViewer.x());
  const Eigen::AngleAxisd turn(facing - M_PI / 4 + 0.037, fact::Vec3::UnitZ());
  TriangleMesh quarter = box(fact::Vec3(-0.013 * R, -0.017 * R, -0.1 * l), fact::Vec3(1.5 * R, 1.5 * R, 1.1 * l));
  for (auto& p : quarter.positions) p = (a + frame * (turn * p.cast<double>())).cast<float>();
  return quarter;
}

}  // namespace

TriangleMesh cutAway(const TriangleMesh& leg, const fact::Vec3& a, const fact::Vec3& b, const fact::Vec3& viewer) {
  if (leg.empty() || !((b - a).norm() > 0)) return leg;
  const fact::Vec3 t = (b - a).normalized();
  double R = 0.0;
  for (const Point3& p : leg.positions) {
    const fact::Vec3 d = p.cast<double>() - a;
    R = std::max(R, (d - t * d.dot(t)).norm());
  }
  // STL and many exporters repeat each corner per triangle: one vertex per position first,
  // so that a closed solid reads as closed.
  TriangleMesh joined;
  std::map<std::array<float, 3>, std::uint32_t> index;
  std::vector<std::uint32_t> to(leg.positions.size());
  for (std::size_t k = 0; k < leg.positions.size(); ++k) {
    const Point3& p = leg.positions[k];
    const auto [it, fresh] = index.try_emplace({p.x(), p.y(), p.z()}, static_cast<std::uint32_t>(joined.positions.size()));
    if (fresh) joined.positions.push_back(p);
    to[k] = it->second;
  }
  for (const auto& tri : leg.triangles) joined.triangles.push_back({to[tri[0]], to[tri[1]], to[tri[2]]});
  SurfaceMesh solid = toCgal(joined);
  const bool closed = solid.number_of_faces() == joined.triangles.size() && CGAL::is_closed(solid) && !PMP::does_self_intersect(solid);
  if (closed) {
    try {
      SurfaceMesh quarter = toCgal(quarterFacing(a, b, 1.01 * R, viewer)), result;
      if (PMP::corefine_and_compute_difference(solid, quarter, result)) return fromCgal(result);
    } catch (const std::exception&) {
      // A mesh CGAL finds degenerate after all: cut it the simple way below.
    }
  }
  // Not a solid CGAL can cut: leave out the triangles whose centres lie in the quarter.
  const fact::Mat3 frame = fact::chamberFrame(t);
  const fact::Vec3 toViewer = frame.transpose() * (viewer - a);
  const double facing = std::atan2(toViewer.y(), toViewer.x());
  TriangleMesh out;
  out.positions = leg.positions;
  for (const auto& tri : leg.triangles) {
    const fact::Vec3 c = frame.transpose() * ((leg.positions[tri[0]] + leg.positions[tri[1]] + leg.positions[tri[2]]).cast<double>() / 3.0 - a);
    const double off = std::remainder(std::atan2(c.y(), c.x()) - facing, 2.0 * M_PI);
    if (std::abs(off) > M_PI / 4) out.triangles.push_back(tri);
  }
  return out;
}

ChamberLayout ChamberLayout::proportional(double outerDiameter) {
  ChamberLayout c;
  c.diameter = 0.25 * outerDiameter;
  c.radialOffset = 0.25 * outerDiameter;
  return c;
}

TriangleMesh tcaMesh(const fact::Vec3& a, const fact::Vec3& b, double outerDiameter, const ChamberLayout& ch, bool cutaway, const fact::Vec3& viewer,
                     int segments) {
  const double R = 0.5 * outerDiameter, r = 0.5 * ch.diameter;
  if (!(r > 0) || ch.radialOffset + r >= R || ch.radialOffset < r * 1.05)
    throw std::runtime_error("TCA mesh: the chambers must fit inside the outer diameter without touching each other or the axis");
  const fact::Vec3 axis = b - a;
  const double l = axis.norm();
  const fact::Mat3 frame = fact::chamberFrame(axis / l);  // the same frame as the chamber model
  SurfaceMesh solid = toCgal(cylinder(a, b, R, segments));
  for (int k = 0; k < 3; ++k) {
    const double angle = ch.phase + 2.0 * M_PI * k / 3.0;
    const fact::Vec3 offset = ch.radialOffset * (std::cos(angle) * frame.col(0) + std::sin(angle) * frame.col(1));
    const fact::Vec3 from = a + axis * ch.endPlug + offset, to = b - axis * ch.endPlug + offset;
    subtract(solid, toCgal(cylinder(from, to, r, std::max(12, segments / 2))), "a chamber");
  }
  if (cutaway) subtract(solid, toCgal(quarterFacing(a, b, R, viewer)), "the cut-away");
  return fromCgal(solid);
}

double enclosedVolume(const TriangleMesh& m) {
  double six = 0.0;
  for (const auto& t : m.triangles)
    six += m.positions[t[0]].cast<double>().dot(m.positions[t[1]].cast<double>().cross(m.positions[t[2]].cast<double>()));
  return six / 6.0;
}

}  // namespace geometry
