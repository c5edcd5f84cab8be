#pragma once
// The FACT library as data: one entry per freedom-space type that the classifier names,
// with a realisation (constraint lines that produce it, for types that systems of
// pure-force constraints can have) or basis twists (for those they cannot). Synthesis
// (Sec. 4, step 3) walks this list.

#include <string>
#include <vector>

#include "fact/fact_type.h"

namespace fact {

/// A constraint line: a pure force along `direction` through `point`.
struct ConstraintLine {
  Vec3 point, direction;
  Wrench wrench() const { return Wrench::forceAlongLine(point, direction); }
};

struct LibraryEntry {
  std::string name;                   ///< as classify() names it
  int dof = 0;
  bool buildable = true;              ///< realisable by wires or TCAs (pure-force constraints)
  std::vector<ConstraintLine> lines;  ///< buildable: 6 - dof independent constraint lines
  /// Canonical basis twists of the freedom space in the entry's own frame. Synthesis
  /// (Sec. 4, step 3) positions an entry by a rigid motion and a scale of this frame.
  std::vector<Twist> basis;
  std::string summary;            ///< what the freedom space looks like
  std::string constraintSummary;  ///< what its complementary constraint space looks like
};

/// Every entry, ordered by DOF. Lengths are in units of the entry's own size (about 1).
const std::vector<LibraryEntry>& factLibrary();

/// The entry's freedom space: reciprocal to its lines, or spanned by its basis.
FreedomSpace freedomSpaceOf(const LibraryEntry& e);

/// Pure-force lines inside a constraint space. A combination w(t) = a + t b of its
/// wrenches is a line where its pitch f . tau vanishes, a quadratic in t; `tries` random
/// pairs (a, b), from a fixed seed, give up to 2 lines each.
std::vector<ConstraintLine> linesIn(const ConstraintSpace& space, int tries = 64);

/// How many independent pure-force lines `space` holds. Wires or TCAs can realise the
/// space exactly when this equals its dimension.
int independentLines(const ConstraintSpace& space);

}  // namespace fact
