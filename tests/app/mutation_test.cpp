// Mutated scenes, thousands of them: each must end as factstudio would end it for a user,
// with a report whose numbers are all finite or with a located error (exit 0, 1 or 2),
// never with an internal error (exit 3) or a signal. In process, so thousands take seconds:
// the same calls `factstudio analyze` makes, and the same verdict its main() would give.

#include <catch2/catch.hpp>

#include <filesystem>
#include <random>
#include <regex>

#include "app/model/motions.h"
#include "app/output/report.h"
#include "support/cli_runner.h"

namespace {

// What factstudio's main() makes of an analysis of `text`.
enum class Outcome { Report, UserError, InternalError };

Outcome analyzeLikeMain(const std::string& text, std::string& why, bool large) {
  try {
    app::Scene scene = app::parseScene(text, "mutant.yaml");
    // The scene's own `model: large` (Fig. 10's) counts as a large one too: the large model
    // only every 40th, as it is many times slower.
    scene.model.model = large ? app::MotionModel::Large : app::MotionModel::Linear;
    const fact::Analysis a = fact::analyze(scene.mechanism);
    const app::Json report = app::analysisJson(scene, a);
    app::analysisText(report);
    app::jsonText(report);  // throws for a non-finite number
    return Outcome::Report;
  } catch (const app::SceneError& e) {
    why = e.what();
    // A located error: file:line (the line may be 0 only for whole-file problems).
    return why.rfind("mutant.yaml", 0) == 0 ? Outcome::UserError : Outcome::InternalError;
  } catch (const app::UnitError& e) {
    why = e.what();
    return Outcome::UserError;
  } catch (const fact::MechanismError& e) {
    why = e.what();
    return Outcome::UserError;
  } catch (const std::exception& e) {
    why = e.what();
    return Outcome::InternalError;
  }
}

// One random edit of a scene's text: the kinds of damage editing by hand and tools do.
std::string mutate(const std::string& text, std::mt19937& rng) {
  std::string s = text;
  std::uniform_int_distribution<int> kind(0, 7);
  const auto pos = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n ? n - 1 : 0)(rng); };
  static const std::vector<std::string> numbers{"nan", "inf", "-inf", "1e308", "-1e308", "1e-320", "0", "-0", "1e200", "-1", "99999999999999999999", "0x10", "1e-300"};
  static const std::vector<std::string> junk{"{", "}", "[", "]", ":", ",", "&a", "*a", "? ", "!!str ", "- ", "#", "\"", "'", "\t", "\n", "~", "null", "psi", "deg"};
  switch (kind(rng)) {
    case 0: {  // a number replaced by an extreme
      static const std::regex num("-?[0-9]+(\\.[0-9]+)?");
      std::vector<std::pair<std::size_t, std::size_t>> hits;
      for (auto it = std::sregex_iterator(s.begin(), s.end(), num); it != std::sregex_iterator(); ++it)
        hits.emplace_back(static_cast<std::size_t>(it->position()), static_cast<std::size_t>(it->length()));
      if (hits.empty()) break;
      const auto [at, len] = hits[pos(hits.size())];
      s.replace(at, len, numbers[pos(numbers.size())]);
      break;
    }
    case 1:  // a byte changed
      if (!s.empty()) s[pos(s.size())] = static_cast<char>(std::uniform_int_distribution<int>(1, 255)(rng));
      break;
    case 2:  // a line dropped
    case 3: {  // a line doubled
      std::vector<std::string> lines;
      std::size_t start = 0;
      for (std::size_t i = 0; i <= s.size(); ++i)
        if (i == s.size() || s[i] == '\n') lines.push_back(s.substr(start, i - start)), start = i + 1;
      const std::size_t k = pos(lines.size());
      if (kind(rng) % 2) lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(k));
      else lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(k), lines[k]);
      s.clear();
      for (const std::string& l : lines) s += l + "\n";
      break;
    }
    case 4:  // YAML punctuation inserted
      s.insert(pos(s.size()), junk[pos(junk.size())]);
      break;
    case 5:  // cut short
      s.resize(pos(s.size()));
      break;
    case 6: {  // two lines swapped
      const std::size_t a = s.find('\n', pos(s.size())), b = s.find('\n', pos(s.size()));
      if (a != std::string::npos && b != std::string::npos && a != b) std::swap(s[a], s[b]);
      break;
    }
    default:  // a word's letters shuffled
      if (s.size() > 4) {
        const std::size_t at = pos(s.size() - 4);
        std::shuffle(s.begin() + static_cast<std::ptrdiff_t>(at), s.begin() + static_cast<std::ptrdiff_t>(at + 4), rng);
      }
  }
  return s;
}

}  // namespace

TEST_CASE("Mutated scenes give a report or a located error, never an internal error", "[robust][mutation]") {
  // The scenes as shipped, meshes named relative to scenes/: the mutants are the same in any
  // checkout (a mutation lands at a position in the text, whose length must not depend on where
  // the checkout is). Their mesh paths are made absolute after the mutation.
  std::vector<std::string> scenes;
  for (const auto& e : std::filesystem::directory_iterator(testing::source("scenes")))
    if (e.path().extension() == ".yaml") scenes.push_back(testing::slurp(e.path().string()));
  std::sort(scenes.begin(), scenes.end());
  REQUIRE(scenes.size() >= 5);
  std::mt19937 rng(11);
  int reports = 0, errors = 0;
  for (int k = 0; k < 2400; ++k) {
    std::string text = scenes[static_cast<std::size_t>(k) % scenes.size()];
    const int edits = 1 + k % 3;
    for (int e = 0; e < edits; ++e) text = mutate(text, rng);
    const std::string assets = testing::source("assets/");
    for (std::size_t at = text.find("../assets/"); at != std::string::npos; at = text.find("../assets/", at + assets.size()))
      text.replace(at, 10, assets);
    std::string why;
    // Every 40th also through the large-deflection model (slower, so fewer).
    const Outcome o = analyzeLikeMain(text, why, k % 40 == 0);
    if (o == Outcome::InternalError) {
      INFO("mutant " << k << ": " << why << "\n--- scene ---\n" << text);
      FAIL_CHECK("an internal error for a user's scene");
    }
    (o == Outcome::Report ? reports : errors)++;
  }
  // Both kinds occur: the mutations neither all break the scenes nor all miss.
  CHECK(reports > 200);
  CHECK(errors > 200);
  WARN(reports << " mutants analysed, " << errors << " rejected with a located error");
}
