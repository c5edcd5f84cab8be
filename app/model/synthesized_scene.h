#pragma once
// The end of synthesis (paper Sec. 4): the chosen topology written as a scene file, whose
// views make the Fig. 6 (a)-(e) panel.

#include <string>
#include <utility>
#include <vector>

#include "app/scene/desired_motions.h"
#include "fact/synthesis.h"

namespace app {

/// The views of the Fig. 6 panel written into a synthesized scene: name and caption (panel
/// (b) says so when the PFS has no freedom to draw).
std::vector<std::pair<std::string, std::string>> synthesisPanelViews(int pfsDof);

/// `candidate` as a scene file that loadScene accepts: its wires and material, one
/// `solve_twist` actuation per desired motion, and the panel's views.
std::string synthesizedScene(const fact::Synthesis& s, const fact::SynthesisCandidate& candidate, const SynthesisRequest& request);

}  // namespace app
