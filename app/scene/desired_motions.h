#pragma once
// The input of synthesis (paper Sec. 4): desired motions from the command line's forms or a
// motions file (docs/synthesis.md), named and with the design's size settled.

#include <string>
#include <utility>
#include <vector>

#include "app/scene/units.h"
#include "fact/synthesis.h"

namespace app {

struct DesiredMotion {
  std::string name;
  std::string description;  ///< "rotation about (1, 0, 0) through (0, 0, 25) mm"
  fact::Twist twist;        ///< SI
};

struct SynthesisRequest {
  UnitSystem units;  ///< lengths of the input and of the written scene
  std::vector<DesiredMotion> motions;
  fact::SynthesisOptions options;
  bool sizeGiven = false;  ///< false: the size follows from where the motions are
};

/// Command-line motion forms (lengths in `u`); UnitError naming the option on bad text.
///   rotation:    "axis=1,0,0;point=0,0,0.025"   (point defaults to the origin)
///   translation: "0,0,1"                        (a direction)
///   screw:       "axis=0,0,1;point=0,0,0;pitch=0.002"   (pitch in length per rad)
DesiredMotion parseRotationOption(const std::string& text, const UnitSystem& u);
DesiredMotion parseTranslationOption(const std::string& text, const UnitSystem& u);
DesiredMotion parseScrewOption(const std::string& text, const UnitSystem& u);
/// `--all`: rotations about x, y and z through the origin and translations along them.
std::vector<DesiredMotion> allSixMotions(const UnitSystem& u);

/// A motions file (see docs/synthesis.md). SceneError with file:line:col and field.
SynthesisRequest loadMotionsFile(const std::string& path);

/// Names the motions "T1 (rotation)"... and, unless the size was given, sizes the design:
/// legs twice as long as the AFS's distance from the origin (so an AFS given relative to a
/// ground at the origin lies half way up them), else 50 mm.
void finishRequest(SynthesisRequest& request);

}  // namespace app
