// Synthesis (Sec. 4): the paper's two examples, round trips from known systems' own AFS,
// and requests the library rules out. Every synthesized system is re-checked by analyze(),
// independently of the numbers the synthesis reports about itself.
#include <catch2/catch.hpp>

#include <random>

#include "fact/analysis.h"
#include "fact/synthesis.h"
#include "support/paper_mechanisms.h"

using namespace fact;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

namespace {

const SynthesisCandidate* candidateNamed(const Synthesis& s, const std::string& name) {
  for (const SynthesisCandidate& c : s.candidates)
    if (c.pfsName == name) return &c;
  return nullptr;
}

// Stated tolerance for "the synthesized AFS matches": 1e-4 rad (0.006 deg) in scaled
// coordinates, the synthesis default.
constexpr double kAngle = 1e-4;

}  // namespace

TEST_CASE("Example 1 (Sec. 4.1): a rotation and a perpendicular translation give two parallel wires with the AFS half way down", "[synthesis][paper]") {
  const double c = 0.025;  // the rotation axis: x through (0, 0, c)
  const std::vector<Twist> desired{Twist::rotation(Vec3(0, 0, c), Vec3::UnitX(), 1.0), Twist::translation(Vec3::UnitZ())};
  SynthesisOptions o;
  o.size = 2 * c;
  const Synthesis s = synthesize(desired, o);

  // Step 2: the AFS is the 2DOF Type 2 freedom space (Fig. 6(a)).
  CHECK(s.afsType.name == "2DOF Type 2");
  CHECK(s.m() == 2);
  // Step 3: the 4DOF Type 2 PFS is among the viable candidates, and ranks first.
  const SynthesisCandidate* four = candidateNamed(s, "4DOF Type 2");
  REQUIRE(four);
  CHECK(four->viable());
  REQUIRE(s.best());
  CHECK(s.best()->pfsName == "4DOF Type 2");
  // Step 5: two wires, with the paper's material.
  const Mechanism& m = s.best()->mechanism;
  REQUIRE(m.constraints.size() == 2);
  CHECK_THAT(m.constraints[0].section.EA / (M_PI / 4 * std::pow(1e-3, 2)), WithinAbs(68e9, 68e9 * 1e-9));

  // Step 6, checked by an independent analysis of the built system: its PFS is 4DOF
  // Type 2, its AFS is 2DOF Type 2 and holds both motions, and the AFS plane lies half
  // way down the wires.
  const Analysis a = analyze(m);
  CHECK(a.pfsType.name == "4DOF Type 2");
  CHECK(a.afsType.name == "2DOF Type 2");
  for (const Twist& t : desired) CHECK(solveLoads(a.afs, t).inSpace);
  REQUIRE(a.afsType.geometry.planeNormal);
  const Vec3 n = *a.afsType.geometry.planeNormal;
  CHECK_THAT(std::abs(n.z()), WithinAbs(1.0, 1e-12));
  REQUIRE(a.afsType.geometry.point);
  const double plane = a.afsType.geometry.point->z();
  CHECK_THAT(plane, WithinAbs(c, 1e-9));
  for (const Constraint& w : m.constraints) {
    CHECK_THAT(std::abs(w.axis().z()), WithinAbs(1.0, 1e-12));  // the wires are parallel to the translation
    CHECK_THAT(0.5 * (w.groundEnd.z() + w.stageEnd.z()), WithinAbs(plane, 1e-9));
  }
  // The wires lie in one plane with the rotation axis (they straddle it, as in Fig. 6(d)).
  CHECK_THAT(m.constraints[0].stageEnd.x(), WithinAbs(0.0, 1e-12));
  CHECK_THAT(m.constraints[1].stageEnd.x(), WithinAbs(0.0, 1e-12));
}

TEST_CASE("Example 2 (Sec. 4.2): all six motions give six wires, a Stewart platform with a 6-dimensional AFS", "[synthesis][paper]") {
  std::vector<Twist> desired;
  for (int k = 0; k < 3; ++k) desired.push_back(Twist::rotation(Vec3::Zero(), Vec3::Unit(k), 1.0));
  for (int k = 0; k < 3; ++k) desired.push_back(Twist::translation(Vec3::Unit(k)));
  const Synthesis s = synthesize(desired);
  CHECK(s.afsType.name == "6DOF Type 1");
  REQUIRE(s.candidates.size() == 1);  // 0DOF Type 1 is the only PFS with n = 0
  CHECK(s.candidates[0].pfsName == "0DOF Type 1");
  REQUIRE(s.best());
  const Analysis a = analyze(s.best()->mechanism);
  CHECK(a.constraintSpace.dimension() == 6);
  CHECK(a.dof() == 0);
  CHECK(a.pfsType.name == "0DOF Type 1");
  CHECK(a.afs.dimension() == 6);
  CHECK(s.best()->mechanism.constraints.size() == 6);
  // Any twist at all is driven exactly by Eq. (16).
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  for (int k = 0; k < 10; ++k) CHECK(solveLoads(a.afs, Twist(Vec3(g(rng), g(rng), g(rng)), Vec3(g(rng), g(rng), g(rng)) * 0.05)).inSpace);
}

TEST_CASE("Round trip: synthesizing from a system's own AFS finds a topology whose AFS matches it", "[synthesis]") {
  std::vector<std::pair<std::string, Mechanism>> systems{
      {"Fig. 3 three parallel wires", testing::threeWires()},
      {"Fig. 6 two parallel wires", testing::twoWires()},
      {"Fig. 7 Stewart platform", testing::stewartPlatform()},
  };
  // Other exactly constrained systems: 2 to 5 wires between random ground and stage points.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n = 2; n <= 5; ++n)
    for (int rep = 0; rep < 2; ++rep) {
      Mechanism m;
      for (int k = 0; k < n; ++k)
        m.constraints.push_back(testing::wire("w" + std::to_string(k), Vec3(0.03 * u(rng), 0.03 * u(rng), 0), Vec3(0.02 * u(rng), 0.02 * u(rng), 0.04 + 0.01 * u(rng))));
      systems.push_back({std::to_string(n) + " random wires #" + std::to_string(rep + 1), m});
    }
  for (const auto& [name, mech] : systems) {
    INFO(name);
    const Analysis own = analyze(mech);
    REQUIRE(own.redundancy.redundant.empty());  // exactly constrained
    SynthesisOptions o;
    o.size = 0.05;
    const Synthesis s = synthesize(own.afs.span.basis, o);
    CHECK(s.afsType.name == own.afsType.name);
    REQUIRE(s.best());
    INFO("chosen PFS " << s.best()->pfsName);
    // The match is checked with a fresh analysis of the synthesized system, both ways:
    // the original AFS lies in the new one and the two have the same dimension.
    const Analysis syn = analyze(s.best()->mechanism);
    CHECK(syn.afs.dimension() == own.afs.dimension());
    CHECK(angleToSpace(own.afs.span.basis, syn.afs.span, 0.05) <= kAngle);
    CHECK(angleToSpace(syn.afs.span.basis, own.afs.span, 0.05) <= kAngle);
    CHECK(syn.pfsType.name == s.best()->pfsName);
  }
}

TEST_CASE("Impossible requests are reported with the reason", "[synthesis]") {
  SECTION("a single motion: the only topology is one wire, which has nothing to act against") {
    const Synthesis s = synthesize({Twist::rotation(Vec3::Zero(), Vec3::UnitZ(), 1.0)});
    CHECK(s.m() == 1);
    CHECK_FALSE(s.best());
    REQUIRE(s.candidates.size() == 1);
    CHECK(s.candidates[0].status == SynthesisCandidate::Status::CannotActuate);
    CHECK_THAT(s.impossible, Contains("no wire topology") && Contains("K_TW - K_(i) is singular"));
  }
  SECTION("three translations: every PFS holding a translation overlaps the AFS wherever it is placed") {
    const Synthesis s = synthesize({Twist::translation(Vec3::UnitX()), Twist::translation(Vec3::UnitY()), Twist::translation(Vec3::UnitZ())});
    CHECK(s.afsType.name == "3DOF translations");
    for (const char* overlapping : {"3DOF Type 2", "3DOF plane of rotation lines", "3DOF cylindroid and translation", "3DOF parallel lines and a cylinder"}) {
      INFO(overlapping);
      const SynthesisCandidate* c = candidateNamed(s, overlapping);
      REQUIRE(c);
      CHECK(c->status == SynthesisCandidate::Status::NoComplement);
    }
    const SynthesisCandidate* translations = candidateNamed(s, "3DOF translations");
    REQUIRE(translations);
    CHECK(translations->status == SynthesisCandidate::Status::NotBuildable);
    // A tripod of wires meeting at a point (a sphere of rotation lines) holds no translation.
    const SynthesisCandidate* sphere = candidateNamed(s, "3DOF sphere of rotation lines");
    REQUIRE(sphere);
    CHECK(sphere->viable());
  }
  SECTION("bad requests") {
    CHECK_THROWS_AS(synthesize({}), std::invalid_argument);
    CHECK_THROWS_AS(synthesize({Twist()}), std::invalid_argument);
    SynthesisOptions o;
    o.size = -1;
    CHECK_THROWS_AS(synthesize({Twist::translation(Vec3::UnitZ())}, o), std::invalid_argument);
  }
}

TEST_CASE("Redundant actuation: an extra wire from the same constraint space keeps the PFS and over-constrains", "[synthesis]") {
  SynthesisOptions o;
  o.size = 0.05;
  o.extraConstraints = 1;
  const std::vector<Twist> desired{Twist::rotation(Vec3(0, 0, 0.025), Vec3::UnitX(), 1.0), Twist::translation(Vec3::UnitZ())};
  const Synthesis s = synthesize(desired, o);
  REQUIRE(s.best());
  const Analysis a = analyze(s.best()->mechanism);
  CHECK(s.best()->mechanism.constraints.size() == 3);
  CHECK(a.pfsType.name == s.best()->pfsName);
  CHECK(a.overConstrained());
  CHECK(a.afs.loads.size() == 3);
  for (const Twist& t : desired) CHECK(solveLoads(a.afs, t).inSpace);
}

TEST_CASE("Synthesis is deterministic", "[synthesis][repetition]") {
  const std::vector<Twist> desired{Twist::rotation(Vec3(0.01, 0, 0.03), Vec3(1, 1, 0), 1.0), Twist::translation(Vec3::UnitZ()), Twist::translation(Vec3::UnitX())};
  const Synthesis a = synthesize(desired), b = synthesize(desired);
  REQUIRE(a.candidates.size() == b.candidates.size());
  for (std::size_t k = 0; k < a.candidates.size(); ++k) {
    CHECK(a.candidates[k].pfsName == b.candidates[k].pfsName);
    REQUIRE(a.candidates[k].mechanism.constraints.size() == b.candidates[k].mechanism.constraints.size());
    for (std::size_t w = 0; w < a.candidates[k].mechanism.constraints.size(); ++w)
      CHECK(a.candidates[k].mechanism.constraints[w].stageEnd == b.candidates[k].mechanism.constraints[w].stageEnd);
  }
}
