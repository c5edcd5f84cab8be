#pragma once
// Units at the edge: scene files and reports speak in the scene's units (the paper uses
// in, lbf, psi); the fact library works in SI.

#include <stdexcept>
#include <string>
#include <vector>

namespace app {

/// Acceleration, Density and Mass serve gravity (self-weight and stage weight in the
/// large-deflection model). A bare acceleration is in the scene's length unit per s^2;
/// densities and masses must name their unit (kg/m^3, g, lb...).
enum class Dimension { Length, Force, Pressure, Angle, Moment, Number, Acceleration, Density, Mass };

/// A scene's length, force and pressure units; the rest derives from them. Pressures and
/// moduli are in the pressure unit: by default psi when the force is in lbf, else kPa (the
/// units a soft roboticist reads chamber pressures and silicone moduli in).
struct UnitSystem {
  std::string length = "m";
  std::string force = "N";
  std::string pressure = "kPa";
  double metresPerLength = 1.0;
  double newtonsPerForce = 1.0;
  double pascalsPerPressure = 1e3;

  /// Throws UnitError for names that are not a length, force or pressure unit. An empty
  /// pressure takes the default for the force.
  static UnitSystem make(const std::string& length, const std::string& force, const std::string& pressure = "");
  /// SI value of a bare number of `dim` in these units.
  double toSi(double value, Dimension dim) const;
  /// Value in these units of an SI quantity of `dim`.
  double fromSi(double si, Dimension dim) const { return si / toSi(1.0, dim); }
  /// Unit label of `dim` in these units ("in", "lbf", "lbf/in^2", "rad", "lbf*in").
  std::string label(Dimension dim) const;
};

class UnitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses "316 kPa", "0.5298", "12 deg", "-3.5e-2 in". A bare number takes the scene's
/// unit for `dim`. Throws UnitError naming what was expected and what was found.
double parseQuantity(const std::string& text, Dimension dim, const UnitSystem& units);

/// The units `dim` accepts, for error messages: "in, mm, cm, m, ft".
std::string acceptedUnits(Dimension dim);

std::string dimensionName(Dimension dim);

/// What a unit name measures and its size in SI ("in": a length of 0.0254 m); false for a
/// name that is not a unit.
bool unitScale(const std::string& name, Dimension& dim, double& si);

/// Every unit name a quantity may carry, in the order errors list them.
const std::vector<std::string>& unitNames();

}  // namespace app
