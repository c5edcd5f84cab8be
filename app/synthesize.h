#pragma once
// `factstudio synthesize`: desired motions in (command line or a motions file), the ranked
// topologies of fact::synthesize out, and the chosen one written as a scene file whose
// views make the Fig. 6 (a)-(e) panel.

#include <string>
#include <utility>
#include <vector>

#include "app/report.h"
#include "app/units.h"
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

Json synthesisJson(const fact::Synthesis& s, const SynthesisRequest& request, const fact::SynthesisCandidate* chosen);
std::string synthesisText(const Json& report);

/// The views of the Fig. 6 panel written into a synthesized scene: name and caption (panel
/// (b) says so when the PFS has no freedom to draw).
std::vector<std::pair<std::string, std::string>> synthesisPanelViews(int pfsDof);

/// `candidate` as a scene file that loadScene accepts: its wires and material, one
/// `solve_twist` actuation per desired motion, and the panel's views.
std::string synthesizedScene(const fact::Synthesis& s, const fact::SynthesisCandidate& candidate, const SynthesisRequest& request);

}  // namespace app
