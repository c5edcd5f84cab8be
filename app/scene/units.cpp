#include "app/scene/units.h"

#include <fmt/format.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace app {
namespace {

struct UnitDef {
  const char* name;
  Dimension dim;
  double si;
};

constexpr double kInch = 0.0254;
constexpr double kPoundForce = 4.4482216152605;

constexpr std::array<UnitDef, 28> kUnits{{
    {"m", Dimension::Length, 1.0},
    {"cm", Dimension::Length, 1e-2},
    {"mm", Dimension::Length, 1e-3},
    {"in", Dimension::Length, kInch},
    {"ft", Dimension::Length, 0.3048},
    {"N", Dimension::Force, 1.0},
    {"mN", Dimension::Force, 1e-3},
    {"kN", Dimension::Force, 1e3},
    {"lbf", Dimension::Force, kPoundForce},
    {"Pa", Dimension::Pressure, 1.0},
    {"kPa", Dimension::Pressure, 1e3},
    {"MPa", Dimension::Pressure, 1e6},
    {"GPa", Dimension::Pressure, 1e9},
    {"psi", Dimension::Pressure, kPoundForce / (kInch * kInch)},
    {"rad", Dimension::Angle, 1.0},
    {"deg", Dimension::Angle, M_PI / 180.0},
    {"N*m", Dimension::Moment, 1.0},
    {"m/s^2", Dimension::Acceleration, 1.0},
    {"mm/s^2", Dimension::Acceleration, 1e-3},
    {"in/s^2", Dimension::Acceleration, kInch},
    {"ft/s^2", Dimension::Acceleration, 0.3048},
    {"g0", Dimension::Acceleration, 9.80665},  // standard gravity
    {"kg/m^3", Dimension::Density, 1.0},
    {"g/cm^3", Dimension::Density, 1e3},
    {"lb/in^3", Dimension::Density, 0.45359237 / (kInch * kInch * kInch)},
    {"kg", Dimension::Mass, 1.0},
    {"g", Dimension::Mass, 1e-3},
    {"lb", Dimension::Mass, 0.45359237},
}};

const UnitDef* findUnit(const std::string& name) {
  for (const UnitDef& u : kUnits)
    if (name == u.name) return &u;
  return nullptr;
}

}  // namespace

std::string dimensionName(Dimension dim) {
  switch (dim) {
    case Dimension::Length: return "length";
    case Dimension::Force: return "force";
    case Dimension::Pressure: return "pressure or modulus";
    case Dimension::Angle: return "angle";
    case Dimension::Moment: return "moment";
    case Dimension::Number: return "plain number";
    case Dimension::Acceleration: return "acceleration";
    case Dimension::Density: return "density";
    case Dimension::Mass: return "mass";
  }
  return "quantity";
}

std::string acceptedUnits(Dimension dim) {
  std::string out;
  for (const UnitDef& u : kUnits)
    if (u.dim == dim) out += (out.empty() ? "" : ", ") + std::string(u.name);
  if (dim == Dimension::Moment) out += " (or a force unit times a length unit, e.g. lbf*in)";
  if (dim == Dimension::Number) out = "no unit";
  return out;
}

UnitSystem UnitSystem::make(const std::string& length, const std::string& force, const std::string& pressure) {
  const UnitDef* l = findUnit(length);
  if (!l || l->dim != Dimension::Length)
    throw UnitError("unknown length unit '" + length + "' (expected one of: " + acceptedUnits(Dimension::Length) + ")");
  const UnitDef* f = findUnit(force);
  if (!f || f->dim != Dimension::Force)
    throw UnitError("unknown force unit '" + force + "' (expected one of: " + acceptedUnits(Dimension::Force) + ")");
  const std::string p = !pressure.empty() ? pressure : force == "lbf" ? "psi" : "kPa";
  const UnitDef* pd = findUnit(p);
  if (!pd || pd->dim != Dimension::Pressure)
    throw UnitError("unknown pressure unit '" + p + "' (expected one of: " + acceptedUnits(Dimension::Pressure) + ")");
  return UnitSystem{length, force, p, l->si, f->si, pd->si};
}

double UnitSystem::toSi(double value, Dimension dim) const {
  switch (dim) {
    case Dimension::Length: return value * metresPerLength;
    case Dimension::Force: return value * newtonsPerForce;
    case Dimension::Pressure: return value * pascalsPerPressure;
    case Dimension::Angle: return value;
    case Dimension::Moment: return value * newtonsPerForce * metresPerLength;
    case Dimension::Number: return value;
    case Dimension::Acceleration: return value * metresPerLength;  // length per s^2
    case Dimension::Density:
    case Dimension::Mass: return value;  // SI; parseQuantity asks for a unit
  }
  return value;
}

std::string UnitSystem::label(Dimension dim) const {
  switch (dim) {
    case Dimension::Length: return length;
    case Dimension::Force: return force;
    case Dimension::Pressure: return pressure;
    case Dimension::Angle: return "rad";
    case Dimension::Moment: return force + "*" + length;
    case Dimension::Number: return "";
    case Dimension::Acceleration: return length + "/s^2";
    case Dimension::Density: return "kg/m^3";
    case Dimension::Mass: return "kg";
  }
  return "";
}

namespace {

// The text of a value as errors quote it: a 10-million-digit number is not echoed whole.
std::string quoted(const std::string& text) { return "\"" + (text.size() > 40 ? text.substr(0, 40) + "..." : text) + "\""; }

// The largest magnitude (SI) a quantity of each kind may have: far beyond any robot this
// tool is for, and far inside what its arithmetic holds (a leg end at 1e200 m would
// overflow the stiffness, l^3).
double physicalLimit(Dimension dim) {
  switch (dim) {
    case Dimension::Length: return 1e4;         // m
    case Dimension::Force: return 1e9;          // N
    case Dimension::Pressure: return 1e13;      // Pa
    case Dimension::Angle: return 1e4;          // rad
    case Dimension::Moment: return 1e10;        // N m
    case Dimension::Number: return 1e12;
    case Dimension::Acceleration: return 1e6;   // m/s^2
    case Dimension::Density: return 1e5;        // kg/m^3
    case Dimension::Mass: return 1e9;           // kg
  }
  return 1e12;
}

double checked(double si, Dimension dim, const std::string& text) {
  const double limit = physicalLimit(dim);
  if (!(std::abs(si) <= limit))
    throw UnitError(fmt::format("the {} {} lies outside the range this tool accepts (magnitude up to {:g} in SI units)", dimensionName(dim), quoted(text), limit));
  return si;
}

}  // namespace

double parseQuantity(const std::string& text, Dimension dim, const UnitSystem& units) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(begin, &end);
  if (end == begin) throw UnitError("expected a " + dimensionName(dim) + ", got " + quoted(text) + " (not a number)");
  if (errno == ERANGE || !std::isfinite(value))
    throw UnitError("the " + dimensionName(dim) + " " + quoted(text) + " is out of range");
  std::string unit(end);
  const auto first = unit.find_first_not_of(" \t");
  unit = first == std::string::npos ? "" : unit.substr(first, unit.find_last_not_of(" \t") - first + 1);
  if (unit.empty() && (dim == Dimension::Density || dim == Dimension::Mass))
    throw UnitError("the " + dimensionName(dim) + " " + quoted(text) + " needs a unit (one of: " + acceptedUnits(dim) + ")");
  if (unit.empty()) return checked(units.toSi(value, dim), dim, text);
  if (dim == Dimension::Number) throw UnitError("expected a plain number without a unit, got " + quoted(text) + "");

  if (dim == Dimension::Moment) {
    const auto star = unit.find('*');
    if (star != std::string::npos) {
      const UnitDef* f = findUnit(unit.substr(0, star));
      const UnitDef* l = findUnit(unit.substr(star + 1));
      if (f && l && f->dim == Dimension::Force && l->dim == Dimension::Length) return checked(value * f->si * l->si, dim, text);
    }
  }
  const UnitDef* u = findUnit(unit);
  if (!u) throw UnitError("unknown unit '" + unit.substr(0, 40) + "' in " + quoted(text) + " (a " + dimensionName(dim) + " accepts: " + acceptedUnits(dim) + ")");
  if (u->dim != dim)
    throw UnitError("expected a " + dimensionName(dim) + ", but '" + unit.substr(0, 40) + "' in " + quoted(text) + " is a " +
                    dimensionName(u->dim) + " unit (a " + dimensionName(dim) + " accepts: " + acceptedUnits(dim) + ")");
  return checked(value * u->si, dim, text);
}

bool unitScale(const std::string& name, Dimension& dim, double& si) {
  const UnitDef* u = findUnit(name);
  if (!u) return false;
  dim = u->dim;
  si = u->si;
  return true;
}

const std::vector<std::string>& unitNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const UnitDef& u : kUnits) out.emplace_back(u.name);
    return out;
  }();
  return names;
}

}  // namespace app
