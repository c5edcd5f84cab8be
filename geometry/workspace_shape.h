#pragma once
// The shape of a sampled position workspace, by CGAL: its convex hull, and an alpha shape
// that follows a workspace that is not convex (the volume the hull spans but no sample
// reaches is left out). Both are closed triangle meshes, outward facing, with their volumes.

#include <optional>
#include <vector>

#include "fact/types.h"
#include "geometry/mesh.h"

namespace geometry {

struct WorkspaceShape {
  TriangleMesh surface;  ///< empty when the points span less than a solid
  double volume = 0.0;
  std::size_t vertices = 0;  ///< of `surface`
  /// How many dimensions the points span (0-3); below 3 the volume is 0 and there is no
  /// surface (one chamber swept traces a curve).
  int dimension = 0;
};

/// The convex hull of `points`.
WorkspaceShape convexHull(const std::vector<fact::Vec3>& points);

struct AlphaShape : WorkspaceShape {
  /// The alpha used, as CGAL takes it: the squared radius of the empty balls that carve the
  /// shape out of the Delaunay triangulation (the points' units, squared).
  double alpha = 0.0;
  /// `alpha` was the smallest one for which the shape is one solid holding every point
  /// (CGAL's optimal alpha for one component), not one given.
  bool optimal = false;
  std::size_t components = 0;  ///< solid components at `alpha`
};

/// The regularized alpha shape of `points` at `alpha` (squared radius), or at the smallest
/// alpha that makes it one solid component when none is given.
AlphaShape alphaShape(const std::vector<fact::Vec3>& points, std::optional<double> alpha = std::nullopt);

/// The vertices of the convex hull of `points` (all of them when they span less than a solid).
std::vector<fact::Vec3> hullVertices(const std::vector<fact::Vec3>& points);

/// How many dimensions `points` span: their spread along each principal axis against
/// `tolerance` times their extent (a spread from rounding alone is ~1e-8 of it).
int spannedDimension(const std::vector<fact::Vec3>& points, double tolerance = 1e-6);

}  // namespace geometry
