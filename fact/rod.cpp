#include "fact/rod.h"

#include <algorithm>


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

// rate() and its derivative along C directions at once: the variational equations of the
// rod, δy' = (∂rate/∂y) δy + (∂rate/∂a) δa, written out for each column of δy (what forward
// automatic differentiation of rate() gives, as 3-vectors and 3x3 blocks instead of scalars
// that each carry C derivatives). Columns from `firstActuation` on are the derivatives with
// respect to the actuation itself: its axial force, then its moment's three components.
template <int C>
using Tangent = Eigen::Matrix<double, 18, C>;
template <int C>
void rateWithTangent(const Rod& rod, const RodActuation& a, const State<double>& y, const Tangent<C>& dy, State<double>& d, Tangent<C>& dd,
                     int firstActuation = C) {
  d = rate(rod, a, y);
  const Eigen::Map<const Mat3> R(y.data() + 3);
  const Vec3 n = y.segment<3>(12), m = y.segment<3>(15);
  const double stretch = 1.0 + ((R.transpose() * n).z() + a.axialForce) / rod.section.EA;
  const Vec3 mLocal = R.transpose() * m + a.moment;
  const Vec3 u(mLocal.x() / rod.section.EI1, mLocal.y() / rod.section.EI2, mLocal.z() / rod.section.GJ);
  Mat3 uHat;
  uHat << 0.0, -u.z(), u.y(), u.z(), 0.0, -u.x(), -u.y(), u.x(), 0.0;
  const Vec3 dp = d.segment<3>(0);
  for (int c = 0; c < C; ++c) {
    const double* col = dy.col(c).data();
    const Eigen::Map<const Mat3> dR(col + 3);
    const Vec3 dn(col[12], col[13], col[14]), dm(col[15], col[16], col[17]);
    double dStretch = (dR.col(2).dot(n) + R.col(2).dot(dn)) / rod.section.EA;  // δ(Rᵀn).z
    Vec3 dmLocal = dR.transpose() * m + R.transpose() * dm;
    const int k = c - firstActuation;  // 0: the axial force; 1-3: the moment
    if (k == 0) dStretch += 1.0 / rod.section.EA;
    if (k >= 1) dmLocal[k - 1] += 1.0;
    const Vec3 du(dmLocal.x() / rod.section.EI1, dmLocal.y() / rod.section.EI2, dmLocal.z() / rod.section.GJ);
    Mat3 duHat;
    duHat << 0.0, -du.z(), du.y(), du.z(), 0.0, -du.x(), -du.y(), du.x(), 0.0;
    const Vec3 ddp = dR.col(2) * stretch + R.col(2) * dStretch;
    dd.template block<3, 1>(0, c) = ddp;
    Eigen::Map<Mat3>(dd.col(c).data() + 3) = dR * uHat + R * duHat;
    dd.template block<3, 1>(12, c).setZero();  // the distributed load does not depend on the state
    dd.template block<3, 1>(15, c) = -(ddp.cross(n) + dp.cross(dn));
  }
}

// The tip's derivatives from the integrated tangent: position, rotation in world axes,
// force and moment rows.
template <int C>
Eigen::Matrix<double, 12, C> tipDerivatives(const Tangent<C>& Y, const Mat3& R) {
  Eigen::Matrix<double, 12, C> out;
  for (int c = 0; c < C; ++c) {
    Mat3 dR;
    for (int i = 0; i < 9; ++i) dR.data()[i] = Y(3 + i, c);
    // dR R^T is skew to first order; its axial vector is the world-axes rotation.
    const Mat3 W = dR * R.transpose();
    for (int i = 0; i < 3; ++i) out(i, c) = Y(i, c);
    out.template block<3, 1>(3, c) = 0.5 * Vec3(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1));
    for (int i = 0; i < 3; ++i) out(6 + i, c) = Y(12 + i, c);
    for (int i = 0; i < 3; ++i) out(9 + i, c) = Y(15 + i, c);
  }
  return out;
}

// The state and its derivatives along C directions (those before `firstActuation`: n0 then
// m0; the rest: the actuation), by RK4 on the rod's equations and their variational equations
// together: the value is integrateRod's, bit for bit.
template <int C>
State<double> integrateWithTangent(const Rod& rod, const RodActuation& a, const Vec3& n0, const Vec3& m0, Tangent<C>& Y, int firstActuation) {
  const int steps = std::max(1, rod.segments);
  const double h = rod.length / steps;
  State<double> y = initialState<double>(rod, n0, m0);
  Y.setZero();
  for (int k = 0; k < std::min(6, firstActuation); ++k) Y(12 + k, k) = 1.0;
  State<double> k1, k2, k3, k4;
  Tangent<C> K1, K2, K3, K4;
  for (int k = 0; k < steps; ++k) {
    rateWithTangent<C>(rod, a, y, Y, k1, K1, firstActuation);
    rateWithTangent<C>(rod, a, State<double>(y + (0.5 * h) * k1), Tangent<C>(Y + (0.5 * h) * K1), k2, K2, firstActuation);
    rateWithTangent<C>(rod, a, State<double>(y + (0.5 * h) * k2), Tangent<C>(Y + (0.5 * h) * K2), k3, K3, firstActuation);
    rateWithTangent<C>(rod, a, State<double>(y + h * k3), Tangent<C>(Y + h * K3), k4, K4, firstActuation);
    y = y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    Y = Y + (h / 6.0) * (K1 + 2.0 * K2 + 2.0 * K3 + K4);
  }
  return y;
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
  Tangent<6> Y;
  const State<double> y = integrateWithTangent<6>(rod, a, n0, m0, Y, 6);
  RodTipJacobian out;
  out.tip = nodeOf(y, rod.length);
  out.d = tipDerivatives<6>(Y, out.tip.frame);
  return out;
}

RodTipSensitivity integrateRodWithSensitivity(const Rod& rod, const RodActuation& a, const Vec3& n0, const Vec3& m0) {
  Tangent<4> Y;
  const State<double> y = integrateWithTangent<4>(rod, a, n0, m0, Y, 0);
  RodTipSensitivity out;
  out.tip = nodeOf(y, rod.length);
  out.dActuation = tipDerivatives<4>(Y, out.tip.frame);
  return out;
}

}  // namespace fact
