#include "geometry/mesh.h"

#include "geometry/part_frames.h"

#include <cmath>

#include "fact/stiffness.h"

namespace geometry {

void TriangleMesh::append(const TriangleMesh& other) {
  const auto base = static_cast<std::uint32_t>(positions.size());
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  for (const auto& t : other.triangles) triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

namespace {

Point3 f(const fact::Vec3& v) { return v.cast<float>(); }

// A ring of `segments` points of radius r around `c` in the plane perpendicular to axis.
std::vector<fact::Vec3> ring(const fact::Vec3& c, const fact::Mat3& frame, double r, int segments) {
  std::vector<fact::Vec3> out;
  for (int k = 0; k < segments; ++k) {
    const double a = 2.0 * M_PI * k / segments;
    out.push_back(c + r * (std::cos(a) * frame.col(0) + std::sin(a) * frame.col(1)));
  }
  return out;
}

// A closed frustum between two rings (radius ra at a, rb at b); rb = 0 gives a cone.
TriangleMesh frustum(const fact::Vec3& a, const fact::Vec3& b, double ra, double rb, int segments) {
  TriangleMesh m;
  const fact::Vec3 axis = b - a;
  if (axis.norm() <= 0.0 || segments < 3) return m;
  const fact::Mat3 frame = fact::frameAroundAxis(axis.normalized());
  const auto ringA = ring(a, frame, ra, segments), ringB = ring(b, frame, rb, segments);
  for (const auto& p : ringA) m.positions.push_back(f(p));
  for (const auto& p : ringB) m.positions.push_back(f(p));
  const auto n = static_cast<std::uint32_t>(segments);
  const std::uint32_t ca = 2 * n, cb = 2 * n + 1;
  m.positions.push_back(f(a));
  m.positions.push_back(f(b));
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t k1 = (k + 1) % n;
    m.triangles.push_back({ca, k1, k});  // cap at a faces -axis
    if (rb > 0.0) {
      m.triangles.push_back({k, k1, n + k1});  // side, wound outward
      m.triangles.push_back({k, n + k1, n + k});
      m.triangles.push_back({cb, n + k, n + k1});
    } else {
      m.triangles.push_back({k, k1, cb});  // a cone's sides meet at the apex b
    }
  }
  return m;
}

}  // namespace

TriangleMesh cylinder(const fact::Vec3& a, const fact::Vec3& b, double radius, int segments) {
  return frustum(a, b, radius, radius, segments);
}

TriangleMesh cone(const fact::Vec3& base, const fact::Vec3& apex, double radius, int segments) {
  return frustum(base, apex, radius, 0.0, segments);
}

TriangleMesh arrow(const fact::Vec3& tail, const fact::Vec3& head, double radius, double headLength, int segments) {
  const fact::Vec3 d = head - tail;
  const double len = d.norm();
  if (len <= 0.0) return {};
  const double h = std::min(headLength, 0.5 * len);
  const fact::Vec3 neck = head - d / len * h;
  TriangleMesh m = cylinder(tail, neck, radius, segments);
  m.append(cone(neck, head, 2.5 * radius, segments));
  return m;
}

TriangleMesh tube(const std::vector<fact::Vec3>& centres, const std::vector<fact::Mat3>& sections, double radius, int segments) {
  TriangleMesh m;
  const std::size_t stations = std::min(centres.size(), sections.size());
  if (stations < 2 || segments < 3) return m;
  const auto n = static_cast<std::uint32_t>(segments);
  for (std::size_t s = 0; s < stations; ++s) {
    const fact::Vec3 u = sections[s].col(0), v = sections[s].col(1);
    for (std::uint32_t k = 0; k < n; ++k) {
      const double ang = 2.0 * M_PI * k / n;
      m.positions.push_back(f(centres[s] + radius * (std::cos(ang) * u + std::sin(ang) * v)));
    }
  }
  const auto S = static_cast<std::uint32_t>(stations);
  const std::uint32_t capA = static_cast<std::uint32_t>(m.positions.size());
  m.positions.push_back(f(centres.front()));
  m.positions.push_back(f(centres[stations - 1]));
  for (std::uint32_t s = 0; s + 1 < S; ++s)
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t k1 = (k + 1) % n, i0 = s * n, i1 = (s + 1) * n;
      m.triangles.push_back({i0 + k, i0 + k1, i1 + k1});
      m.triangles.push_back({i0 + k, i1 + k1, i1 + k});
    }
  for (std::uint32_t k = 0; k < n; ++k) {
    m.triangles.push_back({capA, (k + 1) % n, k});
    m.triangles.push_back({capA + 1, (S - 1) * n + k, (S - 1) * n + (k + 1) % n});
  }
  return m;
}

TriangleMesh bentTube(const fact::Vec3& a, const fact::Vec3& b, double radius, const fact::Vec3& tipDisplacement, const fact::Vec3& tipRotation,
                      int stations, int segments) {
  if (segments < 3) return {};
  std::vector<fact::Vec3> centres;
  std::vector<fact::Mat3> sections;
  for (const fact::RodNode& n : beamCentreLine(a, b, tipDisplacement, tipRotation, stations)) {
    centres.push_back(n.position);
    sections.push_back(n.frame);
  }
  return centres.empty() ? TriangleMesh{} : tube(centres, sections, radius, segments);
}

TriangleMesh sphere(const fact::Vec3& c, double radius, int segments) {
  TriangleMesh m;
  const int rings = std::max(3, segments / 2), n = std::max(3, segments);
  m.positions.push_back(f(c + fact::Vec3(0, 0, radius)));  // north pole
  for (int i = 1; i < rings; ++i) {
    const double th = M_PI * i / rings;
    for (int k = 0; k < n; ++k) {
      const double ph = 2.0 * M_PI * k / n;
      m.positions.push_back(f(c + radius * fact::Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th))));
    }
  }
  m.positions.push_back(f(c - fact::Vec3(0, 0, radius)));  // south pole
  const auto N = static_cast<std::uint32_t>(n), south = static_cast<std::uint32_t>(m.positions.size() - 1);
  const auto at = [N](int ring, std::uint32_t k) { return 1 + static_cast<std::uint32_t>(ring) * N + k % N; };
  for (std::uint32_t k = 0; k < N; ++k) m.triangles.push_back({0, at(0, k), at(0, k + 1)});
  for (int i = 0; i + 1 < rings - 1; ++i)
    for (std::uint32_t k = 0; k < N; ++k) {
      m.triangles.push_back({at(i, k), at(i + 1, k), at(i + 1, k + 1)});
      m.triangles.push_back({at(i, k), at(i + 1, k + 1), at(i, k + 1)});
    }
  for (std::uint32_t k = 0; k < N; ++k) m.triangles.push_back({south, at(rings - 2, k + 1), at(rings - 2, k)});
  return m;
}

TriangleMesh box(const fact::Vec3& lo, const fact::Vec3& hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.positions.push_back(Point3(float(i & 1 ? hi.x() : lo.x()), float(i & 2 ? hi.y() : lo.y()), float(i & 4 ? hi.z() : lo.z())));
  // Faces as pairs of triangles, wound outward.
  const std::uint32_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : faces) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

TriangleMesh disk(const fact::Vec3& center, const fact::Vec3& normal, double radius, double thickness, int segments) {
  const fact::Vec3 n = normal.normalized() * (0.5 * thickness);
  return cylinder(center - n, center + n, radius, segments);
}

TriangleMesh polygon(const std::vector<fact::Vec3>& corners) {
  TriangleMesh m;
  for (const auto& c : corners) m.positions.push_back(f(c));
  // One-sided: renderers shade sheets from whichever side the ray arrives.
  for (std::uint32_t k = 1; k + 1 < corners.size(); ++k) m.triangles.push_back({0, k, k + 1});
  return m;
}

}  // namespace geometry
