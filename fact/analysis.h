#pragma once
// analyze(mechanism) -> Analysis: everything the paper computes about a parallel system of
// (active) constraints, from a read-only description. No caches inside the mechanism.
//
// fact/ is the paper's mathematics, on Eigen alone, with no I/O.
// May include: nothing else

#include "fact/actuation.h"
#include "fact/fact_type.h"

namespace fact {

struct Analysis {
  double lengthScale = 1.0;
  std::vector<Stiffness> constraintStiffness;  ///< K_(i), Eq. (2)
  Stiffness stiffness;                         ///< K_TW, Eq. (9)

  ConstraintSpace constraintSpace;  ///< span of the constraint lines
  Redundancy redundancy;            ///< constraints that add nothing (over-constraint)
  FreedomSpace pfs;                 ///< passive freedom space: twists reciprocal to the constraint lines
  FactType pfsType;

  ActiveFreedomSpace afs;
  FactType afsType;

  int dof() const { return pfs.dimension(); }                           ///< n
  int independentConstraints() const { return constraintSpace.dimension(); }  ///< m = 6 - n, Eq. (1)
  bool overConstrained() const { return !redundancy.redundant.empty(); }
  /// The stage keeps passive freedoms (n > 0).
  bool underConstrained() const { return dof() > 0; }
};

/// The system stiffness K_TW and each K_(i). Validates the mechanism (MechanismError).
Stiffness systemStiffness(const Mechanism& m, std::vector<Stiffness>* perConstraint = nullptr);

/// The passive freedom space: every twist reciprocal to the constraint lines.
FreedomSpace passiveFreedomSpace(const Mechanism& m);

/// The full analysis. Throws MechanismError for an invalid mechanism.
Analysis analyze(const Mechanism& m);

}  // namespace fact
