#pragma once
// Reports: the analysis as one JSON document in the scene's units, and the readable text
// report rendered from that same document (so the two can never disagree).
//
// app/output/ writes results out: reports (JSON, text, CSV), figures, render jobs,
// animations, glTF export and the gallery.
// May include: fact, geometry, render, app/scene, app/model

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "app/model/motions.h"
#include "app/model/unit_json.h"
#include "app/scene/scene.h"
#include "fact/analysis.h"

namespace app {

/// The version of the JSON reports' layout (analyze, loads, points-twist, synthesize),
/// written into each as `schema_version`; docs/schema/ holds their JSON Schemas. It goes up
/// when a field is renamed, removed or changes meaning; new fields do not change it.
constexpr int kReportSchemaVersion = 1;

/// One motion as JSON in the scene's units: Eq. (17) decomposition, X'Y'Z' rotation and
/// translation at the reference point (Table 2's rows), its loads, and beside them the
/// large-deflection solution and the difference from a measured motion, where there are.
Json motionJson(const Motion& m, const SceneMotions& all, const Scene& scene, double lengthScale);

/// The whole analysis, with the motions computed by the scene's model.
Json analysisJson(const Scene& scene, const fact::Analysis& a);
Json analysisJson(const Scene& scene, const fact::Analysis& a, const SceneMotions& motions);
std::string analysisText(const Json& report);

Json loadsJson(const Scene& scene, const fact::Analysis& a, const fact::Twist& desired, const fact::LoadSolution& s);
std::string loadsText(const Json& report);

/// Chamber pressures for a desired twist: Eq. (16) with every chamber force between 0 (a
/// chamber can only push) and the force at `maxPressure` (default: the top of its
/// calibration table). Other active loads are unbounded. Throws SceneError when the scene
/// has no TCA with chambers and a calibration.
Json pressuresJson(const Scene& scene, const fact::Analysis& a, const fact::Twist& desired, std::optional<double> maxPressure);
std::string pressuresText(const Json& report);

/// The same desired twist driven through the large-deflection model: its loads (or, with
/// `pressures`, chamber pressures bounded as pressuresJson's) solved so that the solved
/// finite screw is the desired twist, the motion reached, and whether it was.
Json largeLoadsJson(const Scene& scene, const fact::Analysis& a, const fact::Twist& desired, bool pressures, std::optional<double> maxPressure);
std::string largeLoadsText(const Json& large);

Json pointsTwistJson(const fact::StagePoints& before, const fact::StagePoints& after, const UnitSystem& units,
                     const fact::Vec3& reference, const std::optional<fact::Plane>& plane);
std::string pointsTwistText(const Json& report);

Json unitsJson(const UnitSystem& u);

/// A report as text (two-space indent). Text that is not UTF-8 (a file name in another
/// encoding) is written with U+FFFD for its bad bytes. A non-finite number is a bug, never
/// something to print: throws std::logic_error naming where it is.
std::string jsonText(const Json& report);
/// The same on one line: a JSON lines record.
std::string jsonLine(const Json& record);

}  // namespace app
