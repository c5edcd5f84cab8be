#include "fact/point_twist.h"

#include <stdexcept>

namespace fact {

RigidTransform frameFromPoints(const StagePoints& p) {
  const Vec3 a = p[1] - p[0], b = p[2] - p[0];
  const double size = std::max(a.norm(), b.norm());
  const Vec3 normal = a.cross(b);
  if (size == 0.0 || normal.norm() <= 1e-9 * size * size)
    throw std::invalid_argument("the three stage points are collinear or coincide, so they do not fix the stage's orientation");
  const Vec3 x = a.normalized();
  const Vec3 z = normal.normalized();
  const Vec3 y = z.cross(x);
  Mat3 R;
  R << x, y, z;
  return RigidTransform(R, p[0]);
}

RigidTransform stageMotion(const StagePoints& before, const StagePoints& after) {
  return frameFromPoints(after) * frameFromPoints(before).inverse();
}

Twist displacementTwist(const StagePoints& before, const StagePoints& after) {
  const Mat3 R = frameFromPoints(after).rotation() * frameFromPoints(before).rotation().transpose();
  const Vec3 w = rotationLog(R);
  const Vec3 v = (after[0] - before[0]) - w.cross(before[0]);
  return Twist(w, v);
}

Twist finiteScrewTwist(const StagePoints& before, const StagePoints& after) { return log(stageMotion(before, after)); }

}  // namespace fact
