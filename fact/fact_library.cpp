#include "fact/fact_library.h"

#include <random>

namespace fact {

namespace {

// Lines reciprocal to a screw of pitch p on the z axis: p u_z + (q x u)_z = 0 fixes u_z.
ConstraintLine reciprocalToScrew(double p, const Vec3& q, double ux, double uy) {
  return {q, Vec3(ux, uy, -(q.x() * uy - q.y() * ux) / p)};
}

std::vector<LibraryEntry> build() {
  const Vec3 X = Vec3::UnitX(), Y = Vec3::UnitY(), Z = Vec3::UnitZ(), O = Vec3::Zero();
  const auto wires = [](const std::string& name, std::vector<ConstraintLine> lines) {
    LibraryEntry e;
    e.name = name;
    e.dof = 6 - static_cast<int>(lines.size());
    e.lines = std::move(lines);
    return e;
  };
  const auto twists = [](const std::string& name, std::vector<Twist> basis) {
    LibraryEntry e;
    e.name = name;
    e.dof = static_cast<int>(basis.size());
    e.buildable = false;
    e.basis = std::move(basis);
    return e;
  };
  // Six independent lines: a Stewart-like set (base pairs around 0/120/240 deg).
  std::vector<ConstraintLine> stewart;
  for (int k = 0; k < 3; ++k)
    for (int s : {-1, 1}) {
      const double ab = (120.0 * k + s * 15.0) * M_PI / 180.0, ap = (120.0 * k + s * 45.0) * M_PI / 180.0;
      const Vec3 base(std::cos(ab), std::sin(ab), 0.0), top(0.6 * std::cos(ap), 0.6 * std::sin(ap), 1.0);
      stewart.push_back({top, top - base});
    }
  return {
      wires("0DOF Type 1", stewart),
      wires("1DOF rotation line", {{O, X}, {Vec3(0, 0, 1), Y}, {Vec3(0, 0, 2), X + Y}, {Vec3(0, 0, 3), Vec3(1, -2, 1)}, {Vec3(0, 0, -1), Vec3(2, 1, -1)}}),
      wires("1DOF translation", {{O, X}, {Vec3(0, 0, 1), Y}, {Vec3(1, 0, 2), X + Y}, {Vec3(0, 2, 3), X - Y}, {Vec3(3, 1, -1), Vec3(2, 1, 0)}}),
      wires("1DOF screw line", {reciprocalToScrew(0.3, Vec3(1, 0, 0), 0.2, 0.7), reciprocalToScrew(0.3, Vec3(0, 1, 0.5), -0.6, 0.1),
                                reciprocalToScrew(0.3, Vec3(-0.7, 0.4, -0.2), 0.5, 0.5), reciprocalToScrew(0.3, Vec3(0.3, -0.9, 0.8), -0.4, 0.9),
                                reciprocalToScrew(0.3, Vec3(0.6, 0.6, -0.6), 0.9, -0.3)}),
      wires("2DOF Type 2", {{O, X}, {O, X + Y}, {Vec3(0, 0, 1), Y}, {Vec3(1, 0, 2), Y}}),
      wires("2DOF disk of rotation lines", {{O, Z}, {O, Vec3(1, 1, 1)}, {Vec3(0, 1, 0), X}, {Vec3(2, 0, 0), Y}}),
      wires("2DOF cylindroid", {{Vec3(1, 0, 0), Vec3(-1, 1, 1)}, {Vec3(2, 0, 0), Vec3(-2, -1, 1)}, {Vec3(-1, 0, 0), Vec3(1, 3, 1)}, {Vec3(0.5, 0, 0), Vec3(-0.5, 0.5, 1)}}),
      wires("2DOF cylinder", {{O, X}, {O, Y}, {Vec3(0, 0, 1), X}, {Vec3(0, 0, 2), X + Y}}),
      wires("2DOF parallel screw lines", {{Vec3(0, 0, 1), X}, {Vec3(1, 1, 1), X}, {Vec3(0, 1, 0), Y}, {Vec3(0.2, -0.6, 0.9), X + Y}}),
      wires("2DOF parallel screws and an oblique translation", {{Vec3(0, 0, 1), X}, {Vec3(0.2, -0.6, 0.9), X}, {Vec3(0, 1, 0), X + Y}, {Vec3(1, 1, 1), X + Y}}),
      twists("2DOF planar translations", {Twist::translation(X), Twist::translation(Y)}),
      wires("3DOF Type 2", {{Vec3(1, 0, 1), Z}, {Vec3(-0.5, 0.8, 1), Z}, {Vec3(-0.5, -0.8, 1), Z}}),
      wires("3DOF sphere of rotation lines", {{Vec3(0, 0, 1), X}, {Vec3(0, 0, 1), Y}, {Vec3(0, 0, 1), Vec3(1, 1, 1)}}),
      wires("3DOF plane of rotation lines", {{O, X}, {Vec3(0, 1, 0), X + Y}, {Vec3(2, 0, 0), Y}}),
      wires("3DOF cylindroid and translation", {{O, X}, {Vec3(0, 0, 1), X}, {Vec3(0, 1, 0), Z}}),
      wires("3DOF screw system", {{O, X}, {Vec3(0, 0, 1), Y}, {Vec3(1, 0, 2), Vec3(0.3, 0.4, 1)}}),
      wires("3DOF parallel lines and a cylinder", {{O, X}, {Vec3(0, 0, 1), X}, {O, Y}}),
      wires("3DOF parallel lines and oblique screws", {{O, X}, {Vec3(0, 0, 1), X}, {O, Vec3(0.3, 0.7, 0.2)}}),
      wires("3DOF parallel screws and oblique screws", {{O, X}, {Vec3(0, 0, 1), Y}, {Vec3(0.2, -0.6, 0.9), X + Y}}),
      twists("3DOF translations", {Twist::translation(X), Twist::translation(Y), Twist::translation(Z)}),
      wires("4DOF Type 1", {{O, X}, {O, Y}}),
      wires("4DOF Type 2", {{Vec3(1, 0, 1), Z}, {Vec3(-1, 0, 1), Z}}),
      wires("4DOF screw system", {{O, X}, {Vec3(0, 0, 1), Y}}),
      wires("5DOF single constraint line", {{Vec3(0, 0, 1), Z}}),
      wires("6DOF Type 1", {}),
  };
}

}  // namespace

const std::vector<LibraryEntry>& factLibrary() {
  static const std::vector<LibraryEntry> library = [] {
    std::vector<LibraryEntry> entries = build();
    for (LibraryEntry& e : entries) {
      const FreedomSpace fs = freedomSpaceOf(e);
      const FactType t = classify(fs);
      e.basis = fs.basis;
      e.summary = t.summary;
      e.constraintSummary = t.constraintSummary;
    }
    return entries;
  }();
  return library;
}

FreedomSpace freedomSpaceOf(const LibraryEntry& e) {
  if (!e.buildable) return spanOf(e.basis, 1.0);
  std::vector<Wrench> w;
  for (const ConstraintLine& l : e.lines) w.push_back(l.wrench());
  return reciprocal(spanOf(w, 1.0));
}

std::vector<ConstraintLine> linesIn(const ConstraintSpace& cs, int tries) {
  std::vector<ConstraintLine> out;
  if (cs.basis.empty()) return out;
  std::mt19937 rng(12345);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < tries; ++trial) {
    Vec6 a = Vec6::Zero(), b = Vec6::Zero();
    for (const Wrench& w : cs.basis) {
      a += w.vector() * normal(rng);
      b += w.vector() * normal(rng);
    }
    const Vec3 fa = a.head<3>(), ta = a.tail<3>(), fb = b.head<3>(), tb = b.tail<3>();
    const double A = fb.dot(tb), B = fa.dot(tb) + fb.dot(ta), C = fa.dot(ta);
    const double scale = std::max(1e-300, a.squaredNorm() + b.squaredNorm());
    std::vector<double> roots;
    if (std::abs(A) + std::abs(B) + std::abs(C) < 1e-12 * scale) {
      roots.push_back(0.0);  // every wrench of the space is a line (parallel lines, a pencil)
    } else if (std::abs(A) < 1e-14 * scale) {
      if (std::abs(B) > 1e-14 * scale) roots.push_back(-C / B);
    } else {
      const double disc = B * B - 4.0 * A * C;
      if (disc >= 0.0) {
        roots.push_back((-B + std::sqrt(disc)) / (2.0 * A));
        roots.push_back((-B - std::sqrt(disc)) / (2.0 * A));
      }
    }
    for (double t : roots) {
      const Vec6 w = a + t * b;
      const Vec3 f = w.head<3>(), tau = w.tail<3>();
      if (!(f.norm() > 1e-6 * w.norm())) continue;  // a pure moment (or nothing): not a line
      out.push_back({f.cross(tau) / f.squaredNorm(), f.normalized()});  // tau = p x f
    }
  }
  return out;
}

int independentLines(const ConstraintSpace& cs) {
  std::vector<Wrench> ws;
  for (const ConstraintLine& l : linesIn(cs)) ws.push_back(l.wrench());
  return ws.empty() ? 0 : spanOf(ws, cs.lengthScale).dimension();
}

}  // namespace fact
