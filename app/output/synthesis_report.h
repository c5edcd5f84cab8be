#pragma once
// `factstudio synthesize`'s report: the desired motions, their AFS and the ranked
// topologies of fact::synthesize, as JSON in the request's units and as text from it.

#include <string>

#include "app/model/unit_json.h"
#include "app/scene/desired_motions.h"
#include "fact/synthesis.h"

namespace app {

Json synthesisJson(const fact::Synthesis& s, const SynthesisRequest& request, const fact::SynthesisCandidate* chosen);
std::string synthesisText(const Json& report);

}  // namespace app
