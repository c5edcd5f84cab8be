#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace render {

namespace {
struct Basis {
  fact::Vec3 forward, right, up;
};
Basis basisOf(const Camera& c) {
  const fact::Vec3 f = (c.target - c.eye).normalized();
  fact::Vec3 r = f.cross(c.up);
  if (r.norm() < 1e-12) r = f.cross(fact::Vec3::UnitX());
  r.normalize();
  return {f, r, r.cross(f)};
}
}  // namespace

RayGenerator::RayGenerator(const Camera& c, int width, int height)
    : eye_(c.eye),
      width_(width),
      height_(height),
      aspect_(static_cast<double>(width) / height),
      halfHeight_(0.5 * c.orthoHeight),
      tanHalf_(std::tan(0.5 * c.fovDegrees * M_PI / 180.0)),
      orthographic_(c.orthographic()) {
  const Basis b = basisOf(c);
  forward_ = b.forward, right_ = b.right, up_ = b.up;
}

Ray RayGenerator::through(double x, double y) const {
  const double sx = (2.0 * x / width_ - 1.0), sy = (1.0 - 2.0 * y / height_);
  if (orthographic_) return {eye_ + right_ * (sx * halfHeight_ * aspect_) + up_ * (sy * halfHeight_), forward_};
  return {eye_, (forward_ + right_ * (sx * tanHalf_ * aspect_) + up_ * (sy * tanHalf_)).normalized()};
}

RayGenerator::Affine RayGenerator::affine() const {
  // through() with sx = 2x/w - 1 and sy = 1 - 2y/h expanded in x and y.
  const fact::Vec3 zero = fact::Vec3::Zero();
  if (orthographic_) {
    const double a = halfHeight_ * aspect_;
    return {eye_ - right_ * a + up_ * halfHeight_, right_ * (2.0 * a / width_), -up_ * (2.0 * halfHeight_ / height_), forward_, zero, zero};
  }
  const double a = tanHalf_ * aspect_;
  return {eye_, zero, zero, forward_ - right_ * a + up_ * tanHalf_, right_ * (2.0 * a / width_), -up_ * (2.0 * tanHalf_ / height_)};
}

Ray Camera::rayThrough(double x, double y, int width, int height) const { return RayGenerator(*this, width, height).through(x, y); }

fact::Vec3 Camera::project(const fact::Vec3& p, int width, int height) const {
  const Basis b = basisOf(*this);
  const fact::Vec3 d = p - eye;
  const double depth = d.dot(b.forward);
  const double aspect = static_cast<double>(width) / height;
  double sx, sy;
  if (orthographic()) {
    const double h = 0.5 * orthoHeight;
    sx = d.dot(b.right) / (h * aspect);
    sy = d.dot(b.up) / h;
  } else {
    const double t = std::tan(0.5 * fovDegrees * M_PI / 180.0);
    sx = d.dot(b.right) / (depth * t * aspect);
    sy = d.dot(b.up) / (depth * t);
  }
  return {0.5 * (sx + 1.0) * width, 0.5 * (1.0 - sy) * height, depth};
}

Camera fitCamera(const Camera& rough, const std::vector<fact::Vec3>& points, int width, int height, double margin, const ImageRegion& region,
                 const std::optional<fact::Vec3>& centre) {
  if (points.empty()) return rough;
  const Basis b = basisOf(rough);
  const double aspect = static_cast<double>(width) / height;
  const double inf = std::numeric_limits<double>::infinity();
  // The region with its margins, in the image's [-1, 1] coordinates (up is +).
  const ImageRegion r = centre ? ImageRegion{} : region;
  const double sx0 = 2 * (r.x0 + margin) - 1, sx1 = 2 * (r.x1 - margin) - 1, sy0 = 1 - 2 * (r.y1 - margin), sy1 = 1 - 2 * (r.y0 + margin);
  if (!(sx1 > sx0 && sy1 > sy0)) return rough;
  // Points in the camera's basis: a across (right), v up, z along the line of sight.
  double aLo = inf, aHi = -inf, vLo = inf, vHi = -inf, zLo = inf, zHi = -inf;
  for (const fact::Vec3& p : points) {
    aLo = std::min(aLo, p.dot(b.right)), aHi = std::max(aHi, p.dot(b.right));
    vLo = std::min(vLo, p.dot(b.up)), vHi = std::max(vHi, p.dot(b.up));
    zLo = std::min(zLo, p.dot(b.forward)), zHi = std::max(zHi, p.dot(b.forward));
  }
  const double size = std::max({aHi - aLo, vHi - vLo, zHi - zLo, 1e-9});
  Camera c = rough;
  if (rough.orthographic()) {
    // Half-heights h: the region spans [s0, s1] h (times the aspect across).
    const double ca = centre ? centre->dot(b.right) : 0.0, cv = centre ? centre->dot(b.up) : 0.0;
    double h = std::max((aHi - aLo) / ((sx1 - sx0) * aspect), (vHi - vLo) / (sy1 - sy0));
    if (centre) h = std::max(std::max(aHi - ca, ca - aLo) / (sx1 * aspect), std::max(vHi - cv, cv - vLo) / sy1);
    h = std::max(h, 1e-9);
    c.orthoHeight = 2 * h;
    const double ea = centre ? ca : 0.5 * (aLo + aHi) - 0.5 * (sx0 + sx1) * h * aspect, ev = centre ? cv : 0.5 * (vLo + vHi) - 0.5 * (sy0 + sy1) * h;
    const double ez = zLo - 0.5 * size;
    c.eye = b.right * ea + b.up * ev + b.forward * ez;
    c.target = centre ? *centre : c.eye + b.forward * (0.5 * (zLo + zHi) - ez);
    return c;
  }
  // A point (a, v, z) lands at image coordinate (a - ea) / (tA (z - ez)) across, which must
  // lie in [sx0, sx1]: with lo = sx0 tA and hi = sx1 tA, ea >= a - hi z + hi ez and
  // ea <= a - lo z + lo ez. Some ea fits all points while
  // ez <= (min(a - lo z) - max(a - hi z)) / (hi - lo), and likewise up the image; the
  // nearest such eye fills the region, and ea is the middle of what it allows.
  const double tV = std::tan(0.5 * rough.fovDegrees * M_PI / 180.0), tA = tV * aspect;
  const double aLoT = sx0 * tA, aHiT = sx1 * tA, vLoT = sy0 * tV, vHiT = sy1 * tV;
  double ez = inf, ea = 0, ev = 0;
  if (centre) {
    ea = centre->dot(b.right), ev = centre->dot(b.up);
    for (const fact::Vec3& p : points)
      ez = std::min({ez, p.dot(b.forward) - std::abs(p.dot(b.right) - ea) / aHiT, p.dot(b.forward) - std::abs(p.dot(b.up) - ev) / vHiT});
  } else {
    double aMax = -inf, aMin = inf, vMax = -inf, vMin = inf;  // max(a - hi z), min(a - lo z), and up the image
    for (const fact::Vec3& p : points) {
      const double a = p.dot(b.right), v = p.dot(b.up), z = p.dot(b.forward);
      aMax = std::max(aMax, a - aHiT * z), aMin = std::min(aMin, a - aLoT * z);
      vMax = std::max(vMax, v - vHiT * z), vMin = std::min(vMin, v - vLoT * z);
    }
    ez = std::min((aMin - aMax) / (aHiT - aLoT), (vMin - vMax) / (vHiT - vLoT));
    ez = std::min(ez, zLo - 0.05 * size);  // never inside the figure
    ea = 0.5 * ((aMax + aHiT * ez) + (aMin + aLoT * ez));
    ev = 0.5 * ((vMax + vHiT * ez) + (vMin + vLoT * ez));
  }
  ez = std::min(ez, zLo - 0.05 * size);
  c.eye = b.right * ea + b.up * ev + b.forward * ez;
  c.target = centre ? *centre : c.eye + b.forward * (0.5 * (zLo + zHi) - ez);
  return c;
}

}  // namespace render
