#include "app/studies/tolerance.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <numeric>

#include "app/output/number_text.h"
#include "app/scene/scene_paths.h"
#include "app/scene/units.h"

namespace app {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// The numbers of one motion, in toleranceQuantities() order; empty entries: undefined
// (no axis for a pure translation).
std::vector<std::optional<double>> quantitiesOf(const MotionOutcome& m) {
  std::vector<std::optional<double>> q;
  for (int k = 0; k < 3; ++k) q.push_back(m.c ? std::optional<double>((*m.c)[k]) : std::nullopt);
  for (int k = 0; k < 3; ++k) q.push_back(m.v ? std::optional<double>((*m.v)[k]) : std::nullopt);
  q.push_back(m.p);
  q.push_back(m.dtheta);
  for (int k = 0; k < 3; ++k) q.push_back(m.translation[k]);
  return q;
}

Json outcomeJson(const DesignOutcome& d) {
  if (!d.error.empty()) return Json{{"error", d.error}};
  Json motions = Json::array();
  for (const MotionOutcome& m : d.motions) {
    if (!m.failure.empty()) {
      motions.push_back(Json{{"failure", m.failure}});
      continue;
    }
    Json q = Json::array();
    for (const auto& x : quantitiesOf(m)) q.push_back(x ? Json(*x) : Json());
    motions.push_back(q);
  }
  return motions;
}

// What a sample's workspace comes to, in the order workspaceQuantityNames() names them.
const std::vector<std::string>& workspaceQuantityNames() {
  static const std::vector<std::string> names{"hull volume", "alpha volume", "max tilt", "worst condition", "converged"};
  return names;
}
Json workspaceJson(const DesignOutcome& d) {
  if (!d.workspace) return Json();
  const WorkspaceOutcome& w = *d.workspace;
  return Json::array({w.hullVolume, w.alphaVolume, w.maxTilt, w.worstCondition ? Json(*w.worstCondition) : Json(), w.convergedFraction});
}

// Quantile of sorted values, linearly interpolated between order statistics (Hyndman and
// Fan's type 7, the default of R and NumPy).
double quantile(const std::vector<double>& sorted, double q) {
  const double h = (static_cast<double>(sorted.size()) - 1.0) * q;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

// The sample mean, standard deviation and 5/50/95 % quantiles of `v` into `q` (two
// samples at least). The mean is shifted by the first sample: exact when every sample is
// the same, and without the cancellation of a small spread about a large mean.
void addStatistics(Json& q, std::vector<double> v) {
  if (v.size() < 2) return;
  double shiftedSum = 0;
  for (double x : v) shiftedSum += x - v.front();
  const double mean = v.front() + shiftedSum / static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  std::sort(v.begin(), v.end());
  q["mean"] = mean;
  q["sd"] = std::sqrt(ss / static_cast<double>(v.size() - 1));
  q["q05"] = quantile(v, 0.05);
  q["q50"] = quantile(v, 0.50);
  q["q95"] = quantile(v, 0.95);
}

}  // namespace

const std::vector<std::string>& toleranceQuantities() {
  static const std::vector<std::string> q{"c_x", "c_y", "c_z", "v_x", "v_y", "v_z", "p", "dtheta", "dx", "dy", "dz"};
  return q;
}

ToleranceSpec parseTolerance(const std::string& text) {
  const std::string what = "--tolerance " + text;
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw UnitError(what + ": expected PATH=±X, e.g. 'constraints[*].diameter=±2%' or 'constraints[0].from=±0.02 in'");
  ToleranceSpec t;
  t.pattern = trim(text.substr(0, eq));
  std::string v = trim(text.substr(eq + 1));
  if (v.rfind("±", 0) == 0) v = v.substr(std::string("±").size());
  else if (v.rfind("+-", 0) == 0) v = v.substr(2);
  else throw UnitError(what + ": a tolerance starts with ± (or +-), e.g. ±0.02 in");
  v = trim(v);
  if (!v.empty() && v.back() == '%') {
    t.relative = true;
    v = trim(v.substr(0, v.size() - 1));
  }
  const char* begin = v.c_str();
  char* end = nullptr;
  errno = 0;
  t.amount = std::strtod(begin, &end);
  if (end == begin || errno == ERANGE || !std::isfinite(t.amount)) throw UnitError(what + ": \"" + v + "\" is not a number");
  if (t.amount < 0) throw UnitError(what + ": a tolerance is a half-width, and cannot be negative");
  t.unit = trim(end);
  if (!t.unit.empty()) {
    if (t.relative) throw UnitError(what + ": a percentage takes no unit");
    Dimension d;
    double si = 0;
    if (!unitScale(t.unit, d, si)) throw UnitError(what + ": unknown unit '" + t.unit + "'");
  }
  return t;
}

std::string ToleranceParameter::textOf(double value) const { return unit.empty() ? exactText(value) : exactText(value) + " " + unit; }

ToleranceStudy::ToleranceStudy(const Study& study, ToleranceOptions options) : study_(study), options_(std::move(options)) {
  if (options_.specs.empty()) throw UnitError("tolerance: give at least one --tolerance PATH=±X");
  if (options_.samples < 2) throw UnitError("--samples must be at least 2 (a spread needs two samples)");
  // The report's quantiles need every sample in memory at once (about 1 kB each).
  if (options_.samples > 2000000) throw UnitError("--samples may be at most 2000000 (the quantiles hold every sample in memory)");
  if (options_.distribution != "uniform" && options_.distribution != "normal")
    throw UnitError("--distribution " + options_.distribution + ": expected uniform or normal");
  const UnitSystem& units = study_.nominal().units;
  for (const ToleranceSpec& t : options_.specs) {
    for (const SceneNumber& n : study_.numbers(t.pattern)) {
      ToleranceParameter p;
      p.path = n.path;
      if (t.unit.empty() || t.relative) {
        p.unit = n.unit;
        p.nominal = n.value;
        p.halfWidth = t.relative ? std::abs(n.value) * t.amount / 100.0 : t.amount;
      } else {
        // An absolute tolerance in its own unit: the value is restated in that unit, so the
        // scene reader checks that the field is of its kind (a length tolerance on E fails).
        Dimension dt, dv;
        double st = 0, sv = 0;
        unitScale(t.unit, dt, st);
        if (!n.unit.empty()) {
          if (!unitScale(n.unit, dv, sv) || dv != dt)
            throw UnitError("--tolerance " + t.pattern + "=±" + exactText(t.amount) + " " + t.unit + ": " + n.path + " is \"" + n.textOf(n.value) +
                            "\", not a " + dimensionName(dt));
        } else {
          sv = units.toSi(1.0, dt);
        }
        p.unit = t.unit;
        p.nominal = n.value * (sv / st);
        if (n.unit == t.unit) p.nominal = n.value;  // no conversion, no rounding
        p.halfWidth = t.amount;
      }
      // A tolerance beyond any value's reach would overflow the variances (and the samples'
      // text): at most a million times the value, or a million where the value is below 1.
      if (!(p.halfWidth <= 1e6 * std::max(1.0, std::abs(p.nominal))))
        throw UnitError("--tolerance " + t.pattern + ": ±" + exactText(p.halfWidth) + (p.unit.empty() ? "" : " " + p.unit) + " on " + p.path + " (" +
                        p.textOf(p.nominal) + ") is out of range: a tolerance may be at most a million times its value (a million, for values below 1)");
      for (const ToleranceParameter& q : parameters_)
        if (q.path == p.path) throw UnitError("--tolerance " + t.pattern + ": " + p.path + " has a tolerance already");
      parameters_.push_back(p);
    }
  }
}

double ToleranceStudy::variance(std::size_t j) const {
  const double h = parameters_[j].halfWidth;
  return options_.distribution == "normal" ? (h / 3.0) * (h / 3.0) : h * h / 3.0;
}

std::vector<double> ToleranceStudy::sample(std::size_t i) const {
  std::vector<double> x(parameters_.size());
  for (std::size_t j = 0; j < x.size(); ++j) {
    const ToleranceParameter& p = parameters_[j];
    double e = 0;
    if (options_.distribution == "normal") {
      // Box-Muller from two counter-based uniforms; a tolerance of ±X is 3 sigma.
      const double u1 = 1.0 - uniform01(options_.seed, 2 * j, i), u2 = uniform01(options_.seed, 2 * j + 1, i);
      e = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2) * p.halfWidth / 3.0;
    } else {
      e = (2.0 * uniform01(options_.seed, 2 * j, i) - 1.0) * p.halfWidth;
    }
    x[j] = p.nominal + e;
  }
  return x;
}

std::vector<SceneOverride> ToleranceStudy::overridesOf(const std::vector<double>& values) const {
  std::vector<SceneOverride> out;
  for (std::size_t j = 0; j < values.size(); ++j) out.push_back({parameters_[j].path, parameters_[j].textOf(values[j])});
  return out;
}

std::vector<std::string> ToleranceStudy::sampleLines(std::size_t first, std::size_t last) const {
  const std::vector<DesignOutcome> outcomes = study_.evaluateAll(
      last - first, [&](std::size_t k) { return overridesOf(sample(first + k)); }, options_.threads, progressLine("tolerance", last - first, options_.quiet));
  std::vector<std::string> lines;
  for (std::size_t k = 0; k < outcomes.size(); ++k) {
    Json values = Json::array();
    for (double x : sample(first + k)) values.push_back(x);
    Json line = Json::array({first + k, values, outcomeJson(outcomes[k])});
    if (study_.workspace()) line.push_back(workspaceJson(outcomes[k]));
    lines.push_back(line.dump());
  }
  return lines;
}

Json ToleranceStudy::runDescription() const {
  const Scene& scene = study_.nominal();
  std::vector<double> nominal;
  for (const ToleranceParameter& p : parameters_) nominal.push_back(p.nominal);
  // Sensitivities by central differences, a hundredth of each tolerance either side: the
  // step is small against the tolerance (first order) and large against the solver's
  // round-off. A parameter with zero tolerance moves nothing.
  std::vector<std::vector<double>> designs{nominal};
  for (std::size_t j = 0; j < parameters_.size(); ++j)
    for (const double side : {1.0, -1.0}) {
      std::vector<double> x = nominal;
      x[j] += side * 0.01 * parameters_[j].halfWidth;
      designs.push_back(x);
    }
  const std::vector<DesignOutcome> d = study_.evaluateAll(designs.size(), [&](std::size_t k) { return overridesOf(designs[k]); }, options_.threads);
  if (!d[0].error.empty()) throw SceneError({study_.path(), 0, 0}, "", "the nominal design cannot be analysed: " + d[0].error);
  Json params = Json::array();
  for (std::size_t j = 0; j < parameters_.size(); ++j)
    params.push_back(Json{{"path", parameters_[j].path}, {"unit", parameters_[j].unit}, {"nominal", parameters_[j].nominal},
                          {"tolerance", parameters_[j].halfWidth}, {"variance", variance(j)}});
  Json motions = Json::array();
  const std::size_t nq = toleranceQuantities().size();
  for (std::size_t m = 0; m < d[0].motions.size(); ++m) {
    const MotionOutcome& mo = d[0].motions[m];
    Json sens = Json::array();  // [quantity][parameter]
    const auto nominalQ = quantitiesOf(mo);
    for (std::size_t q = 0; q < nq; ++q) {
      Json row = Json::array();
      for (std::size_t j = 0; j < parameters_.size(); ++j) {
        const DesignOutcome &plus = d[1 + 2 * j], &minus = d[2 + 2 * j];
        const double step = 0.01 * parameters_[j].halfWidth;
        if (step == 0.0) {
          row.push_back(0.0);
          continue;
        }
        if (!plus.error.empty() || !minus.error.empty() || !plus.motions[m].failure.empty() || !minus.motions[m].failure.empty()) {
          row.push_back(Json());
          continue;
        }
        const auto a = quantitiesOf(plus.motions[m])[q], b = quantitiesOf(minus.motions[m])[q];
        row.push_back(a && b ? Json((*a - *b) / (2.0 * step)) : Json());
      }
      sens.push_back(row);
    }
    Json nq_ = Json::array();
    for (const auto& x : nominalQ) nq_.push_back(x ? Json(*x) : Json());
    motions.push_back(Json{{"name", mo.name}, {"nominal", mo.failure.empty() ? nq_ : Json()}, {"failure", mo.failure}, {"sensitivities", sens}});
  }
  Json workspace;
  if (study_.workspace())
    workspace = Json{{"samples", study_.workspace()->samples}, {"actuate", study_.workspace()->actuate}, {"nominal", workspaceJson(d[0])},
                     {"length_unit", scene.units.length}};
  return Json{{"scene", study_.path()},
              {"workspace", workspace},
              {"model", study_.model().model == MotionModel::Large ? "large" : "linear"},
              {"samples", options_.samples},
              {"seed", options_.seed},
              {"distribution", options_.distribution},
              {"length_unit", scene.units.length},
              {"plane", scene.axisPlane ? "where it crosses the report plane" : "nearest the origin"},
              {"parameters", params},
              {"motions", motions}};
}

Json toleranceReport(const Json& run, const std::vector<std::string>& lines) {
  const std::vector<std::string>& names = toleranceQuantities();
  const std::size_t nm = run["motions"].size(), nq = names.size();
  // values[m][q]: every sample's value; failed samples are counted apart.
  std::vector<std::vector<std::vector<double>>> values(nm, std::vector<std::vector<double>>(nq));
  std::size_t failed = 0;
  std::vector<std::size_t> motionFailed(nm, 0);
  std::string firstFailure;
  for (const std::string& line : lines) {
    const Json s = Json::parse(line);
    const Json& outcome = s.at(2);
    if (outcome.is_object()) {
      ++failed;
      if (firstFailure.empty()) firstFailure = outcome.value("error", "");
      continue;
    }
    for (std::size_t m = 0; m < nm; ++m) {
      const Json& q = outcome.at(m);
      if (q.is_object()) {
        ++motionFailed[m];
        if (firstFailure.empty()) firstFailure = q.value("failure", "");
        continue;
      }
      for (std::size_t k = 0; k < nq; ++k)
        if (q.at(k).is_number()) values[m][k].push_back(q.at(k).get<double>());
    }
  }
  const Json& params = run["parameters"];
  Json motions = Json::array();
  for (std::size_t m = 0; m < nm; ++m) {
    const Json& rm = run["motions"][m];
    Json quantities = Json::array();
    std::vector<double> shareOfC(params.size(), 0.0);
    for (std::size_t k = 0; k < nq; ++k) {
      std::vector<double> v = values[m][k];
      Json q{{"name", names[k]}, {"n", v.size()}, {"nominal", rm["nominal"].is_array() ? rm["nominal"][k] : Json()}};
      // First order: var q = sum_j (dq/dx_j)^2 var x_j.
      double predicted = 0;
      bool known = true;
      for (std::size_t j = 0; j < params.size(); ++j) {
        const Json& s = rm["sensitivities"][k][j];
        if (!s.is_number()) {
          known = false;
          continue;
        }
        const double part = s.get<double>() * s.get<double>() * params[j]["variance"].get<double>();
        predicted += part;
        if (k < 3) shareOfC[j] += part;
      }
      q["predicted_sd"] = known ? Json(std::sqrt(predicted)) : Json();
      addStatistics(q, std::move(v));
      quantities.push_back(q);
    }
    const double total = std::accumulate(shareOfC.begin(), shareOfC.end(), 0.0);
    std::vector<std::size_t> order(params.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return shareOfC[a] > shareOfC[b]; });
    Json ranking = Json::array();
    for (std::size_t j : order)
      ranking.push_back(Json{{"parameter", params[j]["path"]}, {"share_of_c_variance", total > 0 ? shareOfC[j] / total : 0.0}});
    Json sens = Json::object();
    for (std::size_t k = 0; k < nq; ++k) sens[names[k]] = rm["sensitivities"][k];
    motions.push_back(Json{{"name", rm["name"]}, {"failed_samples", motionFailed[m]}, {"quantities", quantities}, {"sensitivities", sens}, {"ranking", ranking}});
  }
  Json report{{"schema_version", kReportSchemaVersion},
              {"scene", run["scene"]},
              {"model", run["model"]},
              {"samples", lines.size()},
              {"seed", run["seed"]},
              {"distribution", run["distribution"]},
              {"length_unit", run["length_unit"]},
              {"c_convention", run["plane"]},
              {"failed_samples", failed},
              {"parameters", params},
              {"motions", motions}};
  if (!firstFailure.empty()) report["first_failure"] = firstFailure;
  if (run.contains("workspace") && !run["workspace"].is_null()) {
    // Each sample's workspace: the statistics of its volumes, tilt and conditioning.
    const std::vector<std::string>& wn = workspaceQuantityNames();
    std::vector<std::vector<double>> wv(wn.size());
    for (const std::string& line : lines) {
      const Json s = Json::parse(line);
      if (s.size() < 4 || !s.at(3).is_array()) continue;
      for (std::size_t k = 0; k < wn.size(); ++k)
        if (s.at(3).at(k).is_number()) wv[k].push_back(s.at(3).at(k).get<double>());
    }
    Json quantities = Json::array();
    for (std::size_t k = 0; k < wn.size(); ++k) {
      std::vector<double> v = wv[k];
      const Json& nominal = run["workspace"]["nominal"];
      Json q{{"name", wn[k]}, {"n", v.size()}, {"nominal", nominal.is_array() ? nominal[k] : Json()}};
      addStatistics(q, std::move(v));
      quantities.push_back(q);
    }
    report["workspace"] = Json{{"samples", run["workspace"]["samples"]}, {"actuate", run["workspace"]["actuate"]}, {"quantities", quantities}};
  }
  return report;
}

bool toleranceIncomplete(const Json& r) {
  bool any = r["failed_samples"].get<std::size_t>() > 0;
  for (const Json& m : r["motions"]) any = any || m["failed_samples"].get<std::size_t>() > 0;
  return any;
}

std::string toleranceText(const Json& r) {
  const std::string L = r["length_unit"].get<std::string>();
  std::string out = fmt::format("Tolerance study of {} ({} model): {} samples, seed {}, {} errors\n", r["scene"].get<std::string>(),
                                r["model"].get<std::string>(), r["samples"].get<std::size_t>(), r["seed"].get<std::uint64_t>(),
                                r["distribution"].get<std::string>() == "normal" ? "normal (tolerance = 3 sigma)" : "uniform");
  out += "\nParameters (nominal ± tolerance):\n";
  for (const Json& p : r["parameters"]) {
    const std::string unit = p["unit"].get<std::string>().empty() ? "" : " " + p["unit"].get<std::string>();
    out += fmt::format("  {:<40} {} ± {}{}\n", p["path"].get<std::string>(), decimalText(p["nominal"].get<double>()), decimalText(p["tolerance"].get<double>()), unit);
  }
  if (r["failed_samples"].get<std::size_t>() > 0)
    out += fmt::format("\n{} samples could not be analysed, e.g.: {}\n", r["failed_samples"].get<std::size_t>(), r.value("first_failure", ""));
  const auto cell = [](const Json& x) { return x.is_number() ? decimalText(x.get<double>()) : std::string("-"); };
  for (const Json& m : r["motions"]) {
    out += fmt::format("\nMotion '{}' (c: the axis point {}; dx, dy, dz: X'Y'Z')\n", m["name"].get<std::string>(), r["c_convention"].get<std::string>());
    out += fmt::format("  {:<10} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11}\n", "", "nominal", "mean", "sd", "1st-order", "5 %", "50 %", "95 %");
    for (const Json& q : m["quantities"]) {
      out += fmt::format("  {:<10} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11}\n", q["name"].get<std::string>(), cell(q["nominal"]),
                         cell(q.value("mean", Json())), cell(q.value("sd", Json())), cell(q["predicted_sd"]), cell(q.value("q05", Json())),
                         cell(q.value("q50", Json())), cell(q.value("q95", Json())));
    }
    if (m["failed_samples"].get<std::size_t>() > 0) out += fmt::format("  ({} samples: the model found no motion)\n", m["failed_samples"].get<std::size_t>());
    out += "  What moves c most (share of its first-order variance):\n";
    int shown = 0;
    for (const Json& k : m["ranking"]) {
      if (shown++ == 5) break;
      out += fmt::format("    {:>5.1f} %  {}\n", 100.0 * k["share_of_c_variance"].get<double>(), k["parameter"].get<std::string>());
    }
  }
  if (r.contains("workspace")) {
    const Json& w = r["workspace"];
    out += fmt::format("\nWorkspace of each sample ({} samples of the actuation box; volumes in {}^3, tilt in deg)\n", w["samples"].get<std::size_t>(), L);
    out += fmt::format("  {:<16} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11}\n", "", "nominal", "mean", "sd", "5 %", "50 %", "95 %");
    for (const Json& q : w["quantities"])
      out += fmt::format("  {:<16} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11}\n", q["name"].get<std::string>(), cell(q["nominal"]), cell(q.value("mean", Json())),
                         cell(q.value("sd", Json())), cell(q.value("q05", Json())), cell(q.value("q50", Json())), cell(q.value("q95", Json())));
  }
  out += fmt::format("\nLengths in {}; c and the translations in {}, p in {}/rad, dtheta in rad.\n", L, L, L);
  return out;
}

}  // namespace app
