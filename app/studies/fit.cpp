#include "app/studies/fit.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "app/model/motions.h"
#include "app/output/number_text.h"
#include "app/scene/units.h"
#include "fact/analysis.h"
#include "fact/rigid_transform.h"

namespace app {

namespace {
// A design the reader or the analysis rejects on the way (a diameter stepped below zero):
// residuals far larger than any real one, so the solver turns back.
constexpr double kRejected = 1e6;
}  // namespace

SceneFit::SceneFit(const Study& study, FitOptions options) : study_(study), options_(std::move(options)) {
  const Scene& scene = study_.nominal();
  std::string names;
  for (const MeasuredMotion& m : scene.measured) names += (names.empty() ? "" : ", ") + ("'" + m.name + "'");
  if (scene.measured.empty()) throw UnitError("fit: " + study_.path() + " has no measured_motions to fit to");
  if (options_.measured.empty()) throw UnitError("fit: name the measured motions to fit to, --measured NAME (the scene has " + names + ")");
  if (options_.free.empty()) throw UnitError("fit: name the parameters to fit, --free PATH (e.g. --free materials.silicone.E, --free calibration)");
  if (options_.noise && !(*options_.noise > 0)) throw UnitError("--noise must be positive");
  for (const std::string& f : options_.free)
    for (const SceneNumber& n : study_.numbers(f)) {
      for (const SceneNumber& p : parameters_)
        if (p.path == n.path) throw UnitError("--free " + f + ": " + n.path + " is free already");
      parameters_.push_back(n);
    }
  // Each measured motion is compared with the actuation entry that drives the robot as it
  // was driven then: a pressures entry at its pressure, or else one that matches it.
  const fact::Analysis a = fact::analyze(scene.mechanism);
  const SceneMotions motions = computeMotions(scene, a, ModelOptions{});
  for (const std::string& name : options_.measured) {
    const auto known = std::find_if(scene.measured.begin(), scene.measured.end(), [&](const MeasuredMotion& m) { return m.name == name; });
    if (known == scene.measured.end()) throw UnitError("--measured '" + name + "': " + study_.path() + " has no measured motion of that name (it has " + names + ")");
    const ActuationSpec* chosen = nullptr;
    for (const ActuationSpec& s : scene.actuation) {
      const Motion* m = motions.find(s.name);
      if (!m || m->measured != name) continue;
      if (!chosen || (chosen->mode == ActuationSpec::Mode::MatchMotion && s.mode != ActuationSpec::Mode::MatchMotion)) chosen = &s;
    }
    if (!chosen)
      throw UnitError("--measured '" + name + "': no actuation entry is compared with it; add one that drives the robot as it was driven then "
                      "(pressures: at the motion's pressure, or match_motion: " + name + ")");
    if (chosen->mode == ActuationSpec::Mode::MatchMotion && !options_.quiet)
      std::cerr << "factstudio: fit: '" << name << "' is compared with '" << chosen->name
                << "', whose load is chosen to match its rotation: only where the stage moves, not how far it turns, is fitted\n";
    pairings_.push_back({name, chosen->name});
  }
}

std::vector<SceneOverride> SceneFit::overridesOf(const Eigen::VectorXd& x) const {
  std::vector<SceneOverride> out;
  for (std::size_t j = 0; j < parameters_.size(); ++j) out.push_back({parameters_[j].path, parameters_[j].textOf(x[static_cast<Eigen::Index>(j)])});
  return out;
}

Eigen::VectorXd SceneFit::residuals(const Eigen::VectorXd& x) const {
  const Scene& scene = study_.nominal();
  const double L = scene.units.metresPerLength;
  Eigen::VectorXd r(static_cast<Eigen::Index>(9 * pairings_.size()));
  const DesignOutcome d = study_.evaluate(overridesOf(x));
  for (std::size_t k = 0; k < pairings_.size(); ++k) {
    const MotionOutcome* m = d.error.empty() ? d.find(pairings_[k].motion) : nullptr;
    const auto measured = std::find_if(scene.measured.begin(), scene.measured.end(), [&](const MeasuredMotion& mm) { return mm.name == pairings_[k].measured; });
    for (int p = 0; p < 3; ++p) {
      const auto row = static_cast<Eigen::Index>(9 * k + 3 * static_cast<std::size_t>(p));
      if (!m || !m->failure.empty()) {
        r.segment<3>(row).setConstant(kRejected);
        continue;
      }
      // The stage carried by the model's motion, as a rigid body: its exponential.
      const fact::Vec3 moved = fact::exp(m->screw).applyToPoint(measured->before[static_cast<std::size_t>(p)]);
      r.segment<3>(row) = (moved - measured->after[static_cast<std::size_t>(p)]) / L;
    }
  }
  return r;
}

Json SceneFit::run(std::string* fittedScene) const {
  const Scene& scene = study_.nominal();
  const auto n = static_cast<Eigen::Index>(parameters_.size());
  fact::LeastSquaresProblem problem;
  problem.start.resize(n);
  problem.scale.resize(n);
  // A number's typical size is itself; a zero coordinate takes the robot's size.
  const fact::Analysis a = fact::analyze(scene.mechanism);
  for (Eigen::Index j = 0; j < n; ++j) {
    problem.start[j] = parameters_[static_cast<std::size_t>(j)].value;
    problem.scale[j] = std::abs(problem.start[j]) > 0 ? std::abs(problem.start[j]) : a.lengthScale / scene.units.metresPerLength;
  }
  problem.residuals = [this](const Eigen::VectorXd& x) { return residuals(x); };
  if (options_.noise) problem.noise = *options_.noise;
  const Eigen::VectorXd r0 = residuals(problem.start);
  if (r0.cwiseAbs().maxCoeff() >= kRejected)
    throw UnitError("fit: the model gives no motion for the scene as it stands, so there is nothing to start from: " + study_.evaluate({}).error);
  const fact::LeastSquaresFit fit = fact::fitLeastSquares(problem);

  Json params = Json::array();
  bool allIdentifiable = true;
  for (Eigen::Index j = 0; j < n; ++j) {
    const SceneNumber& p = parameters_[static_cast<std::size_t>(j)];
    const bool ok = fit.identifiable[static_cast<std::size_t>(j)];
    allIdentifiable = allIdentifiable && ok;
    params.push_back(Json{{"path", p.path},
                          {"unit", p.unit},
                          {"start", p.value},
                          {"identifiable", ok},
                          {"fitted", ok ? Json(fit.x[j]) : Json()},
                          {"standard_error", ok ? Json(fit.standardErrors[j]) : Json()}});
  }
  Json points = Json::array();
  for (std::size_t k = 0; k < pairings_.size(); ++k)
    for (int p = 0; p < 3; ++p) {
      const auto row = static_cast<Eigen::Index>(9 * k + 3 * static_cast<std::size_t>(p));
      const fact::Vec3 before = r0.segment<3>(row), after = fit.residuals.segment<3>(row);
      points.push_back(Json{{"measured", pairings_[k].measured}, {"point", p + 1}, {"residual_start", vec(before)}, {"residual", vec(after)}, {"distance", after.norm()}});
    }
  Json pairs = Json::array();
  for (const FitPairing& pr : pairings_) pairs.push_back(Json{{"measured", pr.measured}, {"motion", pr.motion}});
  Json sv = Json::array();
  for (Eigen::Index k = 0; k < fit.singularValues.size(); ++k) sv.push_back(fit.singularValues[k]);
  const double m = static_cast<double>(r0.size());
  Json report{{"schema_version", kReportSchemaVersion},
              {"scene", study_.path()},
              {"model", study_.model().model == MotionModel::Large ? "large" : "linear"},
              {"length_unit", scene.units.length},
              {"pairings", pairs},
              {"parameters", params},
              {"identifiable", allIdentifiable},
              {"rank", fit.rank},
              {"singular_values", sv},
              {"noise", Json{{"value", fit.noise}, {"estimated", !options_.noise}}},
              {"rms_start", std::sqrt(r0.squaredNorm() / m)},
              {"rms", std::sqrt(fit.residuals.squaredNorm() / m)},
              {"points", points},
              {"solver", Json{{"method", "Levenberg-Marquardt (Eigen), central-difference Jacobian"},
                              {"converged", fit.converged},
                              {"message", fit.message},
                              {"iterations", fit.iterations},
                              {"evaluations", fit.evaluations}}}};
  if (fittedScene) {
    // Only identified values are written: the others keep what the file says.
    std::vector<SceneNumber> numbers;
    std::vector<double> values;
    for (Eigen::Index j = 0; j < n; ++j)
      if (fit.identifiable[static_cast<std::size_t>(j)]) {
        numbers.push_back(parameters_[static_cast<std::size_t>(j)]);
        values.push_back(fit.x[j]);
      }
    *fittedScene = replaceNumbers(study_.text(), numbers, values);
  }
  return report;
}

std::string replaceNumbers(const std::string& text, const std::vector<SceneNumber>& numbers, const std::vector<double>& values) {
  // From the end of the file backwards, so that earlier offsets stay right.
  std::vector<std::size_t> order(numbers.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return numbers[a].offset > numbers[b].offset; });
  std::string out = text;
  std::vector<SceneOverride> added;
  for (std::size_t k : order) {
    const SceneNumber& n = numbers[k];
    const std::string now = n.textOf(n.value), next = n.textOf(values[k]);
    if (n.offset == std::string::npos) {
      added.push_back({n.path, next});
      continue;
    }
    // The scalar as written: the number, then its unit after any spaces.
    std::size_t end = n.offset;
    while (end < out.size() && std::string("0123456789+-.eE").find(out[end]) != std::string::npos) ++end;
    if (!n.unit.empty()) {
      std::size_t u = end;
      while (u < out.size() && (out[u] == ' ' || out[u] == '\t')) ++u;
      if (out.compare(u, n.unit.size(), n.unit) != 0) throw UnitError("cannot find " + n.path + " (" + now + ") in the scene's text to replace it");
      end = u + n.unit.size();
    }
    if (end == n.offset) throw UnitError("cannot find " + n.path + " (" + now + ") in the scene's text to replace it");
    out.replace(n.offset, end - n.offset, next);
  }
  if (!added.empty()) {
    // Keys the file did not have (a calibration's scale) cannot be placed in its text:
    // they are listed at the end as the --set options that give them.
    out += "\n# Fitted values of keys this file does not give; add them, or pass them as:\n";
    for (const SceneOverride& o : added) out += "#   --set '" + o.path + "=" + o.value + "'\n";
  }
  return out;
}

std::string fitText(const Json& r) {
  const std::string L = r["length_unit"].get<std::string>();
  std::string out = fmt::format("Fit of {} ({} model) to ", r["scene"].get<std::string>(), r["model"].get<std::string>());
  std::string pairs;
  for (const Json& p : r["pairings"]) pairs += (pairs.empty() ? "" : ", ") + fmt::format("'{}' (as '{}')", p["measured"].get<std::string>(), p["motion"].get<std::string>());
  out += pairs + "\n\nParameters:\n";
  for (const Json& p : r["parameters"]) {
    const std::string unit = p["unit"].get<std::string>().empty() ? "" : " " + p["unit"].get<std::string>();
    if (p["identifiable"].get<bool>())
      out += fmt::format("  {:<34} {} -> {} ± {}{}\n", p["path"].get<std::string>(), decimalText(p["start"].get<double>()), decimalText(p["fitted"].get<double>()),
                         decimalText(p["standard_error"].get<double>()), unit);
    else
      out += fmt::format("  {:<34} {}{}: NOT IDENTIFIABLE from these measurements (it trades off against the others; fix it or add data)\n", p["path"].get<std::string>(),
                         decimalText(p["start"].get<double>()), unit);
  }
  out += fmt::format("\nJacobian rank {} of {}; point noise {} {} ({})\n", r["rank"].get<int>(), r["parameters"].size(), decimalText(r["noise"]["value"].get<double>()), L,
                     r["noise"]["estimated"].get<bool>() ? "estimated from the residuals" : "given");
  out += fmt::format("RMS point residual: {} {} at the start, {} {} fitted ({})\n", decimalText(r["rms_start"].get<double>()), L, decimalText(r["rms"].get<double>()), L,
                     r["solver"]["message"].get<std::string>());
  out += "\nResidual per point (model - measured):\n";
  for (const Json& p : r["points"]) {
    const auto v = [](const Json& j) { return fmt::format("({}, {}, {})", decimalText(j[0].get<double>()), decimalText(j[1].get<double>()), decimalText(j[2].get<double>())); };
    out += fmt::format("  {} point {}: {} -> {} {}\n", p["measured"].get<std::string>(), p["point"].get<int>(), v(p["residual_start"]), v(p["residual"]), L);
  }
  return out;
}

}  // namespace app
