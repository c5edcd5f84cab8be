#include "fact/rod.h"

#include <unsupported/Eigen/AutoDiff>

namespace fact {

void RodActuation::addChamber(const Vec3& offset, double force) {
  axialForce += force;
  moment += Vec3(offset.x(), offset.y(), 0.0).cross(Vec3(0.0, 0.0, force));
}

Rod Rod::between(const Vec3& groundEnd, const Vec3& stageEnd, const BeamSection& section, int segments) {
  Rod r;
  r.base = groundEnd;
  r.length = (stageEnd - groundEnd).norm();
  r.frame = frameAroundAxis((stageEnd - groundEnd) / r.length);
  r.section = section;
  r.segments = segments;
  return r;
}

namespace {

// The rod's state packed as one vector: p (0-2), R column-major (3-11), n (12-14), m (15-17).
template <class T>
using State = Eigen::Matrix<T, 18, 1>;
template <class T>
using V3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using M3 = Eigen::Matrix<T, 3, 3>;

template <class T>
State<T> rate(const Rod& rod, const RodActuation& a, const State<T>& y) {
  const Eigen::Map<const M3<T>> R(y.data() + 3);
  const V3<T> n = y.template segment<3>(12);
  // Elastic parts of the section's resultants (the constitutive law sees only those).
  const V3<T> nLocal = R.transpose() * n;
  const V3<T> mLocal = R.transpose() * y.template segment<3>(15) + a.moment.template cast<T>();
  const T stretch = T(1.0) + (nLocal.z() + T(a.axialForce)) / T(rod.section.EA);
  const V3<T> u(mLocal.x() / T(rod.section.EI1), mLocal.y() / T(rod.section.EI2), mLocal.z() / T(rod.section.GJ));
  M3<T> uHat;
  uHat << T(0.0), -u.z(), u.y(), u.z(), T(0.0), -u.x(), -u.y(), u.x(), T(0.0);
  State<T> d;
  const V3<T> dp = R.col(2) * stretch;
  d.template segment<3>(0) = dp;
  Eigen::Map<M3<T>>(d.data() + 3) = R * uHat;
  d.template segment<3>(12) = -rod.weightPerLength.template cast<T>();
  d.template segment<3>(15) = -dp.cross(n);
  return d;
}

template <class T>
State<T> initialState(const Rod& rod, const V3<T>& n0, const V3<T>& m0) {
  State<T> y;
  y.template segment<3>(0) = rod.base.template cast<T>();
  Eigen::Map<M3<T>>(y.data() + 3) = rod.frame.template cast<T>();
  y.template segment<3>(12) = n0;
  y.template segment<3>(15) = m0;
  return y;
}

template <class T>
State<T> rk4Step(const Rod& rod, const RodActuation& a, const State<T>& y, double h) {
  const State<T> k1 = rate(rod, a, y);
  const State<T> k2 = rate(rod, a, State<T>(y + (0.5 * h) * k1));
  const State<T> k3 = rate(rod, a, State<T>(y + (0.5 * h) * k2));
  const State<T> k4 = rate(rod, a, State<T>(y + h * k3));
  return y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

RodNode nodeOf(const State<double>& y, double s) {
  RodNode node;
  node.s = s;
  node.position = y.segment<3>(0);
  node.frame = Eigen::Map<const Mat3>(y.data() + 3);
  node.force = y.segment<3>(12);
  node.moment = y.segment<3>(15);
  return node;
}

}  // namespace

RodNode integrateRod(const Rod& rod, const RodActuation& a, const Vec3& n0, const Vec3& m0, std::vector<RodNode>* nodes) {
  const int steps = std::max(1, rod.segments);
  const double h = rod.length / steps;
  State<double> y = initialState<double>(rod, n0, m0);
  if (nodes) {
    nodes->clear();
    nodes->reserve(static_cast<std::size_t>(steps) + 1);
    nodes->push_back(nodeOf(y, 0.0));
  }
  for (int k = 0; k < steps; ++k) {
    y = rk4Step(rod, a, y, h);
    if (nodes) nodes->push_back(nodeOf(y, h * (k + 1)));
  }
  return nodeOf(y, rod.length);
}

RodTipJacobian integrateRodWithJacobian(const Rod& rod, const RodActuation& a, const Vec3& n0, const Vec3& m0) {
  using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, 6, 1>>;
  V3<Ad> n, m;
  for (int k = 0; k < 3; ++k) {
    n[k] = Ad(n0[k], 6, k);
    m[k] = Ad(m0[k], 6, 3 + k);
  }
  const int steps = std::max(1, rod.segments);
  const double h = rod.length / steps;
  State<Ad> y = initialState<Ad>(rod, n, m);
  for (int k = 0; k < steps; ++k) y = rk4Step(rod, a, y, h);

  RodTipJacobian out;
  State<double> value;
  for (int i = 0; i < 18; ++i) value[i] = y[i].value();
  out.tip = nodeOf(value, rod.length);
  const Mat3 R = out.tip.frame;
  for (int c = 0; c < 6; ++c) {
    Mat3 dR;
    for (int i = 0; i < 9; ++i) dR.data()[i] = y[3 + i].derivatives()[c];
    // dR R^T is skew to first order; its axial vector is the world-axes rotation.
    const Mat3 W = dR * R.transpose();
    for (int i = 0; i < 3; ++i) out.d(i, c) = y[i].derivatives()[c];
    out.d.block<3, 1>(3, c) = 0.5 * Vec3(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1));
    for (int i = 0; i < 3; ++i) out.d(6 + i, c) = y[12 + i].derivatives()[c];
    for (int i = 0; i < 3; ++i) out.d(9 + i, c) = y[15 + i].derivatives()[c];
  }
  return out;
}

}  // namespace fact
