#pragma once
// The paper's mechanisms built in code (SI units), for tests that must not depend on
// scene-file parsing.

#include <cmath>
#include <string>
#include <vector>

#include "fact/mechanism.h"

namespace testing {

inline constexpr double kInch = 0.0254;
inline constexpr double kPoundForce = 4.4482216152605;

/// A straight wire from `from` to `to` with a round section.
inline fact::Constraint wire(const std::string& name, const fact::Vec3& from, const fact::Vec3& to, double d = 1e-3,
                             double E = 68e9, double G = 25e9) {
  fact::Constraint c;
  c.name = name;
  c.groundEnd = from;
  c.stageEnd = to;
  c.section = fact::BeamSection::roundRod(d, E, G);
  return c;
}

/// Fig. 10 with the reference geometry: TCAs of length 4.75 in on a 1.5574 in circle.
inline fact::Mechanism fig10Robot() {
  fact::Mechanism m;
  m.name = "Fig. 10";
  m.referencePoint = fact::Vec3(0, 0, 4.88 * kInch);
  for (int i = 0; i < 3; ++i) {
    const double a = i * 2.0 * M_PI / 3.0;
    const fact::Vec3 base(1.5574 * kInch * std::cos(a), 1.5574 * kInch * std::sin(a), 0.0);
    fact::Constraint c = wire("leg" + std::to_string(i + 1), base, base + fact::Vec3(0, 0, 4.75 * kInch), 0.5298 * kInch, 316e3, 117.55e3);
    c.kind = fact::ConstraintKind::Tca;
    m.constraints.push_back(c);
  }
  return m;
}

/// Figs. 2 and 9: the six-TCA hexapod of scenes/fig9-tca-hexapod.yaml (legs as Fig. 10's).
inline fact::Mechanism hexapod() {
  const double pts[6][6] = {{2.4148, -0.6470, 0, 1.1314, -1.1314, 4.75}, {2.4148, 0.6470, 0, 1.1314, 1.1314, 4.75},
                            {-0.6470, 2.4148, 0, 0.4141, 1.5455, 4.75},  {-1.7678, 1.7678, 0, -1.5455, 0.4141, 4.75},
                            {-1.7678, -1.7678, 0, -1.5455, -0.4141, 4.75}, {-0.6470, -2.4148, 0, 0.4141, -1.5455, 4.75}};
  fact::Mechanism m;
  m.name = "hexapod";
  m.referencePoint = fact::Vec3(0, 0, 4.75 * kInch);
  for (int i = 0; i < 6; ++i) {
    const fact::Vec3 from(pts[i][0], pts[i][1], pts[i][2]), to(pts[i][3], pts[i][4], pts[i][5]);
    fact::Constraint c = wire("leg" + std::to_string(i + 1), from * kInch, to * kInch, 0.5298 * kInch, 316e3, 117.55e3);
    c.kind = fact::ConstraintKind::Tca;
    m.constraints.push_back(c);
  }
  return m;
}

/// Figs. 3-5: three vertical wires of length l on a circle of radius R (0, 120, 240 deg).
inline fact::Mechanism threeWires(double R = 0.025, double l = 0.05, double d = 1e-3) {
  fact::Mechanism m;
  m.referencePoint = fact::Vec3(0, 0, l);
  for (int i = 0; i < 3; ++i) {
    const double a = i * 2.0 * M_PI / 3.0;
    const fact::Vec3 base(R * std::cos(a), R * std::sin(a), 0.0);
    m.constraints.push_back(wire("wire" + std::to_string(i + 1), base, base + fact::Vec3(0, 0, l), d));
  }
  return m;
}

/// Fig. 6: two parallel vertical wires, 2a apart, length l.
inline fact::Mechanism twoWires(double a = 0.015, double l = 0.04) {
  fact::Mechanism m;
  m.referencePoint = fact::Vec3(0, 0, l);
  m.constraints.push_back(wire("wire1", {a, 0, 0}, {a, 0, l}, 0.8e-3));
  m.constraints.push_back(wire("wire2", {-a, 0, 0}, {-a, 0, l}, 0.8e-3));
  return m;
}

/// Fig. 7(d): a six-wire Stewart platform (base joints in pairs around 0/120/240 deg).
inline fact::Mechanism stewartPlatform(double rb = 0.04, double rp = 0.025, double h = 0.045, double halfDeg = 15.0) {
  fact::Mechanism m;
  m.referencePoint = fact::Vec3(0, 0, h);
  int n = 0;
  for (int k = 0; k < 3; ++k)
    for (int s : {-1, 1}) {
      const double ab = (120.0 * k + s * halfDeg) * M_PI / 180.0;
      const double ap = (120.0 * k + s * (60.0 - halfDeg)) * M_PI / 180.0;
      m.constraints.push_back(wire("wire" + std::to_string(++n), {rb * std::cos(ab), rb * std::sin(ab), 0.0},
                                   {rp * std::cos(ap), rp * std::sin(ap), h}));
    }
  return m;
}

}  // namespace testing
