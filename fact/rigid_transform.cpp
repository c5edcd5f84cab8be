#include "fact/rigid_transform.h"

#include <algorithm>
#include <cmath>

namespace fact {

RigidTransform exp(const Twist& t) {
  const Vec3 w = t.angular();
  const Vec3 v = t.linear();
  const double theta = w.norm();
  const Mat3 W = skew(w);
  const Mat3 W2 = W * W;
  // Rodrigues for R, and p = V v with V = I + (1-cos)/th^2 W + (th-sin)/th^3 W^2. The
  // series branches keep both finite and accurate as theta -> 0.
  double a, b, c;
  if (theta < 1e-4) {
    const double t2 = theta * theta;
    a = 1.0 - t2 / 6.0;          // sin(th)/th
    b = 0.5 - t2 / 24.0;         // (1-cos)/th^2
    c = 1.0 / 6.0 - t2 / 120.0;  // (th-sin)/th^3
  } else {
    a = std::sin(theta) / theta;
    b = (1.0 - std::cos(theta)) / (theta * theta);
    c = (theta - std::sin(theta)) / (theta * theta * theta);
  }
  const Mat3 R = Mat3::Identity() + a * W + b * W2;
  const Mat3 V = Mat3::Identity() + b * W + c * W2;
  return RigidTransform(R, V * v);
}

Twist log(const RigidTransform& X) {
  const Vec3 w = rotationLog(X.rotation());
  const double theta = w.norm();
  const Vec3 d = X.translation();
  if (theta < 1e-12) return Twist(Vec3::Zero(), d);
  // Invert p = V v (see exp()): V^-1 = I - W/2 + (1/th^2)(1 - (th/2) cot(th/2)) W^2.
  const Mat3 W = skew(w);
  const double half = 0.5 * theta;
  const double k = (1.0 - half * std::cos(half) / std::sin(half)) / (theta * theta);
  const Mat3 Vinv = Mat3::Identity() - 0.5 * W + k * W * W;
  return Twist(w, Vinv * d);
}

Vec3 rotationLog(const Mat3& R) {
  const double cosTheta = std::clamp((R.trace() - 1.0) / 2.0, -1.0, 1.0);
  const double theta = std::acos(cosTheta);
  const Vec3 skewPart(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));  // 2 sin(th) u
  if (theta < 1e-6) return 0.5 * skewPart;  // sin(th) ~ th
  if (theta < M_PI - 1e-4) return theta / (2.0 * std::sin(theta)) * skewPart;
  // Near pi the skew part vanishes. The symmetric part is exact there:
  // (R + R^T)/2 = cos(th) I + (1 - cos(th)) u u^T; its largest column gives u, and the
  // (small) skew part, where it has one, gives the sign.
  const Mat3 uu = (0.5 * (R + R.transpose()) - cosTheta * Mat3::Identity()) / (1.0 - cosTheta);
  Eigen::Index k;
  uu.diagonal().maxCoeff(&k);
  Vec3 u = uu.col(k).normalized();
  if (u.dot(skewPart) < 0.0) u = -u;
  return theta * u;
}

}  // namespace fact
