#pragma once
// Triangle meshes for figures, and the primitive solids the figures are made of.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "fact/types.h"

namespace geometry {

using Point3 = Eigen::Vector3f;

struct TriangleMesh {
  std::vector<Point3> positions;
  std::vector<std::array<std::uint32_t, 3>> triangles;

  bool empty() const { return triangles.empty(); }
  /// Appends `other`'s triangles.
  void append(const TriangleMesh& other);
};

/// A closed cylinder of `radius` from `a` to `b` with `segments` sides (empty if a == b).
TriangleMesh cylinder(const fact::Vec3& a, const fact::Vec3& b, double radius, int segments = 16);
/// A closed cone with its base disk at `base` and its apex at `apex`.
TriangleMesh cone(const fact::Vec3& base, const fact::Vec3& apex, double radius, int segments = 16);
/// An arrow from `tail` to `head`: a shaft and a cone of length `headLength`.
TriangleMesh arrow(const fact::Vec3& tail, const fact::Vec3& head, double radius, double headLength, int segments = 16);
/// A tube of `radius` clamped at `a` (along b - a there) whose far end has moved by
/// `tipDisplacement` and turned by the small rotation `tipRotation`: the centreline follows
/// the cubic Hermite beam shape functions that match both at the tip (small motions).
/// A closed tube through `centres`, its section at each spanned by the first two columns
/// of `sections` (a rod's material frames, say).
TriangleMesh tube(const std::vector<fact::Vec3>& centres, const std::vector<fact::Mat3>& sections, double radius, int segments = 16);
TriangleMesh bentTube(const fact::Vec3& a, const fact::Vec3& b, double radius, const fact::Vec3& tipDisplacement, const fact::Vec3& tipRotation,
                      int stations = 20, int segments = 16);
/// A closed UV sphere.
TriangleMesh sphere(const fact::Vec3& center, double radius, int segments = 16);
/// An axis-aligned box.
TriangleMesh box(const fact::Vec3& lower, const fact::Vec3& upper);
/// A flat closed disk (a thin cylinder) centred at `center` with normal `normal`.
TriangleMesh disk(const fact::Vec3& center, const fact::Vec3& normal, double radius, double thickness, int segments = 48);
/// A polygon with corners `corners` (in order, planar, convex), as a thin sheet.
TriangleMesh polygon(const std::vector<fact::Vec3>& corners);

}  // namespace geometry
