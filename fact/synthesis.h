#pragma once
// Synthesis of active-constraint systems (Sec. 4): from the motions a designer wants to
// every wire topology of the FACT library that reaches them, each tuned and ranked.
//
//   Step 2  the AFS is the span of the desired twists; classify() names it.
//   Step 3  every library PFS with n = 6 - m is placed so that PFS + AFS spans all six
//           twists (a placement is a rigid motion and a scale of the entry's lines).
//   Step 4  its constraint space is the reciprocal of the placed PFS.
//   Step 5  m constraint lines from that space (the entry's realisation, plus extra lines
//           drawn from the same space for redundant actuation) become wires.
//   Step 6  the placement, each wire's position along its line, its length and its
//           diameter are tuned (Levenberg-Marquardt) until the system's AFS, computed with
//           Eq. (10)-(14), contains the desired twists; the remaining angle is reported.
//
// Angles between twists are measured in scaled coordinates [w L; v] with L the design size,
// so that they do not depend on the units.

#include <limits>
#include <string>
#include <vector>

#include "fact/fact_library.h"
#include "fact/mechanism.h"

namespace fact {

struct SynthesisOptions {
  double size = 0.05;      ///< L (m): wire length, and the spread of the legs, before tuning
  double youngsModulus = 68e9;  ///< E (Pa); Sec. 4.1 picks 68 GPa
  double shearModulus = 25e9;   ///< G (Pa); Sec. 4.1 picks 25 GPa
  double slenderness = 0.02;    ///< diameter / length before tuning
  int extraConstraints = 0;     ///< lines beyond m: a redundantly actuated system (Step 5)
  double angleTolerance = 1e-4; ///< rad: a candidate is viable when every desired motion is this close to its AFS
};

struct SynthesisCandidate {
  enum class Status {
    Viable,         ///< tuned: its AFS holds every desired motion
    NotReached,     ///< placed and built, but tuning left a desired motion outside the AFS
    CannotActuate,  ///< an active constraint has nothing to act against (a lone wire)
    NoComplement,   ///< wherever it is placed, it shares a twist with the AFS
    NotBuildable,   ///< its constraint space lacks enough pure-force lines for wires
  };
  std::string pfsName;  ///< the library entry
  int dof = 0;          ///< n
  Status status = Status::NotBuildable;
  std::string constraintSpace;     ///< Step 4, in words
  std::vector<std::string> notes;  ///< why it works, or why not
  double complement = 0.0;         ///< smallest singular value of [PFS AFS] (orthonormal, scaled); 0: they overlap
  double residualAngle = std::numeric_limits<double>::infinity();  ///< rad: the worst desired motion
  std::vector<double> motionAngles;  ///< rad: each desired motion to the achieved AFS
  double conditioning = 0.0;  ///< sigma_min / sigma_max of the AFS columns [T_AFS] (scaled)
  double tuning = 0.0;        ///< how far Step 6 moved the layout from the library's (0: not at all)
  Mechanism mechanism;        ///< the tuned system (every wire active); empty when not built
  std::string achievedPfs, achievedAfs;  ///< classify() of the built system's spaces
  bool viable() const { return status == Status::Viable; }
};

struct Synthesis {
  std::vector<Twist> desired;
  double lengthScale = 1.0;  ///< L used for angles and rank decisions
  Vec3 center = Vec3::Zero();  ///< where the layouts are centred (the AFS's own point when it has one)
  FreedomSpace afs;            ///< Step 2
  FactType afsType;
  std::vector<SynthesisCandidate> candidates;  ///< ranked: viable first, best first
  /// Non-empty when no candidate is viable: why the request cannot be met.
  std::string impossible;
  int m() const { return afs.dimension(); }
  const SynthesisCandidate* best() const { return candidates.empty() || !candidates.front().viable() ? nullptr : &candidates.front(); }
};

/// Steps 2-6 for the given desired twists (SI). Throws std::invalid_argument for an empty
/// list, a zero twist or a non-finite value, or bad options.
Synthesis synthesize(const std::vector<Twist>& desired, const SynthesisOptions& options = {});

/// "viable", "not reached", ... for reports.
const char* statusName(SynthesisCandidate::Status s);

/// The largest angle (rad, scaled coordinates) between any of `desired` and the span of
/// `space`; used by Step 6 and by tests that check a synthesized system independently.
double angleToSpace(const std::vector<Twist>& desired, const FreedomSpace& space, double lengthScale);

}  // namespace fact
