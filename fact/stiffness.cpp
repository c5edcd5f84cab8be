#include "fact/stiffness.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <limits>
#include <cmath>

namespace fact {

BeamSection BeamSection::roundRod(double d, double E, double G) {
  const double I = std::pow(d, 4) * M_PI / 64.0;  // Eq. (6)
  const double J = std::pow(d, 4) * M_PI / 32.0;  // Eq. (7)
  const double A = d * d * M_PI / 4.0;            // Eq. (8)
  return BeamSection{E * I, E * I, G * J, E * A};
}

std::optional<Twist> Stiffness::solve(const Wrench& w) const {
  // With T = [w; v] and W = [f; tau], K itself is not symmetric; [Delta] K is (it is the
  // Hessian of the elastic energy, since power is W^T [Delta] T). Solve [Delta] K T =
  // [Delta] W by Cholesky. A stage that is free in some direction makes [Delta] K only
  // semi-definite: Cholesky then fails or leaves a pivot L_kk^2 that is negligible next to
  // the diagonal term M_kk it came from. That ratio is unchanged by rescaling rows and
  // columns, so the test does not depend on the length unit.
  Mat6 M;
  M << K_.bottomRows<3>(), K_.topRows<3>();
  Eigen::LLT<Mat6> llt(M);
  if (llt.info() != Eigen::Success) return std::nullopt;
  const Vec6 pivots = llt.matrixLLT().diagonal();
  for (int k = 0; k < 6; ++k)
    if (!(M(k, k) > 0.0) || pivots[k] * pivots[k] <= 1e-12 * M(k, k)) return std::nullopt;
  Vec6 rhs;
  rhs << w.moment(), w.force();
  llt.solveInPlace(rhs);
  return Twist(rhs);
}

double conditionNumber(const Stiffness& K, double s) {
  // [Delta] K is symmetric (the energy's Hessian in [w; v]). In [w; v / s] every entry is
  // an energy, so its eigenvalues compare the stage's directions whatever the units.
  Mat6 M;
  M << K.matrix().bottomRows<3>(), K.matrix().topRows<3>();
  Vec6 d;
  d << Vec3::Ones(), Vec3::Constant(s);
  const Mat6 scaledM = d.asDiagonal() * M * d.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Mat6> eig(0.5 * (scaledM + scaledM.transpose()), Eigen::EigenvaluesOnly);
  const Vec6 ev = eig.eigenvalues().cwiseAbs();
  const double hi = ev.maxCoeff(), lo = ev.minCoeff();
  if (!(hi > 0.0) || !std::isfinite(hi)) return std::numeric_limits<double>::infinity();
  return lo > 0.0 ? hi / lo : std::numeric_limits<double>::infinity();
}

Mat6 wireCompliance(double l, const BeamSection& s) {
  Mat6 S = Mat6::Zero();  // Eq. (5): rows [th1 th2 th3 d1 d2 d3], columns [M1 M2 M3 F1 F2 F3]
  S(0, 0) = l / s.EI1;
  S(0, 4) = -l * l / (2.0 * s.EI1);
  S(1, 1) = l / s.EI2;
  S(1, 3) = l * l / (2.0 * s.EI2);
  S(2, 2) = l / s.GJ;
  S(3, 1) = l * l / (2.0 * s.EI2);
  S(3, 3) = l * l * l / (3.0 * s.EI2);
  S(4, 0) = -l * l / (2.0 * s.EI1);
  S(4, 4) = l * l * l / (3.0 * s.EI1);
  S(5, 5) = l / (s.EA);
  return S;
}

Mat6 wireFrameMatrix(const Vec3& L, const Mat3& n) {
  Mat6 N;  // Eq. (3)
  N.topLeftCorner<3, 3>() = n;
  N.topRightCorner<3, 3>().setZero();
  N.bottomLeftCorner<3, 3>() = skew(L) * n;
  N.bottomRightCorner<3, 3>() = n;
  return N;
}

Mat3 frameAroundAxis(const Vec3& n3) {
  // Any perpendicular pair will do for an axisymmetric section (Sec. 2); pick the seed
  // axis least aligned with n3 so the cross product is well conditioned.
  Eigen::Index k;
  n3.cwiseAbs().minCoeff(&k);
  const Vec3 seed = Vec3::Unit(k);
  const Vec3 n1 = seed.cross(n3).normalized();
  const Vec3 n2 = n3.cross(n1);
  Mat3 n;
  n << n1, n2, n3;
  return n;
}

Stiffness wireStiffness(const Vec3& groundEnd, const Vec3& stageEnd, const BeamSection& s) {
  const Vec3 axis = stageEnd - groundEnd;
  const double l = axis.norm();
  const Mat3 n = frameAroundAxis(axis / l);
  const Vec3 n1 = n.col(0), n2 = n.col(1), n3 = n.col(2);

  // Eq. (2) evaluated block by block instead of as two dense 6x6 products. S^-1 of Eq. (5)
  // in closed form is the clamped-guided beam (4EI/l, 6EI/l^2, 12EI/l^3, GJ/l, EA/l);
  // rotated into world axes at the stage end L it maps [w; d_L] to [F; M]:
  const double b1 = 6.0 * s.EI1 / (l * l), b2 = 6.0 * s.EI2 / (l * l);
  const Mat3 F_w = b1 * n2 * n1.transpose() - b2 * n1 * n2.transpose();
  const Mat3 F_d = (12.0 * s.EI2 / (l * l * l)) * n1 * n1.transpose() + (12.0 * s.EI1 / (l * l * l)) * n2 * n2.transpose() +
                   (s.EA / l) * n3 * n3.transpose();
  const Mat3 M_w = (4.0 * s.EI1 / l) * n1 * n1.transpose() + (4.0 * s.EI2 / l) * n2 * n2.transpose() + (s.GJ / l) * n3 * n3.transpose();
  const Mat3 M_d = b1 * n1 * n2.transpose() - b2 * n2 * n1.transpose();

  // Moving to the origin (the N and N^-1 of Eq. (2)): d_L = v - L x w, tau = M + L x F.
  const Mat3 X = skew(stageEnd);
  const Mat3 Fw = F_w - F_d * X;
  const Mat3 Mw = M_w - M_d * X;
  Mat6 K;
  K.topLeftCorner<3, 3>() = Fw;
  K.topRightCorner<3, 3>() = F_d;
  K.bottomLeftCorner<3, 3>() = Mw + X * Fw;
  K.bottomRightCorner<3, 3>() = M_d + X * F_d;
  return Stiffness(K);
}

}  // namespace fact
