#pragma once
// A geometrically exact rod: the large-deflection model of one leg (wire or TCA).
//
// Kirchhoff's rod, extensible and unshearable, with large rotations in 3D. The centre
// line p(s) and the material frame R(s) = [d1 d2 d3] (d3 the tangent direction) obey, for
// arc length s of the undeformed rod,
//   p' = R (1 + eps) e3,    R' = R [u]x,    n' = -f,    m' = -p' x n,
// where n(s), m(s) are the force and the moment (about p(s)) that the part of the rod beyond
// s exerts on the part before it, in world axes. The section stiffnesses are the ones the
// linear model uses (Eq. (6)-(8)): EI1, EI2 about d1, d2, GJ about d3, EA along d3.
//
// Actuation inside the rod (a TCA's pressurised chambers) is a force along the tangent at
// an offset in the section. It adds a constant [axial force; moment] in material axes to
// what the elastic walls carry: with n_e = n + F d3 and m_e = m + R tau_a,
//   eps = d3 . n_e / EA,    u = diag(EI1, EI2, GJ)^-1 R^T m_e.
// A free rod whose chamber at +d1 is pressurised therefore lengthens and curves away from
// that chamber, and a rod held straight by its ends carries the chamber force to them.
//
// The rod is clamped at s = 0 and integrated to s = l by classical Runge-Kutta (RK4) on
// uniform segments: a shooting scheme whose tip error falls as (l / segments)^4.

#include <vector>

#include "fact/stiffness.h"

namespace fact {

/// A constant internal actuation of a rod's section, in its material axes (d1, d2, d3).
struct RodActuation {
  double axialForce = 0.0;         ///< N, along d3 through the centre line
  Vec3 moment = Vec3::Zero();      ///< N m, about the centre line

  /// A chamber at material offset `offset` (d3 component ignored) pushing with `force`.
  void addChamber(const Vec3& offset, double force);
  RodActuation operator*(double s) const { return {axialForce * s, moment * s}; }
  RodActuation operator+(const RodActuation& o) const { return {axialForce + o.axialForce, moment + o.moment}; }
  bool isZero() const { return axialForce == 0.0 && moment.isZero(0.0); }
};

/// A straight, prismatic rod at rest, clamped to the ground at `base`.
struct Rod {
  Vec3 base = Vec3::Zero();
  Mat3 frame = Mat3::Identity();  ///< material frame at rest: columns d1, d2, d3 (d3 along the rod)
  double length = 1.0;
  BeamSection section;
  Vec3 weightPerLength = Vec3::Zero();  ///< distributed dead load (N/m), e.g. rho A g
  int segments = 24;                    ///< RK4 steps from base to tip

  /// The rod of a constraint: base at its ground end, d3 along its axis, d1 and d2 as the
  /// linear model's Eq. (3) frame.
  static Rod between(const Vec3& groundEnd, const Vec3& stageEnd, const BeamSection& section, int segments = 24);
  Vec3 tipAtRest() const { return base + length * frame.col(2); }
};

/// One point of a solved rod.
struct RodNode {
  double s = 0.0;   ///< arc length at rest
  Vec3 position;    ///< p(s)
  Mat3 frame;       ///< R(s)
  Vec3 force;       ///< n(s)
  Vec3 moment;      ///< m(s), about p(s)
};

/// Integrates the rod from its clamped base, where the rod exerts force n0 and moment m0
/// (about the base) on the ground, to its tip. `nodes` (optional) receives every segment
/// end, base and tip included. Returns the tip.
RodNode integrateRod(const Rod& rod, const RodActuation& a, const Vec3& n0, const Vec3& m0, std::vector<RodNode>* nodes = nullptr);

/// The tip and its derivatives with respect to (n0, m0): rows are the tip position (3), the
/// tip frame's rotation in world axes (3: dR R^T = [dphi]x), the tip force (3) and the tip
/// moment (3); columns are n0 (3) then m0 (3). Exact for the discrete RK4 map (the rod's
/// variational equations integrated by the same RK4 steps, which is what forward-mode
/// automatic differentiation of those steps computes), so Newton's method on a shooting
/// residual converges quadratically.
struct RodTipJacobian {
  RodNode tip;
  Eigen::Matrix<double, 12, 6> d;
};
RodTipJacobian integrateRodWithJacobian(const Rod& rod, const RodActuation& a, const Vec3& n0, const Vec3& m0);

/// The tip and its derivatives with respect to the actuation, the base wrench held: columns
/// are the actuation's axial force, then its moment's three material components (how the
/// tip moves as a chamber's pressure changes). Rows as RodTipJacobian's.
struct RodTipSensitivity {
  RodNode tip;
  Eigen::Matrix<double, 12, 4> dActuation;
};
RodTipSensitivity integrateRodWithSensitivity(const Rod& rod, const RodActuation& a, const Vec3& n0, const Vec3& m0);

/// The rotation mismatch between two frames as a vector in world axes: zero exactly when
/// they agree, and to first order the rotation vector taking `target` to `actual`.
inline Vec3 frameError(const Mat3& actual, const Mat3& target) {
  const Mat3 A = actual * target.transpose();
  return 0.5 * Vec3(A(2, 1) - A(1, 2), A(0, 2) - A(2, 0), A(1, 0) - A(0, 1));
}

}  // namespace fact
