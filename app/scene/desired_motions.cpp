#include "app/scene/desired_motions.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "app/scene/yaml_reader.h"
#include "fact/screw.h"

namespace app {

namespace {

// "key=a,b,c;key=x" -> {key: "a,b,c", ...}, rejecting keys not in `allowed`.
std::map<std::string, std::string> keyValues(const std::string& text, const std::string& option, const std::vector<std::string>& allowed) {
  std::map<std::string, std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ';')) {
    const auto eq = item.find('=');
    std::string key = item.substr(0, eq);
    key.erase(0, key.find_first_not_of(" \t"));
    key.erase(key.find_last_not_of(" \t") + 1);
    if (key.empty() && eq == std::string::npos) continue;
    if (eq == std::string::npos) throw UnitError(option + ": expected key=value, got \"" + item + "\"");
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw UnitError(option + ": unknown key '" + key + "' (expected " + list + ")");
    }
    out[key] = item.substr(eq + 1);
  }
  return out;
}

fact::Vec3 triple(const std::string& text, const std::string& what, Dimension dim, const UnitSystem& u) {
  std::string t = text;
  for (char& ch : t)
    if (ch == ',' || ch == '[' || ch == ']') ch = ' ';
  std::istringstream in(t);
  fact::Vec3 v;
  std::string item;
  int k = 0;
  while (in >> item) {
    if (k == 3) throw UnitError(what + ": expected three numbers X,Y,Z, got \"" + text + "\"");
    v[k++] = parseQuantity(item, dim, u);
  }
  if (k != 3) throw UnitError(what + ": expected three numbers X,Y,Z, got \"" + text + "\"");
  return v;
}

fact::Vec3 direction(const fact::Vec3& v, const std::string& what) {
  if (!(v.norm() > 0.0)) throw UnitError(what + ": the direction is zero");
  return v.normalized();
}

std::string fmtLength(const fact::Vec3& p, const UnitSystem& u) {
  const fact::Vec3 x = p / u.metresPerLength;
  const auto c = [](double v) { return std::abs(v) < 5e-13 ? 0.0 : v; };
  return fmt::format("({:.6g}, {:.6g}, {:.6g}) {}", c(x.x()), c(x.y()), c(x.z()), u.length);
}

std::string fmtDir(const fact::Vec3& d) {
  const auto c = [](double v) { return std::abs(v) < 5e-13 ? 0.0 : v; };
  return fmt::format("({:.4g}, {:.4g}, {:.4g})", c(d.x()), c(d.y()), c(d.z()));
}

DesiredMotion rotation(const fact::Vec3& axis, const fact::Vec3& point, double pitch, const UnitSystem& u) {
  DesiredMotion m;
  m.twist = fact::Twist::screw(point, axis, pitch, 1.0);
  m.description = pitch == 0.0 ? "rotation about " + fmtDir(axis) + " through " + fmtLength(point, u)
                               : fmt::format("screw about {} through {}, pitch {:.6g} {}/rad", fmtDir(axis), fmtLength(point, u), pitch / u.metresPerLength, u.length);
  return m;
}

DesiredMotion translation(const fact::Vec3& d) {
  DesiredMotion m;
  m.twist = fact::Twist::translation(d);
  m.description = "translation along " + fmtDir(d);
  return m;
}

}  // namespace

DesiredMotion parseRotationOption(const std::string& text, const UnitSystem& u) {
  const auto kv = keyValues(text, "--rotation", {"axis", "point"});
  if (!kv.count("axis")) throw UnitError("--rotation: missing axis=X,Y,Z (e.g. 'axis=1,0,0;point=0,0,0.025')");
  const fact::Vec3 axis = direction(triple(kv.at("axis"), "--rotation axis", Dimension::Number, u), "--rotation axis");
  const fact::Vec3 point = kv.count("point") ? triple(kv.at("point"), "--rotation point", Dimension::Length, u) : fact::Vec3::Zero();
  return rotation(axis, point, 0.0, u);
}

DesiredMotion parseTranslationOption(const std::string& text, const UnitSystem& u) {
  return translation(direction(triple(text, "--translation", Dimension::Number, u), "--translation"));
}

DesiredMotion parseScrewOption(const std::string& text, const UnitSystem& u) {
  const auto kv = keyValues(text, "--screw", {"axis", "point", "pitch"});
  if (!kv.count("axis") || !kv.count("pitch")) throw UnitError("--screw: needs axis=X,Y,Z and pitch=P (e.g. 'axis=0,0,1;point=0,0,0;pitch=0.002')");
  const fact::Vec3 axis = direction(triple(kv.at("axis"), "--screw axis", Dimension::Number, u), "--screw axis");
  const fact::Vec3 point = kv.count("point") ? triple(kv.at("point"), "--screw point", Dimension::Length, u) : fact::Vec3::Zero();
  return rotation(axis, point, parseQuantity(kv.at("pitch"), Dimension::Length, u), u);
}

std::vector<DesiredMotion> allSixMotions(const UnitSystem& u) {
  std::vector<DesiredMotion> out;
  for (int k = 0; k < 3; ++k) out.push_back(rotation(fact::Vec3::Unit(k), fact::Vec3::Zero(), 0.0, u));
  for (int k = 0; k < 3; ++k) out.push_back(translation(fact::Vec3::Unit(k)));
  return out;
}

SynthesisRequest loadMotionsFile(const std::string& path) {
  detail::Reader rd(path);
  const YAML::Node root = detail::parseYaml(detail::readTextFile(path, "motions file"), path, "motions file");
  rd.expectMap(root, "", {"units", "size", "material", "extra_constraints", "motions"});
  SynthesisRequest r;
  if (const YAML::Node u = root["units"]) {
    rd.expectMap(u, "units", {"length", "force"});
    try {
      r.units = UnitSystem::make(u["length"] ? rd.string(u["length"], "units.length") : "m", u["force"] ? rd.string(u["force"], "units.force") : "N");
    } catch (const UnitError& e) {
      rd.fail(u, "units", e.what());
    }
  }
  const UnitSystem& U = r.units;
  if (const YAML::Node s = root["size"]) {
    r.options.size = rd.quantity(s, "size", Dimension::Length, U);
    if (!(r.options.size > 0.0)) rd.fail(s, "size", "must be positive");
    r.sizeGiven = true;
  }
  if (const YAML::Node m = root["material"]) {
    rd.expectMap(m, "material", {"E", "G"});
    r.options.youngsModulus = rd.quantity(rd.require(m, "E", "material"), "material.E", Dimension::Pressure, U);
    r.options.shearModulus = rd.quantity(rd.require(m, "G", "material"), "material.G", Dimension::Pressure, U);
    if (!(r.options.youngsModulus > 0.0)) rd.fail(m["E"], "material.E", "must be positive");
    if (!(r.options.shearModulus > 0.0)) rd.fail(m["G"], "material.G", "must be positive");
  }
  if (const YAML::Node e = root["extra_constraints"]) {
    r.options.extraConstraints = rd.integer(e, "extra_constraints");
    if (r.options.extraConstraints < 0 || r.options.extraConstraints > 6) rd.fail(e, "extra_constraints", "must be between 0 and 6");
  }
  const YAML::Node ms = rd.require(root, "motions", "");
  if (!ms.IsSequence() || ms.size() == 0) rd.fail(ms, "motions", "expected a list of motions, each a rotation, translation, screw or twist");
  for (std::size_t i = 0; i < ms.size(); ++i) {
    const YAML::Node m = ms[i];
    const std::string field = detail::Reader::index("motions", i);
    rd.expectMap(m, field, {"name", "rotation", "translation", "screw", "twist"});
    int kinds = 0;
    for (const char* k : {"rotation", "translation", "screw", "twist"}) kinds += m[k] ? 1 : 0;
    if (kinds != 1) rd.fail(m, field, "give exactly one of rotation, translation, screw or twist");
    DesiredMotion d;
    if (const YAML::Node rot = m["rotation"] ? m["rotation"] : m["screw"]) {
      const std::string f = field + (m["rotation"] ? ".rotation" : ".screw");
      rd.expectMap(rot, f, m["rotation"] ? std::set<std::string>{"axis", "point"} : std::set<std::string>{"axis", "point", "pitch"});
      const fact::Vec3 axis = rd.vec3(rd.require(rot, "axis", f), f + ".axis", Dimension::Number, U);
      if (!(axis.norm() > 0.0)) rd.fail(rot["axis"], f + ".axis", "the axis is zero");
      const fact::Vec3 point = rot["point"] ? rd.vec3(rot["point"], f + ".point", Dimension::Length, U) : fact::Vec3::Zero();
      const double pitch = m["screw"] ? rd.quantity(rd.require(rot, "pitch", f), f + ".pitch", Dimension::Length, U) : 0.0;
      d = rotation(axis.normalized(), point, pitch, U);
    } else if (const YAML::Node t = m["translation"]) {
      const fact::Vec3 v = rd.vec3(t, field + ".translation", Dimension::Number, U);
      if (!(v.norm() > 0.0)) rd.fail(t, field + ".translation", "the direction is zero");
      d = translation(v.normalized());
    } else {
      const YAML::Node tw = m["twist"];
      if (!tw.IsSequence() || tw.size() != 6) rd.fail(tw, field + ".twist", "expected a twist [w1, w2, w3, v1, v2, v3] (rad and length)");
      fact::Vec3 w, v;
      for (std::size_t k = 0; k < 3; ++k) {
        w[static_cast<Eigen::Index>(k)] = rd.quantity(tw[k], detail::Reader::index(field + ".twist", k), Dimension::Angle, U);
        v[static_cast<Eigen::Index>(k)] = rd.quantity(tw[k + 3], detail::Reader::index(field + ".twist", k + 3), Dimension::Length, U);
      }
      if (w.norm() == 0.0 && v.norm() == 0.0) rd.fail(tw, field + ".twist", "the twist is zero");
      d.twist = fact::Twist(w, v);
      d.description = "twist [" + fmtDir(w) + " rad; " + fmtLength(v, U) + "]";
    }
    if (m["name"]) d.name = rd.string(m["name"], field + ".name");
    r.motions.push_back(d);
  }
  return r;
}

void finishRequest(SynthesisRequest& r) {
  if (r.motions.empty()) throw UnitError("no desired motions: give --rotation, --translation, --screw, --all or --motions FILE");
  for (std::size_t k = 0; k < r.motions.size(); ++k) {
    DesiredMotion& m = r.motions[k];
    if (m.name.empty()) {
      const fact::ScrewParameters sp = fact::decompose(m.twist, 1.0);
      const char* kind = sp.kind == fact::ScrewParameters::Kind::Translation ? "translation" : std::abs(sp.pitch) < 1e-12 ? "rotation" : "screw";
      m.name = fmt::format("T{} ({})", k + 1, kind);
    }
  }
  if (!r.sizeGiven) {
    // Where the AFS sits relative to the origin sets the scale of the design.
    std::vector<fact::Twist> t;
    for (const DesiredMotion& m : r.motions) t.push_back(m.twist);
    const fact::FactType type = fact::classify(fact::spanOf(t, r.options.size));
    double distance = 0.0;
    if (type.geometry.point) distance = type.geometry.point->norm();
    r.options.size = distance > 1e-9 ? 2.0 * distance : 0.05;
  }
}

}  // namespace app
