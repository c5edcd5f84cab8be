#pragma once
// A parallel mechanism: a rigid stage tied to ground by slender constraints (wire
// flexures or TCAs), some of them active. Plain data, read-only to the analysis.

#include <stdexcept>
#include <string>
#include <vector>

#include "fact/stiffness.h"

namespace fact {

enum class ConstraintKind { Wire, Tca };

/// One independent load an active constraint can impart (the paper's j subscript).
struct LoadSpec {
  enum class Kind {
    Axial,   ///< pure force along the constraint's axis, into the stage (Eq. (11), q = 0)
    Force,   ///< force along `direction` through the stage end (+ offset), moment/force ratio q (Eq. (11))
    Moment,  ///< pure moment about `direction` (Eq. (15))
  };
  Kind kind = Kind::Axial;
  Vec3 direction = Vec3::UnitZ();
  double q = 0.0;  ///< moment-to-force ratio (length), Force only
  Vec3 offset = Vec3::Zero();  ///< Force only: the line passes through stageEnd + offset (a TCA chamber)
  std::string label;
};

struct Constraint {
  std::string name;
  ConstraintKind kind = ConstraintKind::Wire;
  Vec3 groundEnd = Vec3::Zero();  ///< clamped end
  Vec3 stageEnd = Vec3::Zero();   ///< attachment to the stage (the paper's L)
  BeamSection section;
  bool active = true;
  std::vector<LoadSpec> loads{LoadSpec{}};  ///< used when active
  double massPerLength = 0.0;  ///< kg/m: self-weight under Mechanism::gravity (large deflection only)

  double length() const { return (stageEnd - groundEnd).norm(); }
  /// n3 of Eq. (3): unit axis from ground into the stage.
  Vec3 axis() const { return (stageEnd - groundEnd).normalized(); }
  /// The constraint line: a unit pure force along the axis through the stage end.
  Wrench constraintLine() const;
  /// The unit wrench of load `j` (Eq. (11) or (15)).
  Wrench loadWrench(std::size_t j) const;
};

struct Mechanism {
  std::string name;
  std::vector<Constraint> constraints;
  /// Where stage rotations and translations are reported (the paper's X'Y'Z' origin).
  Vec3 referencePoint = Vec3::Zero();
  /// Gravity (m/s^2) for the self-weight of the legs and the stage's weight. The linear
  /// model ignores it, as the paper's analysis does; the large-deflection model measures
  /// motions from the robot sagging under it. Zero (the default): no weight.
  Vec3 gravity = Vec3::Zero();
  double stageMass = 0.0;                   ///< kg
  Vec3 stageCentreOfMass = Vec3::Zero();    ///< at rest

  /// A length that sizes the mechanism, used to make tolerances unit-independent.
  double lengthScale() const;
};

/// A mechanism the analysis cannot accept (zero-length leg, non-positive stiffness...).
/// `constraint` indexes the offending constraint, or is npos for the whole mechanism.
class MechanismError : public std::runtime_error {
 public:
  MechanismError(std::size_t constraint, const std::string& what)
      : std::runtime_error(what), constraint_(constraint) {}
  std::size_t constraint() const { return constraint_; }
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

 private:
  std::size_t constraint_;
};

/// Throws MechanismError for the first problem found.
void validate(const Mechanism& m);

}  // namespace fact
