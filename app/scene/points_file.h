#pragma once
// Stage-point files for points-twist: three rows "x,y,z" (commas or spaces), '#' comments
// and an optional header line.

#include <string>

#include "app/scene/units.h"
#include "fact/point_twist.h"

namespace app {

/// Reads three points, in `units` (converted to SI). Throws SceneError naming file and line.
fact::StagePoints readStagePoints(const std::string& path, const UnitSystem& units);
/// The same from the file's text; `path` only labels errors.
fact::StagePoints parseStagePoints(const std::string& text, const std::string& path, const UnitSystem& units);

}  // namespace app
