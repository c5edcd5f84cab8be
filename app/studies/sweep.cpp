#include "app/studies/sweep.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "app/output/figures.h"
#include "app/output/gallery.h"
#include "app/output/report_csv.h"
#include "app/scene/scene_paths.h"
#include "app/scene/units.h"
#include "fact/analysis.h"
#include "fact/mechanism.h"
#include "render/output_file.h"

namespace app {

namespace {

// "0.4 in" -> (0.4, "in").
void splitBound(const std::string& text, const std::string& what, double& value, std::string& unit) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  value = std::strtod(begin, &end);
  if (end == begin || errno == ERANGE || !std::isfinite(value)) throw UnitError(what + ": \"" + text + "\" is not a number");
  unit = end;
  const auto first = unit.find_first_not_of(" \t");
  unit = first == std::string::npos ? "" : unit.substr(first, unit.find_last_not_of(" \t") - first + 1);
  if (!unit.empty()) {
    Dimension d;
    double si = 0;
    if (!unitScale(unit, d, si)) throw UnitError(what + ": unknown unit '" + unit + "' in \"" + text + "\"");
  }
}

std::string num(double x) { return exactText(x); }

}  // namespace

double SweepFactor::at(int k) const {
  if (count <= 1 || k == 0) return from;
  if (k == count - 1) return to;
  return from + (to - from) * (static_cast<double>(k) / static_cast<double>(count - 1));  // t in [0, 1] first: no overflow on wide ranges
}

bool isRange(const std::string& value) { return value.find(':') != std::string::npos; }

SweepFactor parseSweepFactor(const std::string& text, bool random) {
  const SceneOverride o = parseSceneOverride(text);
  const std::string what = "--set " + text;
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t colon; (colon = o.value.find(':', start)) != std::string::npos; start = colon + 1) parts.push_back(o.value.substr(start, colon - start));
  parts.push_back(o.value.substr(start));
  SweepFactor f;
  f.pattern = o.path;
  if (random) {
    if (parts.size() != 2) throw UnitError(what + ": random designs draw each value from a range a:b (no :n)");
  } else {
    if (parts.size() != 3) throw UnitError(what + ": expected a range a:b:n, n values evenly from a to b (e.g. 0.4:0.6:5)");
    const std::string& n = parts[2];
    const auto b = n.find_first_not_of(" \t"), e = n.find_last_not_of(" \t");
    const std::string digits = b == std::string::npos ? "" : n.substr(b, e - b + 1);
    if (digits.empty() || digits.size() > 7 || digits.find_first_not_of("0123456789-+") != std::string::npos)
      throw UnitError(what + ": n \"" + n + "\" is not a whole number");
    f.count = std::stoi(digits);
    if (f.count < 1) throw UnitError(what + ": n must be at least 1, not " + digits);
  }
  std::string ua, ub;
  splitBound(parts[0], what, f.from, ua);
  splitBound(parts[1], what, f.to, ub);
  if (!ua.empty() && !ub.empty() && ua != ub) throw UnitError(what + ": give both ends in the same unit ('" + ua + "' and '" + ub + "')");
  f.unit = ua.empty() ? ub : ua;
  // The values between the ends are a + (b - a) t: the span must be a number too (1:1e308
  // once gave inf).
  if (!std::isfinite(f.to - f.from)) throw UnitError(what + ": the range from " + parts[0] + " to " + parts[1] + " is too wide to divide");
  return f;
}

Sweep::Sweep(const Study& study, SweepOptions options) : study_(study), options_(std::move(options)), motions_(analyticalMotionNames(study.nominal())) {
  if (options_.factors.empty()) throw UnitError("sweep: give at least one range, --set PATH=a:b:n");
  for (const SweepFactor& f : options_.factors) expandScenePath(study_.treeFor(f.pattern), f.pattern, study_.path(), true);
  if (options_.format != "csv" && options_.format != "jsonl") throw UnitError("--format " + options_.format + ": expected csv or jsonl");
  double designs = 1;
  for (const SweepFactor& f : options_.factors) designs *= f.count;
  if (options_.random == 0 && designs > 1e9) throw UnitError(fmt::format("sweep: the grid has {:.3g} designs, more than the 10^9 a sweep may have", designs));
  // The first design read as a scene: a misspelt key, a value of the wrong kind, fails
  // here as the user's mistake, not as a table of failed rows. (A design the analysis
  // rejects, a leg of zero length, is a row that says so.)
  study_.scene(design(0));
}

std::size_t Sweep::size() const {
  if (options_.random > 0) return options_.random;
  std::size_t n = 1;
  for (const SweepFactor& f : options_.factors) n *= static_cast<std::size_t>(f.count);
  return n;
}

std::vector<SceneOverride> Sweep::design(std::size_t i) const {
  std::vector<SceneOverride> out;
  std::vector<double> values(options_.factors.size());
  if (options_.random > 0) {
    for (std::size_t k = 0; k < values.size(); ++k) {
      const SweepFactor& f = options_.factors[k];
      values[k] = f.from + (f.to - f.from) * uniform01(options_.seed, k, i);
    }
  } else {
    // The last factor varies fastest, as nested loops in the order given.
    std::size_t rest = i;
    for (std::size_t k = values.size(); k-- > 0;) {
      const SweepFactor& f = options_.factors[k];
      values[k] = f.at(static_cast<int>(rest % static_cast<std::size_t>(f.count)));
      rest /= static_cast<std::size_t>(f.count);
    }
  }
  for (std::size_t k = 0; k < values.size(); ++k) {
    const SweepFactor& f = options_.factors[k];
    out.push_back({f.pattern, f.unit.empty() ? num(values[k]) : num(values[k]) + " " + f.unit});
  }
  return out;
}

std::string Sweep::header() const {
  if (options_.format != "csv") return "";
  const UnitSystem& u = study_.nominal().units;
  const std::string L = u.length;
  std::vector<std::string> cols{"design"};
  for (const SweepFactor& f : options_.factors) cols.push_back(f.pattern + (f.unit.empty() ? "" : " (" + f.unit + ")"));
  for (const char* c : {"error", "dof", "pfs_type", "afs_type"}) cols.push_back(c);
  for (const std::string& m : motions_) {
    for (const std::string& q :
         {std::string("dtheta (rad)"), "c_x (" + L + ")", "c_y (" + L + ")", "c_z (" + L + ")", std::string("v_x"), std::string("v_y"), std::string("v_z"),
          "p (" + L + "/rad)", "X'Y'Z' dx (" + L + ")", "X'Y'Z' dy (" + L + ")", "X'Y'Z' dz (" + L + ")"})
      cols.push_back(m + ": " + q);
  }
  if (study_.workspace())
    for (const std::string& q : {std::string("converged"), "hull volume (" + L + "^3)", "alpha volume (" + L + "^3)", "x min (" + L + ")", "x max (" + L + ")",
                                 "y min (" + L + ")", "y max (" + L + ")", "z min (" + L + ")", "z max (" + L + ")", std::string("max tilt (deg)"),
                                 std::string("rank"), std::string("worst condition")})
      cols.push_back("workspace: " + q);
  std::string line;
  for (const std::string& c : cols) line += (line.empty() ? "" : ",") + csvField(c);
  return line + "\n";
}

namespace {

constexpr std::size_t kWorkspaceColumns = 12;

Json workspaceJson(const WorkspaceOutcome& w) {
  Json j{{"converged_fraction", w.convergedFraction}, {"hull_volume", w.hullVolume}, {"alpha_volume", w.alphaVolume}, {"max_tilt", w.maxTilt}, {"rank", w.rank}};
  j["box"] = w.box ? Json(*w.box) : Json();
  j["worst_condition"] = w.worstCondition ? Json(*w.worstCondition) : Json();
  return j;
}

}  // namespace

std::string Sweep::row(std::size_t i, const DesignOutcome& d) const {
  const std::vector<SceneOverride> inputs = design(i);
  std::string error = d.error;
  for (const MotionOutcome& m : d.motions)
    if (!m.failure.empty()) error += (error.empty() ? "" : "; ") + ("'" + m.name + "': " + m.failure);
  if (options_.format == "jsonl") {
    Json in = Json::object();
    for (const SceneOverride& o : inputs) in[o.path] = o.value;
    Json j{{"design", i}, {"inputs", in}};
    if (!error.empty()) j["error"] = error;
    if (d.error.empty()) {
      j["dof"] = d.dof;
      j["pfs_type"] = d.pfsType;
      j["afs_type"] = d.afsType;
      Json ms = Json::array();
      for (const MotionOutcome& m : d.motions) {
        const auto opt = [](const std::optional<fact::Vec3>& v) { return v ? vec(*v) : Json(); };
        ms.push_back(Json{{"name", m.name}, {"dtheta", m.dtheta}, {"c", opt(m.c)}, {"v", opt(m.v)}, {"p", m.p ? Json(*m.p) : Json()},
                          {"translation", vec(m.translation)}});
      }
      j["motions"] = ms;
      if (d.workspace) j["workspace"] = workspaceJson(*d.workspace);
    }
    return jsonLine(j) + "\n";
  }
  std::vector<std::string> f{std::to_string(i)};
  for (const SceneOverride& o : inputs) {
    const auto space = o.value.find(' ');
    f.push_back(space == std::string::npos ? o.value : o.value.substr(0, space));
  }
  f.push_back(csvField(error));
  if (d.error.empty()) {
    f.push_back(std::to_string(d.dof));
    f.push_back(csvField(d.pfsType));
    f.push_back(csvField(d.afsType));
    for (const MotionOutcome& m : d.motions) {
      const auto three = [&](const std::optional<fact::Vec3>& v) {
        for (int k = 0; k < 3; ++k) f.push_back(v ? num((*v)[k]) : "");
      };
      f.push_back(num(m.dtheta));
      three(m.c);
      three(m.v);
      f.push_back(m.p ? num(*m.p) : "");
      three(m.translation);
    }
    if (d.workspace) {
      const WorkspaceOutcome& w = *d.workspace;
      f.push_back(num(w.convergedFraction));
      f.push_back(num(w.hullVolume));
      f.push_back(num(w.alphaVolume));
      for (int k = 0; k < 6; ++k) f.push_back(w.box ? num((*w.box)[static_cast<std::size_t>(k)]) : "");
      f.push_back(num(w.maxTilt));
      f.push_back(std::to_string(w.rank));
      f.push_back(w.worstCondition ? num(*w.worstCondition) : "");
    }
  } else {
    for (std::size_t k = 0; k < 3 + 11 * motions_.size() + (study_.workspace() ? kWorkspaceColumns : 0); ++k) f.push_back("");
  }
  std::string line;
  for (const std::string& s : f) line += (line.empty() ? "" : ",") + s;
  return line + "\n";
}

std::string Sweep::rows(std::size_t first, std::size_t last, std::size_t* failed) const {
  const std::vector<DesignOutcome> outcomes =
      study_.evaluateAll(last - first, [&](std::size_t k) { return design(first + k); }, options_.threads, progressLine("sweep", last - first, options_.quiet));
  std::string out;
  for (std::size_t k = 0; k < outcomes.size(); ++k) {
    out += row(first + k, outcomes[k]);
    const bool motionFailed = std::any_of(outcomes[k].motions.begin(), outcomes[k].motions.end(), [](const MotionOutcome& m) { return !m.failure.empty(); });
    if (failed && (!outcomes[k].error.empty() || motionFailed)) ++*failed;
  }
  return out;
}

Json Sweep::describe() const {
  Json factors = Json::array();
  for (const SweepFactor& f : options_.factors)
    factors.push_back(Json{{"path", f.pattern}, {"from", f.from}, {"to", f.to}, {"n", f.count}, {"unit", f.unit}});
  return Json{{"scene", study_.path()},
              {"factors", factors},
              {"random", options_.random},
              {"seed", options_.seed},
              {"format", options_.format},
              {"designs", size()},
              {"workspace", study_.workspace() ? Json{{"samples", study_.workspace()->samples}, {"actuate", study_.workspace()->actuate}} : Json()},
              {"header", header()}};
}

void writeSweepFigures(const Study& study, const Sweep& sweep, std::size_t first, std::size_t last, const std::string& view, const RenderOptions& ro,
                       const std::string& dir, bool gallery) {
  render::makeOutputFolder(dir);
  GallerySection sec;
  sec.id = "sweep";
  sec.title = "Sweep of " + study.nominal().name;
  sec.description = fmt::format("{} designs; each figure is view '{}' of one design.", sweep.size(),
                                view.empty() ? viewsOf(study.nominal()).front().name : view);
  std::string failures;
  for (std::size_t i = first; i < last; ++i) {
    const std::vector<SceneOverride> inputs = sweep.design(i);
    std::string caption;
    for (const SceneOverride& o : inputs) caption += (caption.empty() ? "" : ", ") + o.path + " = " + o.value;
    const std::string file = fmt::format("design-{:06d}.png", i);
    try {
      const Scene scene = study.scene(inputs);
      const fact::Analysis a = fact::analyze(scene.mechanism);
      renderView(scene, a, view.empty() ? viewsOf(scene).front() : findView(scene, view), ro, (std::filesystem::path(dir) / file).string());
      sec.items.push_back({file, fmt::format("design {}", i), caption, GalleryItem::Kind::Image});
    } catch (const fact::MechanismError& e) {
      failures += fmt::format(" Design {} ({}): {}.", i, caption, e.what());
    } catch (const SceneError& e) {
      failures += fmt::format(" Design {} ({}): {}.", i, caption, e.what());
    }
  }
  if (!failures.empty()) sec.description += " Not drawn:" + failures;
  if (gallery) {
    PageOptions page;
    page.title = "FACT Studio sweep";
    page.intro = "The designs of a sweep, one figure each; the table of their numbers is the sweep's output.";
    writeFileAtomically((std::filesystem::path(dir) / "index.html").string(), pageHtml({sec}, page));
  }
}

std::string mergeSweep(const std::vector<Part>& parts) {
  std::string out = parts.front().header.run.at("header").get<std::string>();
  for (const Part& p : parts)
    for (const std::string& line : p.lines) out += line + "\n";
  return out;
}

}  // namespace app
