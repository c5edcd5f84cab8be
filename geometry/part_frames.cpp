#include "geometry/part_frames.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "fact/stiffness.h"
#include "fact/tca.h"

namespace geometry {

using fact::Mat3;
using fact::Vec3;

LegFrame legFrame(const fact::Constraint& leg) {
  const Vec3 axis = leg.stageEnd - leg.groundEnd;
  return {leg.groundEnd, fact::chamberFrame(axis), axis.norm()};
}

TriangleMesh transformed(const TriangleMesh& mesh, const Mat3& rotation, const Vec3& offset) {
  TriangleMesh out = mesh;
  for (Point3& p : out.positions) p = (rotation * p.cast<double>() + offset).cast<float>();
  return out;
}

PlacedLeg placeLegMesh(const TriangleMesh& local, const fact::Constraint& leg, double legRadius, const LengthUnit& unit) {
  PlacedLeg placed;
  const LegFrame f = legFrame(leg);
  if (local.positions.empty() || !(f.length > 0)) return placed;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  double radial = 0.0;
  for (const Point3& p : local.positions) {
    lo = lo.cwiseMin(p.cast<double>()), hi = hi.cwiseMax(p.cast<double>());
    radial = std::max(radial, std::hypot(double(p.x()), double(p.y())));
  }
  const double modelled = hi.z();
  placed.stretch = modelled > 0 ? f.length / modelled : 1.0;
  TriangleMesh stretched = local;
  for (Point3& p : stretched.positions) p.z() = static_cast<float>(p.z() * placed.stretch);
  placed.mesh = transformed(stretched, f.axes, f.origin);

  std::vector<std::string> why;
  const auto len = [&](double metres) { return fmt::format("{:.4g} {}", metres / unit.metres, unit.name); };
  const double centreOff = std::hypot(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()));
  if (!(modelled > 0) || std::abs(lo.z()) > 0.02 * std::abs(modelled))
    why.push_back(fmt::format("it runs from z = {} to {} in the leg frame, where a leg mesh starts at z = 0 (the leg's `from`)", len(lo.z()), len(hi.z())));
  else if (placed.stretch > 2.0 || placed.stretch < 0.5)
    why.push_back(fmt::format("it is {} long and is stretched {:.3g}x to the leg's {}", len(modelled), placed.stretch, len(f.length)));
  if (centreOff > 0.5 * legRadius) why.push_back(fmt::format("its middle is {} off the leg's axis", len(centreOff)));
  else if (radial > 3.0 * legRadius || radial < legRadius / 3.0)
    why.push_back(fmt::format("it reaches {} from the axis, where the leg's radius is {}", len(radial), len(legRadius)));
  for (std::size_t k = 0; k < why.size(); ++k) placed.mismatch += (k ? "; " : "") + why[k];
  return placed;
}

std::vector<fact::RodNode> beamCentreLine(const Vec3& a, const Vec3& b, const Vec3& tipDisplacement, const Vec3& tipRotation, int stations) {
  const Vec3 axis = b - a;
  const double l = axis.norm();
  if (!(l > 0.0) || stations < 2) return {};
  const Vec3 t = axis / l;
  const Mat3 frame = fact::frameAroundAxis(t);
  // Transverse tip displacement and tip slope in each bending direction, and the stretch.
  const Vec3 slope = tipRotation.cross(t);
  const double stretch = tipDisplacement.dot(t);
  const auto centre = [&](double x) {  // x in [0, 1] along the beam
    const double h1 = 3 * x * x - 2 * x * x * x, h2 = l * (x * x * x - x * x);  // Hermite: w(1) = d, w'(1) l = slope l
    Vec3 p = a + t * (x * (l + stretch));
    for (int i = 0; i < 2; ++i) p += frame.col(i) * (h1 * tipDisplacement.dot(frame.col(i)) + h2 * slope.dot(frame.col(i)));
    return p;
  };
  std::vector<fact::RodNode> nodes;
  for (int s = 0; s < stations; ++s) {
    const double x = double(s) / (stations - 1);
    const Vec3 tangent = (centre(std::min(1.0, x + 1e-3)) - centre(std::max(0.0, x - 1e-3))).normalized();
    const Vec3 u = (frame.col(0) - tangent * tangent.dot(frame.col(0))).normalized();
    fact::RodNode n;
    n.s = x * l;
    n.position = centre(x);
    n.frame << u, tangent.cross(u), tangent;
    n.force = n.moment = Vec3::Zero();
    nodes.push_back(n);
  }
  return nodes;
}

TriangleMesh bentAlong(const TriangleMesh& rest, const fact::Constraint& leg, const std::vector<fact::RodNode>& line) {
  if (line.size() < 2) return rest;
  const Vec3 t = (leg.stageEnd - leg.groundEnd).normalized();
  const Mat3 base = line.front().frame.transpose();
  const double s0 = line.front().s, s1 = line.back().s;
  TriangleMesh out = rest;
  for (Point3& q : out.positions) {
    const Vec3 p = q.cast<double>();
    const double s = std::clamp((p - leg.groundEnd).dot(t), s0, s1);
    const Vec3 offset = p - (leg.groundEnd + s * t);
    // The segment holding s, and the frame there: positions linear, rotations slerped.
    const auto next = std::upper_bound(line.begin() + 1, line.end() - 1, s, [](double v, const fact::RodNode& n) { return v < n.s; });
    const fact::RodNode &A = *(next - 1), &B = *next;
    const double w = B.s > A.s ? (s - A.s) / (B.s - A.s) : 0.0;
    const Vec3 centre = (1 - w) * A.position + w * B.position;
    const Mat3 R = Eigen::Quaterniond(A.frame).slerp(w, Eigen::Quaterniond(B.frame)).toRotationMatrix();
    q = (centre + R * (base * offset)).cast<float>();
  }
  return out;
}

}  // namespace geometry
