#pragma once
// Rigid transforms, monogram style: X_AB maps coordinates in frame B to frame A
// (R_AB rotates B's axes into A's; p_AB is B's origin in A). Each quantity transforms
// by its own rule: points directly, twists by the adjoint, wrenches by the co-adjoint.

#include <Eigen/Geometry>

#include "fact/twist.h"
#include "fact/wrench.h"

namespace fact {

class RigidTransform {
 public:
  RigidTransform() : R_(Mat3::Identity()), p_(Vec3::Zero()) {}
  RigidTransform(const Mat3& rotation, const Vec3& translation) : R_(rotation), p_(translation) {}

  const Mat3& rotation() const { return R_; }
  const Vec3& translation() const { return p_; }

  Vec3 applyToPoint(const Vec3& x) const { return R_ * x + p_; }
  Vec3 applyToVector(const Vec3& x) const { return R_ * x; }
  /// Adjoint: the same physical motion expressed in frame A.
  Twist apply(const Twist& t) const {
    const Vec3 w = R_ * t.angular();
    return Twist(w, R_ * t.linear() + p_.cross(w));
  }
  /// Co-adjoint: the same physical load expressed in frame A.
  Wrench apply(const Wrench& w) const {
    const Vec3 f = R_ * w.force();
    return Wrench(f, R_ * w.moment() + p_.cross(f));
  }

  RigidTransform inverse() const {
    const Mat3 Rt = R_.transpose();
    return RigidTransform(Rt, -(Rt * p_));
  }
  RigidTransform operator*(const RigidTransform& o) const { return RigidTransform(R_ * o.R_, R_ * o.p_ + p_); }

  bool isApprox(const RigidTransform& o, double tol) const {
    return (R_ - o.R_).cwiseAbs().maxCoeff() <= tol && (p_ - o.p_).cwiseAbs().maxCoeff() <= tol;
  }

 private:
  Mat3 R_;
  Vec3 p_;
};

/// Exponential map: the finite rigid motion obtained by screwing along `t` for unit time
/// (rotation |w| about the twist's axis, translation along it by pitch * |w|). For the
/// small twists of the paper it agrees with the first-order motion x -> x + v + w x x.
RigidTransform exp(const Twist& t);

/// Logarithm: the twist whose exp() is `X` (the exact finite screw of the motion, with the
/// rotation angle in [0, pi]).
Twist log(const RigidTransform& X);

/// Rotation vector (axis * angle, angle in [0, pi]) of a rotation matrix, robust near 0
/// and near pi.
Vec3 rotationLog(const Mat3& R);

}  // namespace fact
