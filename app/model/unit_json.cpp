#include "app/model/unit_json.h"

#include <cmath>

namespace app {

Json screwJson(const fact::Twist& t, const UnitSystem& u, const fact::Vec3& reference, const std::optional<fact::Plane>& plane, double lengthScale,
               double tolerance) {
  const double L = u.metresPerLength;
  const fact::ScrewParameters s = fact::decompose(t, lengthScale, tolerance);
  Json j{{"twist", twistJson(t, u)}};
  switch (s.kind) {
    case fact::ScrewParameters::Kind::Zero:
      j["kind"] = "zero";
      j["dtheta"] = 0.0;
      j["v"] = j["c"] = j["c_nearest"] = j["p"] = Json();
      break;
    case fact::ScrewParameters::Kind::Translation:
      j["kind"] = "translation";
      j["dtheta"] = 0.0;
      j["distance"] = s.magnitude / L;
      j["v"] = vec(s.direction);
      j["c"] = j["c_nearest"] = Json();
      j["p"] = "infinite";
      break;
    case fact::ScrewParameters::Kind::Screw: {
      j["kind"] = std::abs(s.pitch) <= 1e-9 * lengthScale ? "rotation" : "screw";
      j["dtheta"] = s.magnitude;
      j["v"] = vec(s.direction);
      j["p"] = s.pitch / L;
      j["c_nearest"] = vec(s.point / L);
      const std::optional<fact::Vec3> onPlane = plane ? s.pointOnPlane(*plane) : std::nullopt;
      j["c"] = onPlane ? vec(*onPlane / L) : vec(s.point / L);
      j["c_convention"] = onPlane ? "where the axis crosses the report plane" : "the axis point nearest the origin";
      break;
    }
  }
  j["at_reference"] = Json{{"point", vec(reference / L)}, {"rotation", vec(t.angular())}, {"translation", vec(t.displacementAt(reference) / L)}};
  return j;
}

}  // namespace app
