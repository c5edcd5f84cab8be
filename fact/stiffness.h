#pragma once
// Twist-wrench stiffness (Sec. 2, Eq. (2)-(9)): a typed map from a small stage twist to
// the wrench the constraints exert back, W = K T.

#include <optional>

#include "fact/twist.h"
#include "fact/wrench.h"

namespace fact {

/// Cross-section stiffness of a slender prismatic constraint (Euler-Bernoulli).
struct BeamSection {
  double EI1 = 0.0;  ///< bending stiffness about n1 (N m^2)
  double EI2 = 0.0;  ///< bending stiffness about n2 (N m^2)
  double GJ = 0.0;   ///< torsional stiffness about n3 (N m^2)
  double EA = 0.0;   ///< axial stiffness (N)

  /// Eq. (6)-(8): a round solid rod of diameter d (m), Young's modulus E and shear
  /// modulus G (Pa). The paper models a TCA the same way, as a solid cylinder (Sec. 5.3).
  static BeamSection roundRod(double diameter, double E, double G);
};

class Stiffness {
 public:
  Stiffness() : K_(Mat6::Zero()) {}
  explicit Stiffness(const Mat6& K) : K_(K) {}

  Wrench operator*(const Twist& t) const { return Wrench(Vec6(K_ * t.vector())); }
  Stiffness operator+(const Stiffness& o) const { return Stiffness(Mat6(K_ + o.K_)); }
  Stiffness operator-(const Stiffness& o) const { return Stiffness(Mat6(K_ - o.K_)); }
  Stiffness& operator+=(const Stiffness& o) {
    K_ += o.K_;
    return *this;
  }
  const Mat6& matrix() const { return K_; }

  /// The twist T with K T = W, or nothing when K is singular (the stage is free in some
  /// direction, e.g. when no other constraint holds it). The singularity test does not
  /// depend on the units.
  std::optional<Twist> solve(const Wrench& w) const;

 private:
  Mat6 K_;
};

/// The condition number of K in scaled coordinates (twists [w; v / s], s = `lengthScale`,
/// where the elastic energy's Hessian has one unit throughout): the ratio of the stiffest to the softest direction of the stage, the
/// same in any units. Infinite for a stage free in some direction. Past about 1e12 the
/// solves lose most of their digits.
double conditionNumber(const Stiffness& K, double lengthScale);
inline constexpr double kIllConditioned = 1e12;

/// Eq. (2)-(5) with the compliance inverted, K = N Delta S^-1 N^-1 (see the reference
/// notes: S maps a local [moment; force] to a local [rotation; translation]). The beam is
/// clamped at `groundEnd`; `stageEnd` is where it attaches to the stage (the paper's L)
/// and n3 points from ground to stage. Precondition: the ends are distinct.
Stiffness wireStiffness(const Vec3& groundEnd, const Vec3& stageEnd, const BeamSection& section);

/// Eq. (5) as printed: the local compliance S of a beam of length l.
Mat6 wireCompliance(double length, const BeamSection& section);

/// Eq. (3): [N] for the local frame (n1, n2, n3) at the stage attachment point L.
Mat6 wireFrameMatrix(const Vec3& L, const Mat3& frame);

/// A right-handed orthonormal frame whose third column is the unit vector `n3`.
Mat3 frameAroundAxis(const Vec3& n3);

}  // namespace fact
