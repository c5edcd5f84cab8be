#pragma once
// Values in a scene's own units as JSON, shared by the motion computation and the reports.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "app/scene/units.h"
#include "fact/mechanism.h"
#include "fact/screw.h"

namespace app {

using Json = nlohmann::json;

inline Json vec(const fact::Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

/// A twist as [rad, rad, rad, length, length, length], times `perUnitLoad` (for twists per
/// unit load given in SI).
inline Json twistJson(const fact::Twist& t, const UnitSystem& u, double perUnitLoad = 1.0) {
  const fact::Vec3 w = t.angular() * perUnitLoad, v = t.linear() * perUnitLoad / u.metresPerLength;
  return Json::array({w.x(), w.y(), w.z(), v.x(), v.y(), v.z()});
}

/// A wrench as [force x3, force*length x3].
inline Json wrenchJson(const fact::Wrench& w, const UnitSystem& u) {
  const fact::Vec3 f = w.force() / u.newtonsPerForce, m = w.moment() / (u.newtonsPerForce * u.metresPerLength);
  return Json::array({f.x(), f.y(), f.z(), m.x(), m.y(), m.z()});
}

/// What load j of a constraint is called in reports ("axial force", "chamber 2", ...).
inline std::string loadName(const fact::Constraint& c, std::size_t j) {
  const fact::LoadSpec& l = c.loads[j];
  if (!l.label.empty()) return l.label;
  switch (l.kind) {
    case fact::LoadSpec::Kind::Axial: return "axial force";
    case fact::LoadSpec::Kind::Force: return "force";
    case fact::LoadSpec::Kind::Moment: return "pure moment";
  }
  return "load";
}

/// Eq. (17) decomposition of a twist in `units`, with the small-motion rotation and
/// translation at `reference` (Table 2's X'Y'Z' rows). `tolerance` as in fact::decompose.
Json screwJson(const fact::Twist& t, const UnitSystem& units, const fact::Vec3& reference, const std::optional<fact::Plane>& plane, double lengthScale,
               double tolerance = 1e-12);

}  // namespace app
