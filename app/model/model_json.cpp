#include "app/model/model_json.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace app {

namespace {

using Json = nlohmann::json;

Json vec(const fact::Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

template <typename Enum>
struct Names {
  std::vector<std::pair<Enum, const char*>> pairs;
  const char* of(Enum e) const {
    for (const auto& [value, name] : pairs)
      if (value == e) return name;
    return "";
  }
};

const Names<fact::ConstraintKind> kKinds{{{fact::ConstraintKind::Wire, "wire"}, {fact::ConstraintKind::Tca, "tca"}}};
const Names<fact::LoadSpec::Kind> kLoadKinds{{{fact::LoadSpec::Kind::Axial, "axial"}, {fact::LoadSpec::Kind::Force, "force"}, {fact::LoadSpec::Kind::Moment, "moment"}}};
const Names<ActuationSpec::Mode> kModes{{{ActuationSpec::Mode::Magnitude, "magnitude"},
                                         {ActuationSpec::Mode::MatchRotation, "match_rotation"},
                                         {ActuationSpec::Mode::MatchMotion, "match_motion"},
                                         {ActuationSpec::Mode::Pressures, "pressures"},
                                         {ActuationSpec::Mode::SolvePressures, "solve_pressures"},
                                         {ActuationSpec::Mode::SolveLoads, "solve_twist"}}};
const Names<fact::PressureCalibration::Outside> kOutside{{{fact::PressureCalibration::Outside::Error, "error"},
                                                          {fact::PressureCalibration::Outside::Clamp, "clamp"},
                                                          {fact::PressureCalibration::Outside::Extrapolate, "extrapolate"}}};
const Names<MotionModel> kModels{{{MotionModel::Linear, "linear"}, {MotionModel::Large, "large"}}};
const Names<ActiveLegModel> kLegModels{{{ActiveLegModel::Auto, "auto"}, {ActiveLegModel::Rod, "rod"}, {ActiveLegModel::Actuator, "actuator"}}};

Json optionalNumber(const std::optional<double>& x) { return x ? Json(*x) : Json(); }

// Reads a description field by field, each error naming the field's JSON path.
class Reader {
 public:
  explicit Reader(std::string label) : label_(std::move(label)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& message) const { throw SceneError({label_, 0, 0}, field, message); }

  const Json& at(const Json& j, const char* key, const std::string& field) const {
    if (!j.is_object()) fail(field, "expected an object");
    const auto it = j.find(key);
    if (it == j.end()) fail(join(field, key), "missing");
    return *it;
  }
  static std::string join(const std::string& field, const std::string& key) { return field.empty() ? key : field + "." + key; }
  static std::string index(const std::string& field, std::size_t i) { return field + "[" + std::to_string(i) + "]"; }

  double number(const Json& j, const char* key, const std::string& field) const {
    const Json& v = at(j, key, field);
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(join(field, key), "expected a finite number");
    return v.get<double>();
  }
  std::optional<double> optionalNumber(const Json& j, const char* key, const std::string& field) const {
    if (at(j, key, field).is_null()) return std::nullopt;
    return number(j, key, field);
  }
  std::string string(const Json& j, const char* key, const std::string& field) const {
    const Json& v = at(j, key, field);
    if (!v.is_string()) fail(join(field, key), "expected a string");
    return v.get<std::string>();
  }
  bool boolean(const Json& j, const char* key, const std::string& field) const {
    const Json& v = at(j, key, field);
    if (!v.is_boolean()) fail(join(field, key), "expected true or false");
    return v.get<bool>();
  }
  std::size_t count(const Json& j, const char* key, const std::string& field, std::size_t below) const {
    const Json& v = at(j, key, field);
    if (!v.is_number_unsigned() || v.get<std::size_t>() >= below) fail(join(field, key), "expected an index below " + std::to_string(below));
    return v.get<std::size_t>();
  }
  const Json& list(const Json& j, const char* key, const std::string& field, std::size_t size = 0) const {
    const Json& v = at(j, key, field);
    if (!v.is_array() || (size && v.size() != size)) fail(join(field, key), size ? "expected a list of " + std::to_string(size) : "expected a list");
    return v;
  }
  /// N finite numbers: the value `v` at `field`, or the member `key` of `j`.
  template <int N>
  Eigen::Matrix<double, N, 1> numbers(const Json& v, const std::string& field) const {
    if (!v.is_array() || v.size() != N) fail(field, "expected a list of " + std::to_string(N));
    Eigen::Matrix<double, N, 1> out;
    for (int k = 0; k < N; ++k) {
      const Json& x = v[static_cast<std::size_t>(k)];
      if (!x.is_number() || !std::isfinite(x.get<double>())) fail(index(field, static_cast<std::size_t>(k)), "expected a finite number");
      out[k] = x.get<double>();
    }
    return out;
  }
  template <int N>
  Eigen::Matrix<double, N, 1> numbers(const Json& j, const char* key, const std::string& field) const {
    return numbers<N>(at(j, key, field), join(field, key));
  }
  template <typename Enum>
  Enum name(const Json& j, const char* key, const std::string& field, const Names<Enum>& names) const {
    const std::string text = string(j, key, field);
    std::string expected;
    for (const auto& [value, n] : names.pairs) {
      if (text == n) return value;
      expected += (expected.empty() ? "" : ", ") + std::string(n);
    }
    fail(join(field, key), "expected one of " + expected + ", got '" + text + "'");
  }

 private:
  std::string label_;
};

}  // namespace

std::string modelJson(const Scene& scene) {
  const fact::Mechanism& m = scene.mechanism;
  Json constraints = Json::array();
  for (const fact::Constraint& c : m.constraints) {
    Json loads = Json::array();
    for (const fact::LoadSpec& l : c.loads)
      loads.push_back({{"kind", kLoadKinds.of(l.kind)}, {"direction", vec(l.direction)}, {"q", l.q}, {"offset", vec(l.offset)}, {"label", l.label}});
    constraints.push_back({{"name", c.name},
                           {"kind", kKinds.of(c.kind)},
                           {"from", vec(c.groundEnd)},
                           {"to", vec(c.stageEnd)},
                           {"section", {{"EI1", c.section.EI1}, {"EI2", c.section.EI2}, {"GJ", c.section.GJ}, {"EA", c.section.EA}}},
                           {"active", c.active},
                           {"loads", loads},
                           {"mass_per_length", c.massPerLength}});
  }
  Json tcas = Json::array();
  for (const TcaSpec& t : scene.tcas)
    tcas.push_back({{"chambers", t.hasChambers ? Json{{"offset", t.chambers.radialOffset}, {"phase", t.chambers.phase}, {"diameter", t.chambers.diameter},
                                                      {"length", t.chambers.effectiveLength}}
                                               : Json()},
                    {"calibration", t.calibration},
                    {"operating_pressure", optionalNumber(t.operatingPressure)},
                    {"force_scale", t.forceScale}});
  Json calibrations = Json::array();
  for (const CalibrationSpec& c : scene.calibrations) {
    Json points = Json::array();
    for (const CalibrationSpec::Point& p : c.points)
      points.push_back({{"pressure", p.pressure}, {"force", p.force}, {"match_rotation", p.matchRotation}, {"rotation", p.rotation},
                        {"blocked_force", optionalNumber(p.blockedForce)}});
    calibrations.push_back({{"name", c.name}, {"points", points}, {"scale", c.scale}, {"outside", kOutside.of(c.outside)}});
  }
  Json actuation = Json::array();
  for (const ActuationSpec& a : scene.actuation)
    actuation.push_back({{"name", a.name},
                         {"constraint", a.constraint},
                         {"load", a.load},
                         {"mode", kModes.of(a.mode)},
                         {"value", a.value},
                         {"motion", a.motion},
                         {"pressures", a.pressures},
                         {"desired", Json(std::vector<double>(a.desired.vector().data(), a.desired.vector().data() + 6))},
                         {"all_chambers", a.allChambers}});
  Json measured = Json::array();
  for (const MeasuredMotion& mm : scene.measured) {
    Json before = Json::array(), after = Json::array();
    for (int k = 0; k < 3; ++k) before.push_back(vec(mm.before[static_cast<std::size_t>(k)])), after.push_back(vec(mm.after[static_cast<std::size_t>(k)]));
    measured.push_back({{"name", mm.name}, {"before", before}, {"after", after}, {"pressure", optionalNumber(mm.pressure)}});
  }
  const Json j{{"format", kModelFormat},
               {"version", kModelFormatVersion},
               {"name", scene.name},
               {"description", scene.description},
               {"units", {{"length", scene.units.length}, {"force", scene.units.force}, {"pressure", scene.units.pressure}}},
               {"reference_point", vec(m.referencePoint)},
               {"gravity", vec(m.gravity)},
               {"stage_mass", m.stageMass},
               {"stage_centre_of_mass", vec(m.stageCentreOfMass)},
               {"axis_plane", scene.axisPlane ? Json{{"normal", vec(scene.axisPlane->normal)}, {"offset", scene.axisPlane->offset}} : Json()},
               {"constraints", constraints},
               {"tcas", tcas},
               {"calibrations", calibrations},
               {"actuation", actuation},
               {"measured_motions", measured},
               {"model", {{"model", kModels.of(scene.model.model)}, {"active_legs", kLegModels.of(scene.model.activeLegs)},
                          {"segments", scene.model.segments}, {"follow_snap_through", scene.model.followSnapThrough}}}};
  return j.dump(2) + "\n";
}

Scene sceneFromModelJson(const std::string& text, const std::string& label) {
  const Reader rd(label);
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::parse_error& e) {
    rd.fail("", std::string("not JSON: ") + e.what());
  }
  if (!j.is_object() || j.value("format", "") != kModelFormat) rd.fail("format", std::string("not a model description (\"format\": \"") + kModelFormat + "\")");
  if (j.value("version", 0) != kModelFormatVersion)
    rd.fail("version", "a version " + std::to_string(kModelFormatVersion) + " model description is read here, not version " + j.value("version", Json()).dump());
  Scene s;
  s.path = label;
  s.name = rd.string(j, "name", "");
  s.description = rd.string(j, "description", "");
  const Json& units = rd.at(j, "units", "");
  try {
    s.units = UnitSystem::make(rd.string(units, "length", "units"), rd.string(units, "force", "units"), rd.string(units, "pressure", "units"));
  } catch (const UnitError& e) {
    rd.fail("units", e.what());
  }
  fact::Mechanism& m = s.mechanism;
  m.name = s.name;
  m.referencePoint = rd.numbers<3>(j, "reference_point", "");
  m.gravity = rd.numbers<3>(j, "gravity", "");
  m.stageMass = rd.number(j, "stage_mass", "");
  m.stageCentreOfMass = rd.numbers<3>(j, "stage_centre_of_mass", "");
  if (const Json& plane = rd.at(j, "axis_plane", ""); !plane.is_null()) s.axisPlane = fact::Plane{rd.numbers<3>(plane, "normal", "axis_plane"), rd.number(plane, "offset", "axis_plane")};

  const Json& constraints = rd.list(j, "constraints", "");
  if (constraints.size() > kMaxConstraints) rd.fail("constraints", "more than " + std::to_string(kMaxConstraints) + " constraints");
  for (std::size_t i = 0; i < constraints.size(); ++i) {
    const std::string field = Reader::index("constraints", i);
    const Json& c = constraints[i];
    fact::Constraint k;
    k.name = rd.string(c, "name", field);
    k.kind = rd.name(c, "kind", field, kKinds);
    k.groundEnd = rd.numbers<3>(c, "from", field);
    k.stageEnd = rd.numbers<3>(c, "to", field);
    const Json& section = rd.at(c, "section", field);
    k.section = {rd.number(section, "EI1", field + ".section"), rd.number(section, "EI2", field + ".section"), rd.number(section, "GJ", field + ".section"),
                 rd.number(section, "EA", field + ".section")};
    k.active = rd.boolean(c, "active", field);
    k.massPerLength = rd.number(c, "mass_per_length", field);
    k.loads.clear();
    const Json& loads = rd.list(c, "loads", field);
    for (std::size_t l = 0; l < loads.size(); ++l) {
      const std::string lf = Reader::index(field + ".loads", l);
      fact::LoadSpec spec;
      spec.kind = rd.name(loads[l], "kind", lf, kLoadKinds);
      spec.direction = rd.numbers<3>(loads[l], "direction", lf);
      spec.q = rd.number(loads[l], "q", lf);
      spec.offset = rd.numbers<3>(loads[l], "offset", lf);
      spec.label = rd.string(loads[l], "label", lf);
      k.loads.push_back(spec);
    }
    m.constraints.push_back(k);
    s.constraintLocations.push_back({label, 0, 0});
    s.constraintMeshes.emplace_back();
  }

  const Json& calibrations = rd.list(j, "calibrations", "");
  std::map<std::string, std::size_t> calibrationNames;
  for (std::size_t i = 0; i < calibrations.size(); ++i) {
    const std::string field = Reader::index("calibrations", i);
    CalibrationSpec cal;
    cal.name = rd.string(calibrations[i], "name", field);
    cal.scale = rd.number(calibrations[i], "scale", field);
    cal.outside = rd.name(calibrations[i], "outside", field, kOutside);
    const Json& points = rd.list(calibrations[i], "points", field);
    if (points.size() < 2) rd.fail(field + ".points", "expected at least two points");
    for (std::size_t k = 0; k < points.size(); ++k) {
      const std::string pf = Reader::index(field + ".points", k);
      CalibrationSpec::Point p;
      p.pressure = rd.number(points[k], "pressure", pf);
      p.force = rd.number(points[k], "force", pf);
      p.matchRotation = rd.boolean(points[k], "match_rotation", pf);
      p.rotation = rd.number(points[k], "rotation", pf);
      p.blockedForce = rd.optionalNumber(points[k], "blocked_force", pf);
      if (k > 0 && !(p.pressure > cal.points.back().pressure)) rd.fail(pf + ".pressure", "calibration pressures must increase strictly");
      cal.points.push_back(p);
    }
    calibrationNames[cal.name] = i;
    s.calibrations.push_back(cal);
  }

  const Json& tcas = rd.list(j, "tcas", "", m.constraints.size());
  for (std::size_t i = 0; i < tcas.size(); ++i) {
    const std::string field = Reader::index("tcas", i);
    TcaSpec t;
    if (const Json& ch = rd.at(tcas[i], "chambers", field); !ch.is_null()) {
      t.hasChambers = true;
      t.chambers = {rd.number(ch, "offset", field + ".chambers"), rd.number(ch, "phase", field + ".chambers"), rd.number(ch, "diameter", field + ".chambers"),
                    rd.number(ch, "length", field + ".chambers")};
    }
    t.calibration = rd.string(tcas[i], "calibration", field);
    if (!t.calibration.empty() && !calibrationNames.count(t.calibration)) rd.fail(field + ".calibration", "no calibration named '" + t.calibration + "'");
    t.operatingPressure = rd.optionalNumber(tcas[i], "operating_pressure", field);
    const Eigen::Vector3d scale = rd.numbers<3>(tcas[i], "force_scale", field);
    t.forceScale = {scale.x(), scale.y(), scale.z()};
    s.tcas.push_back(t);
  }

  const Json& measured = rd.list(j, "measured_motions", "");
  for (std::size_t i = 0; i < measured.size(); ++i) {
    const std::string field = Reader::index("measured_motions", i);
    MeasuredMotion mm;
    mm.name = rd.string(measured[i], "name", field);
    for (const char* key : {"before", "after"}) {
      const Json& points = rd.list(measured[i], key, field, 3);
      fact::StagePoints& p = std::string(key) == "before" ? mm.before : mm.after;
      for (std::size_t k = 0; k < 3; ++k) p[k] = rd.numbers<3>(points[k], Reader::index(Reader::join(field, key), k));
    }
    mm.pressure = rd.optionalNumber(measured[i], "pressure", field);
    mm.where = {label, 0, 0};
    s.measured.push_back(mm);
  }

  const Json& actuation = rd.list(j, "actuation", "");
  for (std::size_t i = 0; i < actuation.size(); ++i) {
    const std::string field = Reader::index("actuation", i);
    const Json& a = actuation[i];
    ActuationSpec spec;
    spec.name = rd.string(a, "name", field);
    spec.mode = rd.name(a, "mode", field, kModes);
    spec.constraint = rd.count(a, "constraint", field, std::max<std::size_t>(m.constraints.size(), 1));
    const std::size_t loads = m.constraints.empty() ? 1 : std::max<std::size_t>(m.constraints[spec.constraint].loads.size(), 1);
    spec.load = rd.count(a, "load", field, loads);
    spec.value = rd.number(a, "value", field);
    spec.motion = rd.string(a, "motion", field);
    if (spec.mode == ActuationSpec::Mode::MatchMotion &&
        std::none_of(s.measured.begin(), s.measured.end(), [&](const MeasuredMotion& mm) { return mm.name == spec.motion; }))
      rd.fail(field + ".motion", "no measured motion named '" + spec.motion + "'");
    const Eigen::Vector3d p = rd.numbers<3>(a, "pressures", field);
    spec.pressures = {p.x(), p.y(), p.z()};
    spec.desired = fact::Twist(rd.numbers<6>(a, "desired", field));
    spec.allChambers = rd.boolean(a, "all_chambers", field);
    // What the scene reader checks of an entry, so that the models meet only entries they
    // can honour: chamber pressures drive a TCA's three chambers through its calibration.
    const bool chambered = !m.constraints.empty() && s.tcas[spec.constraint].hasChambers && m.constraints[spec.constraint].loads.size() == 3;
    if ((spec.allChambers || spec.mode == ActuationSpec::Mode::Pressures) && !chambered)
      rd.fail(field, "all_chambers and pressures drive a TCA with chambers (three chamber loads)");
    if (spec.mode == ActuationSpec::Mode::Pressures && s.tcas[spec.constraint].calibration.empty()) rd.fail(field + ".pressures", "pressures need the TCA's calibration");
    if (std::any_of(spec.pressures.begin(), spec.pressures.end(), [](double x) { return x < 0; })) rd.fail(field + ".pressures", "chambers only push: pressures cannot be negative");
    spec.where = {label, 0, 0};
    s.actuation.push_back(spec);
  }

  const Json& model = rd.at(j, "model", "");
  s.model.model = rd.name(model, "model", "model", kModels);
  s.model.activeLegs = rd.name(model, "active_legs", "model", kLegModels);
  s.model.segments = static_cast<int>(rd.count(model, "segments", "model", 4097));
  if (s.model.segments < 2) rd.fail("model.segments", "expected 2 to 4096 RK4 steps per rod");
  s.model.followSnapThrough = rd.boolean(model, "follow_snap_through", "model");
  fact::validate(m);
  return s;
}

}  // namespace app
