// The FACT type classifier: every freedom space that pure-force constraint systems can
// have, each built from constraint lines (wires), and the translation-only spaces that
// they cannot have, built from twists. The list of wire topologies came from classifying
// every independent set of one to three lines (and 400,000 random sets of four and five)
// drawn from a lattice of special directions and points; each invariant signature found
// there has a name and an example here.
#include <set>

#include "fact/analysis.h"
#include "fact/fact_library.h"
#include "fact/rigid_transform.h"
#include "support/fact_matchers.h"
#include "support/paper_mechanisms.h"

using namespace fact;
using Catch::Matchers::WithinAbs;
using testing::VecNear;

namespace {

struct Line {
  Vec3 point, direction;
};

Mechanism fromLines(const std::vector<Line>& lines) {
  Mechanism m;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Vec3 to = lines[i].point;
    m.constraints.push_back(testing::wire("c" + std::to_string(i + 1), to - 0.5 * lines[i].direction.normalized(), to));
  }
  return m;
}

FactType pfsType(const std::vector<Line>& lines) { return analyze(fromLines(lines)).pfsType; }

struct Example {
  std::string name;
  std::vector<Line> lines;
};

// The buildable entries of the FACT library, as wire topologies.
std::vector<Example> catalogue() {
  std::vector<Example> out;
  for (const LibraryEntry& e : factLibrary()) {
    if (!e.buildable) continue;
    Example ex{e.name, {}};
    for (const ConstraintLine& l : e.lines) ex.lines.push_back({l.point, l.direction});
    out.push_back(ex);
  }
  return out;
}

}  // namespace

TEST_CASE("classify: names every freedom space of pure-force constraint systems", "[fact_type]") {
  for (const Example& ex : catalogue()) {
    DYNAMIC_SECTION(ex.name) {
      const FactType t = pfsType(ex.lines);
      CHECK(t.name == ex.name);
      CHECK(t.dof == 6 - static_cast<int>(ex.lines.size()));
      CHECK_FALSE(t.summary.empty());
      CHECK_FALSE(t.constraintSummary.empty());
    }
  }
}

TEST_CASE("classify: the type does not depend on where the mechanism is, or on its units", "[fact_type]") {
  std::mt19937 rng(23);
  for (const Example& ex : catalogue()) {
    if (ex.lines.empty()) continue;
    DYNAMIC_SECTION(ex.name) {
      const RigidTransform X(Eigen::AngleAxisd(1.1, testing::randomUnit(rng)).toRotationMatrix(), testing::randomVec(rng, 3.0));
      for (double unit : {1.0, 0.0254, 1e-3, 1e3}) {
        std::vector<Line> moved;
        for (const Line& l : ex.lines) moved.push_back({X.applyToPoint(l.point) * unit, X.applyToVector(l.direction)});
        INFO("unit " << unit);
        CHECK(pfsType(moved).name == ex.name);
      }
    }
  }
}

TEST_CASE("factLibrary: every entry classifies back to itself, one entry per name", "[fact_type][library]") {
  std::set<std::string> names;
  for (const LibraryEntry& e : factLibrary()) {
    INFO(e.name);
    const FactType t = classify(freedomSpaceOf(e));
    CHECK(t.name == e.name);
    CHECK(t.dof == e.dof);
    CHECK(names.insert(e.name).second);
    if (e.buildable) CHECK(static_cast<int>(e.lines.size()) == 6 - e.dof);
    CHECK(e.summary == t.summary);
    CHECK(e.constraintSummary == t.constraintSummary);
    CHECK(spanOf(e.basis, 1.0).dimension() == e.dof);
  }
  CHECK(names.size() == factLibrary().size());
}

TEST_CASE("factLibrary: an entry is buildable exactly when its constraint space holds enough independent lines", "[fact_type][library]") {
  for (const LibraryEntry& e : factLibrary()) {
    INFO(e.name);
    const ConstraintSpace cs = reciprocal(freedomSpaceOf(e));
    CHECK(cs.dimension() == 6 - e.dof);
    const int lines = independentLines(cs);
    CHECK(lines <= cs.dimension());
    CHECK(e.buildable == (lines == cs.dimension()));
    for (const ConstraintLine& l : linesIn(cs, 8)) CHECK(cs.contains(l.wrench()));
  }
  // The translation-only spaces: their constraint spaces are short of lines by the pure
  // moments they hold (one for the plane of translations, all three for all translations).
  for (const LibraryEntry& e : factLibrary()) {
    if (e.name == "2DOF planar translations") CHECK(independentLines(reciprocal(freedomSpaceOf(e))) == 3);
    if (e.name == "3DOF translations") CHECK(independentLines(reciprocal(freedomSpaceOf(e))) == 0);
  }
}

TEST_CASE("classify: translation-only spaces, which pure-force constraints cannot produce", "[fact_type]") {
  const auto typeOf = [](const std::vector<Twist>& ts) { return classify(spanOf(ts, 1.0)).name; };
  CHECK(typeOf({Twist::translation(Vec3(0, 0, 1))}) == "1DOF translation");
  CHECK(typeOf({Twist::translation(Vec3(1, 0, 0)), Twist::translation(Vec3(0, 1, 0))}) == "2DOF planar translations");
  CHECK(typeOf({Twist::translation(Vec3(1, 0, 0)), Twist::translation(Vec3(0, 1, 0)), Twist::translation(Vec3(0, 0, 1))}) ==
        "3DOF translations");
  CHECK(typeOf({}) == "0DOF Type 1");
}

TEST_CASE("classify: the paper's Fig. 3 and Fig. 6 spaces carry the paper's names and geometry", "[fact_type][paper]") {
  const FactType fig3 = analyze(testing::threeWires()).pfsType;
  CHECK(fig3.name == "3DOF Type 2");
  CHECK(fig3.paperName);
  REQUIRE(fig3.geometry.lineDirection);
  CHECK_THAT(*fig3.geometry.lineDirection, VecNear(Vec3::UnitZ(), 1e-9));  // rotation lines parallel to the wires
  REQUIRE(fig3.geometry.translationDirections.size() == 2);                  // disk of perpendicular translations
  CHECK_THAT(fig3.geometry.translationDirections[0].z(), WithinAbs(0.0, 1e-9));

  const FactType fig6 = analyze(testing::twoWires()).pfsType;
  CHECK(fig6.name == "4DOF Type 2");
  CHECK(fig6.paperName);
  CHECK(fig6.translations == 2);
}

TEST_CASE("classify: a screw line reports its pitch in length per radian", "[fact_type]") {
  const FactType t = classify(spanOf({Twist::screw(Vec3(1, 0, 0), Vec3(0, 0, 1), 0.3, 1.0)}, 1.0));
  CHECK(t.name == "1DOF screw line");
  REQUIRE(t.principalPitches.size() == 1);
  CHECK_THAT(t.principalPitches[0], WithinAbs(0.3, 1e-9));
  REQUIRE(t.geometry.point);
  CHECK_THAT(*t.geometry.point, VecNear(Vec3(1, 0, 0), 1e-9));
}

TEST_CASE("classify: every wire topology on a lattice of special lines gets a catalogued name", "[fact_type]") {
  // Lines through special points along special directions produce the degenerate
  // (parallel, intersecting, coplanar, concurrent) arrangements where FACT types differ.
  const std::vector<Vec3> dirs{Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(1, 1, 0), Vec3(1, 0, 1), Vec3(0.3, 0.7, 0.2)};
  const std::vector<Vec3> pts{Vec3(0, 0, 0), Vec3(0, 0, 1), Vec3(0, 1, 0), Vec3(1, 0, 0), Vec3(1, 1, 1), Vec3(0.2, -0.6, 0.9)};
  std::vector<Line> lattice;
  for (const Vec3& d : dirs)
    for (const Vec3& p : pts) lattice.push_back({p, d});
  std::set<std::string> known;
  for (const Example& ex : catalogue()) known.insert(ex.name);

  std::set<std::string> seen;
  const auto visit = [&](const std::vector<std::size_t>& pick) {
    std::vector<Line> lines;
    for (std::size_t i : pick) lines.push_back(lattice[i]);
    const Analysis a = analyze(fromLines(lines));
    if (a.overConstrained()) return;
    seen.insert(a.pfsType.name);
    if (!known.count(a.pfsType.name)) FAIL("uncatalogued type '" << a.pfsType.name << "'");
  };
  const std::size_t N = lattice.size();
  for (std::size_t i = 0; i < N; ++i) {
    visit({i});
    for (std::size_t j = i + 1; j < N; ++j) {
      visit({i, j});
      for (std::size_t k = j + 1; k < N; ++k) visit({i, j, k});
    }
  }
  std::mt19937 rng(8);
  std::uniform_int_distribution<std::size_t> pick(0, N - 1);
  for (int trial = 0; trial < 6000; ++trial) {
    std::set<std::size_t> s;
    while (s.size() < 4u + static_cast<std::size_t>(trial % 2)) s.insert(pick(rng));
    visit({s.begin(), s.end()});
  }
  CHECK(seen.size() >= 20);  // the lattice reaches nearly all of the catalogue
}
