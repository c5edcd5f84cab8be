// The Fig. 10 robot (three TCAs, Table 1's geometry) built in code and analysed with libfact
// alone. Prints what the install test compares with numbers worked out by hand.
#include <cmath>
#include <cstdio>

#include "fact/analysis.h"

int main() {
  const double in = 0.0254, kPa = 1e3, d = 0.5298 * in, L = 4.75 * in;
  fact::Mechanism m;
  m.name = "Fig. 10";
  const double angles[] = {0.0, 120.0, 240.0};
  for (int i = 0; i < 3; ++i) {
    const double a = angles[i] * M_PI / 180.0, r = 1.5574 * in;
    fact::Constraint c;
    c.name = "leg" + std::to_string(i + 1);
    c.kind = fact::ConstraintKind::Tca;
    c.groundEnd = fact::Vec3(r * std::cos(a), r * std::sin(a), 0.0);
    c.stageEnd = c.groundEnd + fact::Vec3(0.0, 0.0, L);
    c.section = fact::BeamSection::roundRod(d, 316 * kPa, 117.55 * kPa);
    m.constraints.push_back(c);
  }
  const fact::Analysis a = fact::analyze(m);
  // W = [f; tau] = K [w; v]: K(2, 5), force z from translation z, is 3 EA / L.
  std::printf("dof %d\ntype %s\nkzz %.15g\n", a.dof(), a.pfsType.name.c_str(), a.stiffness.matrix()(2, 5));
  return 0;
}
