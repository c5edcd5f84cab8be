// The parts of scene.h that need no YAML: a program that builds its Scene in code (and the
// model library, app/model/CMakeLists.txt) links these without the file reader.
#include "app/scene/scene.h"

namespace app {

SceneError::SceneError(const SceneLocation& where, const std::string& field, const std::string& message)
    : std::runtime_error(where.file + (where.line > 0 ? ":" + std::to_string(where.line) + ":" + std::to_string(where.column) : "") +
                         ": " + (field.empty() ? "" : field + ": ") + message),
      where_(where),
      field_(field),
      message_(message) {}

bool parseActiveLegs(const std::string& text, ActiveLegModel& out) {
  if (text == "auto") out = ActiveLegModel::Auto;
  else if (text == "rod") out = ActiveLegModel::Rod;
  else if (text == "actuator") out = ActiveLegModel::Actuator;
  else return false;
  return true;
}

void ModelOverride::applyTo(ModelOptions& o) const {
  if (model == "linear") o.model = MotionModel::Linear;
  else if (model == "large") o.model = MotionModel::Large;
  else if (!model.empty()) throw UnitError("--model: expected linear or large, got '" + model + "'");
  o.forced = o.forced || !model.empty();
  if (!activeLegs.empty() && !parseActiveLegs(activeLegs, o.activeLegs)) throw UnitError("--active-legs: expected auto, rod or actuator, got '" + activeLegs + "'");
  if (segments != 0) {
    if (segments < 2 || segments > 4096) throw UnitError("--segments: expected 2 to 4096 RK4 steps per rod, got " + std::to_string(segments));
    o.segments = segments;
  }
  if (pastLimitPoints == "follow") o.followSnapThrough = true;
  else if (pastLimitPoints == "stop") o.followSnapThrough = false;
  else if (!pastLimitPoints.empty()) throw UnitError("--past-limit-points: expected stop or follow, got '" + pastLimitPoints + "'");
}

fact::Plane parsePlane(const std::string& text, const UnitSystem& units) {
  const auto eq = text.find('=');
  std::string axis = text.substr(0, eq);
  axis.erase(0, axis.find_first_not_of(" \t"));
  axis.erase(axis.find_last_not_of(" \t") + 1);
  if (eq == std::string::npos || (axis != "x" && axis != "y" && axis != "z"))
    throw UnitError("expected a plane like \"y=0\" (x, y or z, '=', a length), got \"" + text + "\"");
  const fact::Vec3 normal = fact::Vec3::Unit(axis == "x" ? 0 : axis == "y" ? 1 : 2);
  return fact::Plane{normal, parseQuantity(text.substr(eq + 1), Dimension::Length, units)};
}

}  // namespace app
