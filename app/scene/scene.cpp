#include "app/scene/scene.h"
#include "app/scene/scene_paths.h"
#include "app/scene/scene_expand.h"

#include <fmt/format.h>

#include "app/scene/yaml_reader.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

namespace app {

namespace {

using detail::Reader;

// `mesh_origin: {xyz: [x, y, z], rpy: [roll, pitch, yaw]}` or `{xyz: ..., rotation: [[row], [row], [row]]}`:
// where a mesh's own axes sit in its part's frame. rpy as URDF's: fixed axes x, then y, then z.
void meshOrigin(const Reader& rd, const YAML::Node& n, const std::string& field, const UnitSystem& U, MeshRef& ref) {
  rd.expectMap(n, field, {"xyz", "rpy", "rotation"});
  if (n["xyz"]) ref.offset = rd.vec3(n["xyz"], field + ".xyz", Dimension::Length, U);
  if (n["rpy"] && n["rotation"]) rd.fail(n["rotation"], field + ".rotation", "give rpy or rotation, not both");
  if (n["rpy"]) {
    const fact::Vec3 a = rd.vec3(n["rpy"], field + ".rpy", Dimension::Angle, U);
    ref.rotation = (Eigen::AngleAxisd(a.z(), fact::Vec3::UnitZ()) * Eigen::AngleAxisd(a.y(), fact::Vec3::UnitY()) *
                    Eigen::AngleAxisd(a.x(), fact::Vec3::UnitX())).toRotationMatrix();
  }
  if (const YAML::Node r = n["rotation"]) {
    const std::string f = field + ".rotation";
    if (!r.IsSequence() || r.size() != 3) rd.fail(r, f, "expected three rows [[r11, r12, r13], [r21, r22, r23], [r31, r32, r33]]");
    fact::Mat3 R;
    for (std::size_t i = 0; i < 3; ++i) R.row(static_cast<Eigen::Index>(i)) = rd.vec3(r[i], Reader::index(f, i), Dimension::Number, U).transpose();
    // A mirror or a shear would turn the part inside out or distort it: only a rotation.
    const double orthogonality = (R.transpose() * R - fact::Mat3::Identity()).cwiseAbs().maxCoeff();
    if (!(orthogonality <= 1e-6) || !(R.determinant() > 0))
      rd.fail(r, f, fmt::format("not a rotation: its rows must be orthonormal with determinant +1 (R^T R differs from I by {:.3g}, det R = {:.6g})",
                                orthogonality, R.determinant()));
    ref.rotation = R;
  }
}

// A `mesh:` entry with its optional `mesh_scale:` (mesh units per scene length unit) and
// `mesh_origin:`.
MeshRef meshRef(const Reader& rd, const YAML::Node& parent, const std::string& field, const std::string& scenePath, const UnitSystem& U) {
  MeshRef ref;
  if (!parent["mesh"]) {
    for (const char* key : {"mesh_scale", "mesh_units", "mesh_origin"})
      if (parent[key]) rd.fail(parent[key], field + "." + key, std::string(key) + " needs a mesh");
    return ref;
  }
  const std::string spec = rd.string(parent["mesh"], field + ".mesh");
  const auto hash = spec.rfind('#');
  std::filesystem::path file = hash == std::string::npos ? spec : spec.substr(0, hash);
  if (file.is_relative()) file = std::filesystem::path(scenePath).parent_path() / file;
  // Under a confinement, a file outside it is refused in the same words whether or not it
  // exists (geometry/file_access.h).
  if (!geometry::readAllowed(file.string()))
    rd.fail(parent["mesh"], field + ".mesh", "will not read '" + file.string() + "': it lies outside " + geometry::readConfinement() + ", the folder this run is confined to");
  if (!std::filesystem::exists(file)) rd.fail(parent["mesh"], field + ".mesh", "no such mesh file '" + file.string() + "'");
  if (std::filesystem::is_directory(file)) rd.fail(parent["mesh"], field + ".mesh", "'" + file.string() + "' is a folder, not a mesh file");
  ref.spec = file.string() + (hash == std::string::npos ? "" : spec.substr(hash));
  double scale = 1.0;
  if (parent["mesh_scale"] && parent["mesh_units"]) rd.fail(parent["mesh_units"], field + ".mesh_units", "give mesh_units or mesh_scale, not both");
  if (parent["mesh_scale"]) {
    scale = rd.quantity(parent["mesh_scale"], field + ".mesh_scale", Dimension::Number, U);
    if (!(scale > 0)) rd.fail(parent["mesh_scale"], field + ".mesh_scale", "must be positive");
  }
  ref.scaleToSi = scale * U.metresPerLength;
  if (const YAML::Node mu = parent["mesh_units"]) {  // the file's own length unit, e.g. mm for most CAD
    const std::string unit = rd.string(mu, field + ".mesh_units");
    try {
      ref.scaleToSi = parseQuantity("1 " + unit, Dimension::Length, U);
    } catch (const UnitError& e) {
      rd.fail(mu, field + ".mesh_units", "expected a length unit such as mm or in (" + std::string(e.what()) + ")");
    }
  }
  if (parent["mesh_origin"]) meshOrigin(rd, parent["mesh_origin"], field + ".mesh_origin", U, ref);
  ref.where = rd.at(parent["mesh"]);
  return ref;
}

struct Material {
  double E = 0, G = 0;
  double density = 0;  ///< kg/m^3; 0: weightless
};

fact::StagePoints points(const Reader& rd, const YAML::Node& n, const std::string& field, const UnitSystem& u) {
  if (!n.IsSequence() || n.size() != 3) rd.fail(n, field, "expected three points [[x, y, z], [x, y, z], [x, y, z]]");
  fact::StagePoints p;
  for (std::size_t i = 0; i < 3; ++i) p[i] = rd.vec3(n[i], Reader::index(field, i), Dimension::Length, u);
  try {
    (void)fact::frameFromPoints(p);
  } catch (const std::invalid_argument& e) {
    rd.fail(n, field, e.what());
  }
  return p;
}

// The fields animations and turntables share: an output name, a view, a frame count, a format.
struct OutputFields {
  const Reader& rd;
  const std::vector<ViewSpec>& views;

  std::string name(const YAML::Node& n, const std::string& field, const char* what) const {
    return rd.fileName(rd.require(n, "name", field), field + ".name", what);
  }
  void view(const YAML::Node& n, const std::string& field, std::string& out) const {
    if (!n["view"]) return;
    out = rd.string(n["view"], field + ".view");
    bool known = false;
    for (const ViewSpec& v : views) known = known || v.name == out;
    if (!known) rd.fail(n["view"], field + ".view", "no view named '" + out + "'");
  }
  void frames(const YAML::Node& n, const std::string& field, int& out) const {
    if (!n["frames"]) return;
    out = rd.integer(n["frames"], field + ".frames");
    if (out < 1 || out > 100000) rd.fail(n["frames"], field + ".frames", "must be between 1 and 100000");
  }
  void format(const YAML::Node& n, const std::string& field, std::string& out) const {
    if (!n["format"]) return;
    out = rd.string(n["format"], field + ".format");
    if (out != "gif" && out != "mp4" && out != "frames") rd.fail(n["format"], field + ".format", "expected gif, mp4 or frames");
  }
};

}  // namespace

namespace {
MotionModel modelName(const Reader& rd, const YAML::Node& n, const std::string& field) {
  const std::string model = rd.string(n, field);
  if (model == "linear") return MotionModel::Linear;
  if (model == "large") return MotionModel::Large;
  rd.fail(n, field, "expected linear or large, got '" + model + "'");
  return MotionModel::Linear;
}
}  // namespace

namespace {
// The scene file, read one section at a time, in the order in which sections refer to
// one another: units first (every quantity needs them), then materials and calibrations
// (which constraints name), constraints, the measured motions and actuation entries that
// name them, and the views and outputs that name those.
class SceneReader {
 public:
  // `sources`: where the values of an expanded scene's tree were written (scene_expand.h).
  SceneReader(YAML::Node tree, const std::string& file, std::shared_ptr<const detail::SourceMap> sources)
      : rd(file, std::move(sources)), path(file), root(tree) {}

  Scene read() {
    rd.expectMap(root, "", {"name", "description", "units", "materials", "calibrations", "stage", "ground", "constraints", "actuation", "measured_motions",
                            "report", "views", "animations", "turntables", "panels", "model", "large_deflection", "gravity", "operating_point"});
    s.path = path;
    s.name = rd.string(rd.require(root, "name", ""), "name");
    s.mechanism.name = s.name;
    if (root["description"]) s.description = rd.string(root["description"], "description");
    readUnits();
    readMaterials();
    readModel();
    readCalibrations();
    readStageGroundAndReport();
    readConstraints();
    readOperatingPoint();
    readMeasuredMotions();
    readActuation();
    readViews();
    readOutputs();
    return s;
  }

 private:
  Reader rd;
  std::string path;
  YAML::Node root;
  Scene s;
  std::map<std::string, Material> materials;
  std::set<std::string> calibrationNames;
  std::map<std::string, std::size_t> byName;  // constraint name -> index
  std::set<std::string> motionNames;          // measured motions

  // units: length, force and pressure; every quantity after this is read in them.
  void readUnits() {
    if (const YAML::Node u = root["units"]) {
      rd.expectMap(u, "units", {"length", "force", "pressure"});
      const std::string length = u["length"] ? rd.string(u["length"], "units.length") : "m";
      const std::string force = u["force"] ? rd.string(u["force"], "units.force") : "N";
      const std::string pressure = u["pressure"] ? rd.string(u["pressure"], "units.pressure") : "";
      // Each name checked on its own, so the error points at the one that is wrong.
      const std::pair<const char*, std::function<void()>> checks[] = {
          {"length", [&] { UnitSystem::make(length, "N"); }},
          {"force", [&] { UnitSystem::make("m", force); }},
          {"pressure", [&] { UnitSystem::make("m", "N", pressure); }}};
      for (const auto& [key, check] : checks) {
        try {
          check();
        } catch (const UnitError& e) {
          rd.fail(u[key], std::string("units.") + key, e.what());
        }
      }
      s.units = UnitSystem::make(length, force, pressure);
    }
  }

  // materials: E with G or nu, and density.
  void readMaterials() {
    const UnitSystem& U = s.units;
    if (const YAML::Node ms = root["materials"]) {
      if (!ms.IsMap()) rd.fail(ms, "materials", "expected a mapping of material names to {E, G} or {E, nu}");
      rd.uniqueKeys(ms, "materials");
      for (const auto& kv : ms) {
        const std::string name = rd.key(kv.first, "materials");
        const std::string field = "materials." + name;
        const YAML::Node m = kv.second;
        rd.expectMap(m, field, {"E", "G", "nu", "density"});
        Material mat;
        mat.E = rd.quantity(rd.require(m, "E", field), field + ".E", Dimension::Pressure, U);
        // A modulus below 1 Pa is no solid (and 1e-300 Pa would underflow the stiffness).
        if (!(mat.E >= 1.0)) rd.fail(m["E"], field + ".E", "Young's modulus must be at least 1 Pa");
        if (m["G"] && m["nu"]) rd.fail(m, field, "give either G or nu, not both");
        if (m["G"]) {
          mat.G = rd.quantity(m["G"], field + ".G", Dimension::Pressure, U);
        } else if (m["nu"]) {
          const double nu = rd.quantity(m["nu"], field + ".nu", Dimension::Number, U);
          if (!(nu > -1.0 && nu < 0.5)) rd.fail(m["nu"], field + ".nu", "Poisson's ratio must lie in (-1, 0.5)");
          mat.G = mat.E / (2.0 * (1.0 + nu));
        } else {
          rd.fail(m, field + ".G", "missing required field (give the shear modulus G, or Poisson's ratio nu)");
        }
        if (!(mat.G >= 1.0)) rd.fail(m["G"] ? m["G"] : m["nu"], field + ".G", "the shear modulus must be at least 1 Pa");
        if (m["density"]) {
          mat.density = rd.quantity(m["density"], field + ".density", Dimension::Density, U);
          if (!(mat.density >= 0)) rd.fail(m["density"], field + ".density", "a density cannot be negative");
        }
        materials[name] = mat;
      }
    }
  }

  // model, gravity and large_deflection: the large-deflection model's options.
  void readModel() {
    const UnitSystem& U = s.units;
    if (const YAML::Node m = root["model"]) s.model.model = modelName(rd, m, "model");
    if (const YAML::Node g = root["gravity"]) s.mechanism.gravity = rd.vec3(g, "gravity", Dimension::Acceleration, U);
    if (const YAML::Node ld = root["large_deflection"]) {
      rd.expectMap(ld, "large_deflection", {"active_legs", "segments", "past_limit_points"});
      if (ld["past_limit_points"]) {
        const std::string past = rd.string(ld["past_limit_points"], "large_deflection.past_limit_points");
        if (past != "stop" && past != "follow") rd.fail(ld["past_limit_points"], "large_deflection.past_limit_points", "expected stop or follow, got '" + past + "'");
        s.model.followSnapThrough = past == "follow";
      }
      if (ld["active_legs"]) {
        const std::string legs = rd.string(ld["active_legs"], "large_deflection.active_legs");
        if (!parseActiveLegs(legs, s.model.activeLegs)) rd.fail(ld["active_legs"], "large_deflection.active_legs", "expected auto, rod or actuator, got '" + legs + "'");
      }
      if (ld["segments"]) {
        s.model.segments = rd.integer(ld["segments"], "large_deflection.segments");
        if (s.model.segments < 2 || s.model.segments > 4096) rd.fail(ld["segments"], "large_deflection.segments", "expected 2 to 4096 RK4 steps per rod");
      }
    }
  }

  // calibrations: chamber pressure to axial force, point by point.
  void readCalibrations() {
    const UnitSystem& U = s.units;
    if (const YAML::Node cals = root["calibrations"]) {
      if (!cals.IsMap()) rd.fail(cals, "calibrations", "expected a mapping of calibration names to {points, outside}");
      rd.uniqueKeys(cals, "calibrations");
      for (const auto& kv : cals) {
        CalibrationSpec cal;
        cal.name = rd.key(kv.first, "calibrations");
        const std::string field = "calibrations." + cal.name;
        const YAML::Node c = kv.second;
        rd.expectMap(c, field, {"points", "outside", "scale"});
        cal.where = rd.at(c);
        if (c["scale"]) {
          cal.scale = rd.quantity(c["scale"], field + ".scale", Dimension::Number, U);
          if (!(cal.scale > 0)) rd.fail(c["scale"], field + ".scale", "the scale multiplies every force of the table: it must be positive");
        }
        const YAML::Node pts = rd.require(c, "points", field);
        if (!pts.IsSequence() || pts.size() < 2) rd.fail(pts, field + ".points", "expected at least two {pressure, force} points");
        for (std::size_t i = 0; i < pts.size(); ++i) {
          const std::string pf = Reader::index(field + ".points", i);
          rd.expectMap(pts[i], pf, {"pressure", "force", "match_rotation", "blocked_force"});
          CalibrationSpec::Point pt;
          pt.pressure = rd.quantity(rd.require(pts[i], "pressure", pf), pf + ".pressure", Dimension::Pressure, U);
          if (pt.pressure < 0) rd.fail(pts[i]["pressure"], pf + ".pressure", "pressures cannot be negative");
          if (pts[i]["force"] && pts[i]["match_rotation"]) rd.fail(pts[i], pf, "give force or match_rotation, not both");
          if (pts[i]["match_rotation"]) {
            pt.matchRotation = true;
            pt.rotation = rd.quantity(pts[i]["match_rotation"], pf + ".match_rotation", Dimension::Angle, U);
          } else {
            pt.force = rd.quantity(rd.require(pts[i], "force", pf), pf + ".force", Dimension::Force, U);
          }
          if (pts[i]["blocked_force"]) {
            if (pt.matchRotation) rd.fail(pts[i]["blocked_force"], pf + ".blocked_force", "a match_rotation point finds its blocked force itself: give one or the other");
            pt.blockedForce = rd.quantity(pts[i]["blocked_force"], pf + ".blocked_force", Dimension::Force, U);
            if (pt.blockedForce < 0) rd.fail(pts[i]["blocked_force"], pf + ".blocked_force", "chambers only push: the force cannot be negative");
          } else if (!pt.matchRotation && pt.force == 0.0) {
            pt.blockedForce = 0.0;  // no pressure, no force, whichever model
          }
          if (i > 0 && !(pt.pressure > cal.points.back().pressure)) rd.fail(pts[i]["pressure"], pf + ".pressure", "calibration pressures must increase strictly");
          cal.points.push_back(pt);
        }
        if (c["outside"]) {
          const std::string o = rd.string(c["outside"], field + ".outside");
          if (o == "error") cal.outside = fact::PressureCalibration::Outside::Error;
          else if (o == "clamp") cal.outside = fact::PressureCalibration::Outside::Clamp;
          else if (o == "extrapolate") cal.outside = fact::PressureCalibration::Outside::Extrapolate;
          else rd.fail(c["outside"], field + ".outside", "expected error, clamp or extrapolate");
        }
        calibrationNames.insert(cal.name);
        s.calibrations.push_back(cal);
      }
    }
  }

  // stage (reference point, mass, mesh), ground (mesh), report (axis plane).
  void readStageGroundAndReport() {
    const UnitSystem& U = s.units;
    if (const YAML::Node st = root["stage"]) {
      rd.expectMap(st, "stage", {"reference_point", "mesh", "mesh_scale", "mesh_units", "mesh_origin", "mass", "centre_of_mass"});
      if (st["reference_point"]) s.mechanism.referencePoint = rd.vec3(st["reference_point"], "stage.reference_point", Dimension::Length, U);
      s.mechanism.stageCentreOfMass = s.mechanism.referencePoint;
      if (st["mass"]) {
        s.mechanism.stageMass = rd.quantity(st["mass"], "stage.mass", Dimension::Mass, U);
        if (!(s.mechanism.stageMass >= 0)) rd.fail(st["mass"], "stage.mass", "a mass cannot be negative");
      }
      if (st["centre_of_mass"]) s.mechanism.stageCentreOfMass = rd.vec3(st["centre_of_mass"], "stage.centre_of_mass", Dimension::Length, U);
      s.stageMesh = meshRef(rd, st, "stage", path, U);
    }
    if (const YAML::Node gr = root["ground"]) {
      rd.expectMap(gr, "ground", {"mesh", "mesh_scale", "mesh_units", "mesh_origin"});
      s.groundMesh = meshRef(rd, gr, "ground", path, U);
    }
    if (const YAML::Node rp = root["report"]) {
      rd.expectMap(rp, "report", {"axis_plane"});
      if (rp["axis_plane"]) {
        try {
          s.axisPlane = parsePlane(rd.string(rp["axis_plane"], "report.axis_plane"), U);
        } catch (const UnitError& e) {
          rd.fail(rp["axis_plane"], "report.axis_plane", e.what());
        }
      }
    }
  }

  // constraints: every leg, each read by readConstraint.
  void readConstraints() {
    const YAML::Node cs = rd.require(root, "constraints", "");
    if (!cs.IsSequence() || cs.size() == 0) rd.fail(cs, "constraints", "expected a non-empty list of constraints");
    if (cs.size() > kMaxConstraints)
      rd.fail(cs, "constraints", "a scene holds at most " + std::to_string(kMaxConstraints) + " constraints (this one has " + std::to_string(cs.size()) + ")");
    for (std::size_t i = 0; i < cs.size(); ++i) readConstraint(cs[i], i);
  }

  // One constraint: its geometry and section, its loads or TCA chambers, calibration and
  // operating pressure, and its mesh.
  void readConstraint(const YAML::Node& c, std::size_t i) {
    const UnitSystem& U = s.units;
    const std::string field = Reader::index("constraints", i);
    rd.expectMap(c, field, {"name", "kind", "from", "to", "diameter", "material", "active", "loads", "mesh", "mesh_scale", "mesh_units", "mesh_origin", "chambers", "calibration", "operating_pressure"});
    fact::Constraint k;
    k.name = rd.string(rd.require(c, "name", field), field + ".name");
    if (byName.count(k.name)) rd.fail(c["name"], field + ".name", "duplicate constraint name '" + k.name + "'");
    if (c["kind"]) {
      const std::string kind = rd.string(c["kind"], field + ".kind");
      if (kind == "wire") k.kind = fact::ConstraintKind::Wire;
      else if (kind == "tca") k.kind = fact::ConstraintKind::Tca;
      else rd.fail(c["kind"], field + ".kind", "unknown kind '" + kind + "' (expected wire or tca)");
    }
    k.groundEnd = rd.vec3(rd.require(c, "from", field), field + ".from", Dimension::Length, U);
    k.stageEnd = rd.vec3(rd.require(c, "to", field), field + ".to", Dimension::Length, U);
    const double d = rd.quantity(rd.require(c, "diameter", field), field + ".diameter", Dimension::Length, U);
    if (!(d >= 1e-9)) rd.fail(c["diameter"], field + ".diameter", "the diameter must be at least 1 nm");
    const std::string mat = rd.string(rd.require(c, "material", field), field + ".material");
    const auto m = materials.find(mat);
    if (m == materials.end()) rd.fail(c["material"], field + ".material", "unknown material '" + mat + "' (define it under materials:)");
    k.section = fact::BeamSection::roundRod(d, m->second.E, m->second.G);
    k.massPerLength = m->second.density * M_PI * d * d / 4.0;
    if (c["active"]) k.active = rd.boolean(c["active"], field + ".active");
    if (const YAML::Node ls = c["loads"]) {
      if (!ls.IsSequence() || ls.size() == 0) rd.fail(ls, field + ".loads", "expected a non-empty list of loads");
      k.loads.clear();
      for (std::size_t j = 0; j < ls.size(); ++j) {
        const YAML::Node l = ls[j];
        const std::string lf = Reader::index(field + ".loads", j);
        fact::LoadSpec spec;
        if (l.IsScalar()) {
          if (l.Scalar() != "axial") rd.fail(l, lf, "expected 'axial', {force: [x, y, z], q: length} or {moment: [x, y, z]}");
        } else {
          rd.expectMap(l, lf, {"force", "moment", "q", "label"});
          if (l["force"] && l["moment"]) rd.fail(l, lf, "a load is either a force or a moment, not both");
          if (l["force"]) {
            spec.kind = fact::LoadSpec::Kind::Force;
            spec.direction = rd.vec3(l["force"], lf + ".force", Dimension::Number, U);  // a direction
            if (l["q"]) spec.q = rd.quantity(l["q"], lf + ".q", Dimension::Length, U);
          } else if (l["moment"]) {
            spec.kind = fact::LoadSpec::Kind::Moment;
            spec.direction = rd.vec3(l["moment"], lf + ".moment", Dimension::Number, U);
            if (l["q"]) rd.fail(l["q"], lf + ".q", "q applies to force loads only");
          } else {
            rd.fail(l, lf, "expected force: [x, y, z] or moment: [x, y, z]");
          }
          if (!(spec.direction.norm() > 0)) rd.fail(l, lf, "the load direction must not be the zero vector");
          if (l["label"]) spec.label = rd.string(l["label"], lf + ".label");
        }
        k.loads.push_back(spec);
      }
    }
    TcaSpec tca;
    if (const YAML::Node ch = c["chambers"]) {
      if (k.kind != fact::ConstraintKind::Tca) rd.fail(ch, field + ".chambers", "only a TCA (kind: tca) has chambers");
      if (c["loads"]) rd.fail(ch, field + ".chambers", "a TCA with chambers imparts its three chamber loads: drop loads:");
      rd.expectMap(ch, field + ".chambers", {"offset", "phase", "diameter", "length", "force_scale"});
      tca.hasChambers = true;
      if (const YAML::Node fs = ch["force_scale"]) {
        if (!fs.IsSequence() || fs.size() != 3) rd.fail(fs, field + ".chambers.force_scale", "expected three numbers, one per chamber, e.g. [1, 1, 0.95]");
        for (std::size_t j = 0; j < 3; ++j) {
          const std::string f = field + ".chambers.force_scale[" + std::to_string(j) + "]";
          tca.forceScale[j] = rd.quantity(fs[j], f, Dimension::Number, U);
          if (!(tca.forceScale[j] > 0 && tca.forceScale[j] <= 10)) rd.fail(fs[j], f, "a chamber's force scale must be above 0 and at most 10");
        }
      }
      tca.chambers.radialOffset = rd.quantity(rd.require(ch, "offset", field + ".chambers"), field + ".chambers.offset", Dimension::Length, U);
      if (!(tca.chambers.radialOffset > 0 && tca.chambers.radialOffset < 0.5 * d))
        rd.fail(ch["offset"], field + ".chambers.offset", "the chamber offset must be positive and less than the TCA's radius");
      if (ch["phase"]) tca.chambers.phase = rd.quantity(ch["phase"], field + ".chambers.phase", Dimension::Angle, U);
      if (ch["diameter"]) {
        tca.chambers.diameter = rd.quantity(ch["diameter"], field + ".chambers.diameter", Dimension::Length, U);
        const double r = 0.5 * tca.chambers.diameter, off = tca.chambers.radialOffset;
        // Three chambers at 120 deg are sqrt(3) * offset apart; they must not touch each
        // other (or the axis) and must stay inside the wall.
        if (!(r > 0 && off + r < 0.5 * d && 2 * r < std::sqrt(3.0) * off))
          rd.fail(ch["diameter"], field + ".chambers.diameter", "the three chambers must fit inside the TCA without touching each other");
      }
      if (ch["length"]) {
        tca.chambers.effectiveLength = rd.quantity(ch["length"], field + ".chambers.length", Dimension::Length, U);
        if (!(tca.chambers.effectiveLength > 0 && tca.chambers.effectiveLength <= k.length()))
          rd.fail(ch["length"], field + ".chambers.length", "the effective chamber length must be positive and at most the TCA's length");
      }
      if ((k.stageEnd - k.groundEnd).norm() > 0) k.loads = fact::chamberLoads(k, tca.chambers);
    }
    if (c["calibration"]) {
      tca.calibration = rd.string(c["calibration"], field + ".calibration");
      if (!calibrationNames.count(tca.calibration)) rd.fail(c["calibration"], field + ".calibration", "no calibration named '" + tca.calibration + "' (define it under calibrations:)");
      if (!tca.hasChambers) rd.fail(c["calibration"], field + ".calibration", "a calibration drives chambers: give chambers: too");
    }
    const auto operatingPressure = [&](const YAML::Node& node, const std::string& where) {
      if (tca.calibration.empty()) rd.fail(node, where, "an operating pressure needs a TCA with chambers: and a calibration:");
      const double p = rd.quantity(node, where, Dimension::Pressure, U);
      for (const CalibrationSpec& cal : s.calibrations)
        if (cal.name == tca.calibration && (p < cal.points.front().pressure || p > cal.points.back().pressure))
          rd.fail(node, where, "the operating pressure must lie within calibration '" + cal.name + "' (" +
                                   fmt::format("{:g} to {:g} {}", U.fromSi(cal.points.front().pressure, Dimension::Pressure), U.fromSi(cal.points.back().pressure, Dimension::Pressure),
                                               U.label(Dimension::Pressure)) + ")");
      return p;
    };
    if (c["operating_pressure"]) {
      tca.operatingPressure = operatingPressure(c["operating_pressure"], field + ".operating_pressure");
    } else if (const YAML::Node op = root["operating_point"]; op && op.IsMap() && op["pressure"] && !tca.calibration.empty()) {
      tca.operatingPressure = operatingPressure(op["pressure"], "operating_point.pressure");
    }
    s.tcas.push_back(tca);
    byName[k.name] = i;
    s.constraintMeshes.push_back(meshRef(rd, c, field, path, U));
    s.mechanism.constraints.push_back(k);
    s.constraintLocations.push_back(rd.at(c));
  }

  // operating_point, and the mechanism checked as the analysis would check it.
  void readOperatingPoint() {
    if (const YAML::Node op = root["operating_point"]) {
      rd.expectMap(op, "operating_point", {"pressure"});
      rd.require(op, "pressure", "operating_point");
      if (std::none_of(s.tcas.begin(), s.tcas.end(), [](const TcaSpec& t) { return t.operatingPressure.has_value(); }))
        rd.fail(op, "operating_point", "no TCA has chambers: and a calibration: to hold an operating pressure");
    }

    // Catch mechanisms the analysis would reject, and say where they are in the file.
    try {
      fact::validate(s.mechanism);
    } catch (const fact::MechanismError& e) {
      const std::size_t i = e.constraint();
      if (i == fact::MechanismError::npos) throw SceneError({path, 0, 0}, "constraints", e.what());
      throw SceneError(s.constraintLocations[i], Reader::index("constraints", i), e.what());
    }
  }

  // measured_motions: three stage points before and after.
  void readMeasuredMotions() {
    const UnitSystem& U = s.units;
    if (const YAML::Node mm = root["measured_motions"]) {
      if (!mm.IsSequence()) rd.fail(mm, "measured_motions", "expected a list of {name, before, after}");
      for (std::size_t i = 0; i < mm.size(); ++i) {
        const YAML::Node m = mm[i];
        const std::string field = Reader::index("measured_motions", i);
        rd.expectMap(m, field, {"name", "before", "after", "pressure"});
        MeasuredMotion mo;
        mo.name = rd.string(rd.require(m, "name", field), field + ".name");
        if (motionNames.count(mo.name)) rd.fail(m["name"], field + ".name", "duplicate measured motion '" + mo.name + "'");
        mo.before = points(rd, rd.require(m, "before", field), field + ".before", U);
        mo.after = points(rd, rd.require(m, "after", field), field + ".after", U);
        if (m["pressure"]) mo.pressure = rd.quantity(m["pressure"], field + ".pressure", Dimension::Pressure, U);
        mo.where = rd.at(m);
        motionNames.insert(mo.name);
        s.measured.push_back(mo);
      }
    }
  }

  // actuation: a load given, matched to a rotation or a measured motion, chamber pressures, or a twist to solve for.
  void readActuation() {
    const UnitSystem& U = s.units;
    if (const YAML::Node as = root["actuation"]) {
      if (!as.IsSequence()) rd.fail(as, "actuation", "expected a list of actuation entries");
      for (std::size_t i = 0; i < as.size(); ++i) {
        const YAML::Node a = as[i];
        const std::string field = Reader::index("actuation", i);
        rd.expectMap(a, field, {"name", "constraint", "load", "force", "moment", "match_rotation", "match_motion", "pressures", "solve_twist"});
        ActuationSpec spec;
        spec.where = rd.at(a);
        spec.name = rd.string(rd.require(a, "name", field), field + ".name");
        if (const YAML::Node st = a["solve_twist"]) {
          // The chamber pressures of every TCA that produce this twist: no single constraint.
          for (const char* other : {"constraint", "load", "force", "moment", "match_rotation", "match_motion", "pressures"})
            if (a[other]) rd.fail(a[other], field + "." + other, "solve_twist drives every active constraint together: drop " + std::string(other) + ":");
          if (!st.IsSequence() || st.size() != 6) rd.fail(st, field + ".solve_twist", "expected a twist [w1, w2, w3, v1, v2, v3] (rad and length)");
          fact::Vec3 w, v;
          for (std::size_t k = 0; k < 3; ++k) {
            w[static_cast<Eigen::Index>(k)] = rd.quantity(st[k], Reader::index(field + ".solve_twist", k), Dimension::Angle, U);
            v[static_cast<Eigen::Index>(k)] = rd.quantity(st[k + 3], Reader::index(field + ".solve_twist", k + 3), Dimension::Length, U);
          }
          spec.desired = fact::Twist(w, v);
          // With chambered TCAs the unknowns are chamber pressures; otherwise they are the
          // load magnitudes of every active constraint (Eq. 16).
          bool anyChambers = false;
          for (const TcaSpec& t : s.tcas) anyChambers = anyChambers || (t.hasChambers && !t.calibration.empty());
          spec.mode = anyChambers ? ActuationSpec::Mode::SolvePressures : ActuationSpec::Mode::SolveLoads;
          if (spec.desired.vector().norm() == 0.0) rd.fail(st, field + ".solve_twist", "the twist is zero: there is no motion to solve for");
          s.actuation.push_back(spec);
          continue;
        }
        const std::string cname = rd.string(rd.require(a, "constraint", field), field + ".constraint");
        const auto c = byName.find(cname);
        if (c == byName.end()) rd.fail(a["constraint"], field + ".constraint", "no constraint named '" + cname + "'");
        spec.constraint = c->second;
        const fact::Constraint& k = s.mechanism.constraints[spec.constraint];
        if (!k.active) rd.fail(a["constraint"], field + ".constraint", "constraint '" + cname + "' is passive (active: false)");
        if (a["load"]) {
          const int j = rd.integer(a["load"], field + ".load");
          if (j < 1 || static_cast<std::size_t>(j) > k.loads.size())
            rd.fail(a["load"], field + ".load", "load " + std::to_string(j) + " does not exist (constraint '" + cname + "' has " + std::to_string(k.loads.size()) + ", numbered from 1)");
          spec.load = static_cast<std::size_t>(j - 1);
        }
        const TcaSpec& tca = s.tcas[spec.constraint];
        spec.allChambers = tca.hasChambers && !a["load"];
        const bool isMoment = k.loads[spec.load].kind == fact::LoadSpec::Kind::Moment;
        const int given = (a["force"] ? 1 : 0) + (a["moment"] ? 1 : 0) + (a["match_rotation"] ? 1 : 0) + (a["match_motion"] ? 1 : 0) + (a["pressures"] ? 1 : 0);
        if (given != 1) rd.fail(a, field, "give exactly one of force (or moment, for a moment load), match_rotation, match_motion, pressures");
        if (a["pressures"]) {
          const YAML::Node ps = a["pressures"];
          if (!tca.hasChambers || tca.calibration.empty())
            rd.fail(ps, field + ".pressures", "pressures drive a TCA with chambers: and a calibration:");
          if (a["load"]) rd.fail(a["load"], field + ".load", "pressures set all three chambers: drop load:");
          if (!ps.IsSequence() || ps.size() != 3) rd.fail(ps, field + ".pressures", "expected three chamber pressures [p1, p2, p3]");
          for (std::size_t c3 = 0; c3 < 3; ++c3) {
            spec.pressures[c3] = rd.quantity(ps[c3], Reader::index(field + ".pressures", c3), Dimension::Pressure, U);
            if (spec.pressures[c3] < 0) rd.fail(ps[c3], Reader::index(field + ".pressures", c3), "chamber pressures cannot be negative: chambers can only push");
          }
          spec.mode = ActuationSpec::Mode::Pressures;
          spec.allChambers = false;
        } else if (a["force"]) {
          if (isMoment) rd.fail(a["force"], field + ".force", "this load is a pure moment: give moment: instead");
          spec.value = rd.quantity(a["force"], field + ".force", Dimension::Force, U);
        } else if (a["moment"]) {
          if (!isMoment) rd.fail(a["moment"], field + ".moment", "this load is a force: give force: instead");
          spec.value = rd.quantity(a["moment"], field + ".moment", Dimension::Moment, U);
        } else if (a["match_rotation"]) {
          spec.mode = ActuationSpec::Mode::MatchRotation;
          spec.value = rd.quantity(a["match_rotation"], field + ".match_rotation", Dimension::Angle, U);
        } else {
          spec.mode = ActuationSpec::Mode::MatchMotion;
          spec.motion = rd.string(a["match_motion"], field + ".match_motion");
          if (!motionNames.count(spec.motion)) rd.fail(a["match_motion"], field + ".match_motion", "no measured motion named '" + spec.motion + "'");
        }
        s.actuation.push_back(spec);
      }
    }
  }

  // views: cameras, extents, what each shows.
  void readViews() {
    const UnitSystem& U = s.units;
    if (const YAML::Node vs = root["views"]) {
      if (!vs.IsSequence()) rd.fail(vs, "views", "expected a list of views");
      std::set<std::string> viewNames;
      std::set<std::string> motionsKnown = motionNames;
      for (const ActuationSpec& a : s.actuation) motionsKnown.insert(a.name);
      for (const MeasuredMotion& m : s.measured) motionsKnown.insert(m.name + " [exact finite screw]");  // reported beside each measurement
      for (std::size_t i = 0; i < vs.size(); ++i) {
        const YAML::Node v = vs[i];
        const std::string field = Reader::index("views", i);
        rd.expectMap(v, field, {"name", "camera", "extent", "show", "motions", "exaggeration", "size", "cutaway", "crop", "markers", "labels", "model", "workspace"});
        ViewSpec view;
        view.where = rd.at(v);
        if (v["model"]) view.model = modelName(rd, v["model"], field + ".model");
        view.name = rd.fileName(rd.require(v, "name", field), field + ".name", "view");
        if (viewNames.count(view.name)) rd.fail(v["name"], field + ".name", "duplicate view name '" + view.name + "'");
        viewNames.insert(view.name);
        if (const YAML::Node c = v["camera"]) {
          const std::string cf = field + ".camera";
          rd.expectMap(c, cf, {"position", "look_at", "up", "fov", "ortho"});
          view.hasCamera = true;
          view.eye = rd.vec3(rd.require(c, "position", cf), cf + ".position", Dimension::Length, U);
          view.target = rd.vec3(rd.require(c, "look_at", cf), cf + ".look_at", Dimension::Length, U);
          if (c["up"]) view.up = rd.vec3(c["up"], cf + ".up", Dimension::Number, U);
          if ((view.target - view.eye).norm() <= 0.0) rd.fail(c, cf, "position and look_at coincide");
          if ((view.target - view.eye).normalized().cross(view.up).norm() < 1e-6) rd.fail(c, cf + ".up", "up must not be parallel to the viewing direction");
          if (c["fov"] && c["ortho"]) rd.fail(c, cf, "give fov (perspective) or ortho (orthographic height), not both");
          if (c["fov"]) {
            view.fovDegrees = rd.quantity(c["fov"], cf + ".fov", Dimension::Angle, U) * 180.0 / M_PI;
            if (!(view.fovDegrees > 0.5 && view.fovDegrees < 170.0)) rd.fail(c["fov"], cf + ".fov", "the field of view must lie between 0.5 and 170 deg");
          }
          if (c["ortho"]) {
            view.orthoHeight = rd.quantity(c["ortho"], cf + ".ortho", Dimension::Length, U);
            if (!(view.orthoHeight > 0.0)) rd.fail(c["ortho"], cf + ".ortho", "the orthographic height must be positive");
          }
        }
        if (const YAML::Node e = v["extent"]) {
          const std::string ef = field + ".extent";
          rd.expectMap(e, ef, {"min", "max"});
          view.hasExtent = true;
          view.extentMin = rd.vec3(rd.require(e, "min", ef), ef + ".min", Dimension::Length, U);
          view.extentMax = rd.vec3(rd.require(e, "max", ef), ef + ".max", Dimension::Length, U);
          if (!((view.extentMax - view.extentMin).array() > 0.0).all()) rd.fail(e, ef, "max must exceed min on every axis");
        }
        if (const YAML::Node sh = v["show"]) {
          if (!sh.IsSequence()) rd.fail(sh, field + ".show", "expected a list such as [mechanism, freedom_space, constraint_space, afs]");
          view.mechanism = false;
          for (std::size_t k = 0; k < sh.size(); ++k) {
            const std::string what = rd.string(sh[k], Reader::index(field + ".show", k));
            if (what == "mechanism") view.mechanism = true;
            else if (what == "freedom_space") view.freedomSpace = true;
            else if (what == "constraint_space") view.constraintSpace = true;
            else if (what == "afs") view.afs = true;
            else rd.fail(sh[k], Reader::index(field + ".show", k), "unknown item '" + what + "' (expected mechanism, freedom_space, constraint_space or afs)");
          }
        }
        if (const YAML::Node ms = v["motions"]) {
          if (!ms.IsSequence()) rd.fail(ms, field + ".motions", "expected a list of motion names");
          for (std::size_t k = 0; k < ms.size(); ++k) {
            const std::string name = rd.string(ms[k], Reader::index(field + ".motions", k));
            if (!motionsKnown.count(name)) rd.fail(ms[k], Reader::index(field + ".motions", k), "no actuation entry or measured motion named '" + name + "'");
            view.motions.push_back(name);
          }
        }
        if (v["cutaway"]) view.cutaway = rd.boolean(v["cutaway"], field + ".cutaway");
        if (v["crop"]) view.crop = rd.boolean(v["crop"], field + ".crop");
        if (const YAML::Node mk = v["markers"]) {
          if (!mk.IsSequence()) rd.fail(mk, field + ".markers", "expected a list of points [[x, y, z], ...]");
          for (std::size_t k = 0; k < mk.size(); ++k) view.markers.push_back(rd.vec3(mk[k], Reader::index(field + ".markers", k), Dimension::Length, U));
        }
        if (const YAML::Node lb = v["labels"]) {
          if (!lb.IsSequence()) rd.fail(lb, field + ".labels", "expected a list of {text, at: [x, y, z]}");
          for (std::size_t k = 0; k < lb.size(); ++k) {
            const std::string lf = Reader::index(field + ".labels", k);
            rd.expectMap(lb[k], lf, {"text", "at"});
            view.labels.emplace_back(rd.string(rd.require(lb[k], "text", lf), lf + ".text"), rd.vec3(rd.require(lb[k], "at", lf), lf + ".at", Dimension::Length, U));
          }
        }
        if (const YAML::Node ws = v["workspace"]) {
          const std::string wf = field + ".workspace";
          rd.expectMap(ws, wf, {"actuate", "samples", "grid", "point"});
          ViewSpec::Workspace w;
          w.where = rd.at(ws);
          if (const YAML::Node ac = ws["actuate"]) {
            if (!ac.IsSequence()) rd.fail(ac, wf + ".actuate", "expected a list of NAME=a:b ranges, as --actuate takes them");
            for (std::size_t k = 0; k < ac.size(); ++k) {
              const std::string a = rd.string(ac[k], Reader::index(wf + ".actuate", k));
              if (a.find('=') == std::string::npos || a.find(':') == std::string::npos)
                rd.fail(ac[k], Reader::index(wf + ".actuate", k), "expected NAME=a:b (an actuator and its range, as --actuate takes them)");
              w.actuate.push_back(a);
            }
          }
          if (ws["samples"] && ws["grid"]) rd.fail(ws, wf, "give samples or grid, not both");
          if (ws["samples"]) {
            const int n = rd.integer(ws["samples"], wf + ".samples");
            if (n < 1 || n > 1000000) rd.fail(ws["samples"], wf + ".samples", "between 1 and 1,000,000 samples (a view is drawn from them; more belong to `factstudio workspace`)");
            w.samples = static_cast<std::size_t>(n);
          }
          if (ws["grid"]) {
            w.grid = rd.integer(ws["grid"], wf + ".grid");
            if (w.grid < 2 || w.grid > 1000) rd.fail(ws["grid"], wf + ".grid", "between 2 and 1000 levels per axis");
          }
          if (ws["point"]) w.point = rd.vec3(ws["point"], wf + ".point", Dimension::Length, U);
          view.workspace = w;
        }
        if (v["exaggeration"]) {
          view.exaggeration = rd.quantity(v["exaggeration"], field + ".exaggeration", Dimension::Number, U);
          if (!(view.exaggeration > 0.0)) rd.fail(v["exaggeration"], field + ".exaggeration", "must be positive");
        }
        if (const YAML::Node sz = v["size"]) {
          if (!sz.IsSequence() || sz.size() != 2) rd.fail(sz, field + ".size", "expected [width, height] in pixels");
          view.width = rd.integer(sz[0], field + ".size[0]");
          view.height = rd.integer(sz[1], field + ".size[1]");
          if (view.width < 1 || view.height < 1 || view.width > 16384 || view.height > 16384)
            rd.fail(sz, field + ".size", "width and height must be between 1 and 16384 pixels");
        }
        s.views.push_back(view);
      }
    }
  }

  // animations and turntables, which name views and actuation entries.
  void readOutputs() {
    const UnitSystem& U = s.units;
    const OutputFields out{rd, s.views};
    if (const YAML::Node an = root["animations"]) {
      if (!an.IsSequence()) rd.fail(an, "animations", "expected a list of {name, actuation, sweep, frames, view}");
      for (std::size_t i = 0; i < an.size(); ++i) {
        const YAML::Node a = an[i];
        const std::string field = Reader::index("animations", i);
        rd.expectMap(a, field, {"name", "actuation", "sweep", "frames", "view", "exaggeration", "format", "model"});
        Scene::AnimationSpec spec;
        spec.where = rd.at(a);
        if (a["model"]) spec.model = modelName(rd, a["model"], field + ".model");
        spec.name = out.name(a, field, "animation");
        spec.actuation = rd.string(rd.require(a, "actuation", field), field + ".actuation");
        spec.sweep = rd.string(rd.require(a, "sweep", field), field + ".sweep");
        out.frames(a, field, spec.frames);
        out.view(a, field, spec.view);
        if (a["exaggeration"]) {
          spec.exaggeration = rd.quantity(a["exaggeration"], field + ".exaggeration", Dimension::Number, U);
          if (!(spec.exaggeration > 0)) rd.fail(a["exaggeration"], field + ".exaggeration", "must be positive");
        }
        out.format(a, field, spec.format);
        s.animations.push_back(spec);
      }
    }
    if (const YAML::Node tt = root["turntables"]) {
      if (!tt.IsSequence()) rd.fail(tt, "turntables", "expected a list of {name, view, frames, format}");
      for (std::size_t i = 0; i < tt.size(); ++i) {
        const YAML::Node t = tt[i];
        const std::string field = Reader::index("turntables", i);
        rd.expectMap(t, field, {"name", "view", "frames", "format"});
        Scene::TurntableSpec spec;
        spec.where = rd.at(t);
        spec.name = out.name(t, field, "turntable");
        out.view(t, field, spec.view);
        out.frames(t, field, spec.frames);
        out.format(t, field, spec.format);
        s.turntables.push_back(spec);
      }
    }
    if (const YAML::Node ps = root["panels"]) {
      if (!ps.IsSequence()) rd.fail(ps, "panels", "expected a list of {name, views, columns, captions}");
      for (std::size_t i = 0; i < ps.size(); ++i) {
        const YAML::Node p = ps[i];
        const std::string field = Reader::index("panels", i);
        rd.expectMap(p, field, {"name", "views", "columns", "captions"});
        Scene::PanelSpec spec;
        spec.where = rd.at(p);
        spec.name = out.name(p, field, "panel");
        for (const ViewSpec& v : s.views)
          if (v.name == spec.name) rd.fail(p["name"], field + ".name", "a view has this name too: their images would be one file");
        const YAML::Node vs = rd.require(p, "views", field);
        if (!vs.IsSequence() || vs.size() == 0 || vs.size() > 26) rd.fail(vs, field + ".views", "expected a list of 1 to 26 view names");
        for (std::size_t k = 0; k < vs.size(); ++k) {
          const std::string vf = Reader::index(field + ".views", k), name = rd.string(vs[k], vf);
          if (std::none_of(s.views.begin(), s.views.end(), [&](const ViewSpec& v) { return v.name == name; })) rd.fail(vs[k], vf, "no view named '" + name + "'");
          spec.views.push_back(name);
        }
        if (p["columns"]) {
          spec.columns = rd.integer(p["columns"], field + ".columns");
          if (spec.columns < 1 || spec.columns > static_cast<int>(spec.views.size()))
            rd.fail(p["columns"], field + ".columns", "must be between 1 and the number of views (" + std::to_string(spec.views.size()) + ")");
        }
        if (const YAML::Node cs = p["captions"]) {
          if (!cs.IsSequence() || cs.size() != spec.views.size())
            rd.fail(cs, field + ".captions", "expected one caption per view (" + std::to_string(spec.views.size()) + ")");
          for (std::size_t k = 0; k < cs.size(); ++k) spec.captions.push_back(rd.string(cs[k], Reader::index(field + ".captions", k)));
        }
        s.panels.push_back(spec);
      }
    }
  }

};

}  // namespace

Scene parseScene(const std::string& text, const std::string& path, const std::vector<SceneOverride>& overrides) {
  return parseScene(detail::parseYaml(text, path, "scene file"), path, overrides);
}

Scene readLiteralScene(const YAML::Node& tree, const std::string& path, const ExpandedScene& expansion) {
  try {
    if (!expansion.expanded) return SceneReader(tree, path, nullptr).read();
    Scene scene = SceneReader(tree, path, expansion.sources).read();
    scene.includes = expansion.included;
    return scene;
  } catch (const YAML::Exception& e) {
    throw SceneError({path, e.mark.line + 1, e.mark.column + 1}, "", "cannot read this YAML: " + e.msg);
  }
}

Scene parseScene(YAML::Node tree, const std::string& path, const std::vector<SceneOverride>& overrides) {
  try {
    // The overrides change `tree` itself (yaml-cpp's copies lose the lines errors name), and
    // come first: `--set parameters.R=1.6in` changes what the expansion computes, and
    // `--set constraints[1].diameter=0.6` the second leg of the expanded scene.
    const LiteralScene literal = literalScene(tree, path, overrides);
    return readLiteralScene(literal.tree, path, literal.expansion);
  } catch (const YAML::Exception& e) {
    // Whatever yaml-cpp still objects to is the file's, at its line: never an internal error.
    throw SceneError({path, e.mark.line + 1, e.mark.column + 1}, "", "cannot read this YAML: " + e.msg);
  }
}

bool looksLikeScene(const std::string& path) {
  try {
    const YAML::Node root = YAML::LoadFile(path);
    // A parametric scene may take its constraints from an include; a part has no name.
    return !root.IsMap() || root["constraints"] || (root["include"] && root["name"]);
  } catch (const YAML::Exception&) {
    return true;
  }
}

Scene loadScene(const std::string& path, const std::vector<SceneOverride>& overrides) {
  if (path == "-") {
    return parseScene(detail::readStandardInput("scene"), "<stdin>", overrides);
  }
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw SceneError({path, 0, 0}, "", "this is a folder, not a scene file (`figures --scenes " + path + "` renders every scene in a folder)");
  return parseScene(detail::readTextFile(path, "scene file"), path, overrides);
}

}  // namespace app
