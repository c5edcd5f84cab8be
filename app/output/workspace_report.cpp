#include "app/output/workspace_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <iostream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <thread>

#include "app/output/figures.h"
#include "render/gltf.h"
#include "render/png.h"

namespace app {

namespace {

constexpr double kDeg = 180.0 / M_PI;

// Shortest text that reads back as the same double. A number that is not finite is a bug
// in what computed it, never something to write.
std::string num(double v) {
  if (!std::isfinite(v)) throw std::logic_error("workspace: a sample's value is not finite");
  return fmt::format("{}", v);
}

std::size_t singularCount(std::size_t axes) { return std::min<std::size_t>(6, axes); }

// The columns of the ranges, in row order after the flags.
const std::vector<std::string>& rangeNames() {
  static const std::vector<std::string> names{"x", "y", "z", "tx", "ty", "tz", "rx", "ry", "rz", "tilt", "twist"};
  return names;
}

std::string axisUnit(const Json& axis) { return axis.at("unit").get<std::string>(); }

}  // namespace

Json workspaceRun(const Scene& scene, const Workspace& w, const ModelOptions& model, const std::string& format) {
  const UnitSystem& u = scene.units;
  Json axes = Json::array();
  std::string sigmaUnit;
  for (const WorkspaceAxis& a : w.options().axes) {
    const Dimension d = a.dimension();
    const std::string unit = d == Dimension::Number ? "1" : u.label(d);
    axes.push_back({{"name", a.name}, {"unit", unit}, {"from", u.fromSi(a.lo, d)}, {"to", u.fromSi(a.hi, d)}});
    const std::string s = u.label(Dimension::Length) + "/" + unit;
    sigmaUnit = sigmaUnit.empty() || sigmaUnit == s ? s : u.label(Dimension::Length) + " per axis unit";
  }
  Json run{{"format", format},
           {"model", model.model == MotionModel::Large ? "large" : "linear"},
           {"active_legs", model.activeLegs == ActiveLegModel::Rod ? "rod" : model.activeLegs == ActiveLegModel::Actuator ? "actuator" : "auto"},
           {"segments", model.segments},
           {"units", {{"length", u.label(Dimension::Length)}, {"sigma", sigmaUnit}}},
           {"length_scale", u.fromSi(w.lengthScale(), Dimension::Length)},
           {"axes", axes},
           {"point", vec(w.options().point / u.metresPerLength)},
           {"samples", w.size()},
           {"sampling", w.options().grid > 0   ? fmt::format("grid of {} levels per axis", w.options().grid)
                          : w.corners() > 0 ? fmt::format("the box's {} corners, then the Kronecker sequence (R_d)", w.corners())
                                            : "Kronecker sequence (R_d)"},
           {"grid", w.options().grid},
           {"corners", w.corners()},
           {"block", kWorkspaceBlock}};
  return run;
}

std::string workspaceSamplesFile(const Json& run) { return run.at("format") == "csv" ? "samples.csv" : "samples.jsonl"; }

std::string workspaceHeader(const Json& run) {
  if (run.at("format") != "csv") return "";
  const std::string L = run.at("units").at("length").get<std::string>();
  std::string h = "index";
  for (const Json& a : run.at("axes")) h += fmt::format(",{} ({})", a.at("name").get<std::string>(), axisUnit(a));
  h += ",converged,warm,limit_point,stable,residual";
  h += fmt::format(",x ({0}),y ({0}),z ({0}),tx ({0}),ty ({0}),tz ({0}),rx (deg),ry (deg),rz (deg),tilt (deg),twist (deg)", L);
  const std::string sigma = run.at("units").at("sigma").get<std::string>();
  h += ",rank";
  for (std::size_t k = 1; k <= singularCount(run.at("axes").size()); ++k) h += fmt::format(",sigma{} ({})", k, sigma);
  return h + ",condition\n";
}

std::string workspaceRow(const Json& run, const UnitSystem& u, const WorkspaceSample& s) {
  const Json& axes = run.at("axes");
  std::vector<double> act;
  for (std::size_t k = 0; k < axes.size(); ++k) {
    const std::string unit = axisUnit(axes[k]);
    const double v = s.actuation[static_cast<Eigen::Index>(k)];
    act.push_back(unit == "1" ? v : unit == u.label(Dimension::Force) ? u.fromSi(v, Dimension::Force) : u.fromSi(v, Dimension::Pressure));
  }
  const fact::Vec3 x = s.point / u.metresPerLength, t = s.pose.translation() / u.metresPerLength;
  const fact::Vec3 r = fact::rotationLog(s.pose.rotation()) * kDeg;
  std::vector<std::optional<double>> sigma(singularCount(axes.size()));
  for (std::size_t k = 0; k < sigma.size() && static_cast<Eigen::Index>(k) < s.singularValues.size(); ++k) sigma[k] = s.singularValues[static_cast<Eigen::Index>(k)];
  if (run.at("format") == "csv") {
    std::string row = std::to_string(s.index);
    for (double v : act) row += "," + num(v);
    row += fmt::format(",{:d},{:d},{:d},{:d},{}", s.converged, s.warm, s.limitPoint, s.stable, num(s.residual));
    for (double v : {x.x(), x.y(), x.z(), t.x(), t.y(), t.z(), r.x(), r.y(), r.z(), s.tilt * kDeg, s.twist * kDeg}) row += "," + num(v);
    row += "," + (s.converged ? std::to_string(s.rank) : std::string());
    for (const auto& v : sigma) row += "," + (v ? num(*v) : std::string());
    row += "," + (s.condition ? num(*s.condition) : std::string());
    return row + "\n";
  }
  for (double v : act) num(v);
  for (double v : {x.x(), x.y(), x.z(), t.x(), t.y(), t.z(), r.x(), r.y(), r.z(), s.tilt, s.twist, s.residual}) num(v);
  for (const auto& v : sigma)
    if (v) num(*v);
  if (s.condition) num(*s.condition);
  Json j{{"index", s.index},
         {"actuation", act},
         {"converged", s.converged},
         {"warm", s.warm},
         {"limit_point", s.limitPoint},
         {"stable", s.stable},
         {"residual", s.residual},
         {"point", {x.x(), x.y(), x.z()}},
         {"translation", {t.x(), t.y(), t.z()}},
         {"rotation", {r.x(), r.y(), r.z()}},
         {"tilt", s.tilt * kDeg},
         {"twist", s.twist * kDeg}};
  Json sv = Json::array();
  for (const auto& v : sigma)
    if (v) sv.push_back(*v);
  j["singular_values"] = sv;
  j["rank"] = s.converged ? Json(s.rank) : Json();
  j["condition"] = s.condition ? Json(*s.condition) : Json();
  return j.dump() + "\n";
}

// ---------------------------------------------------------------------------------------

WorkspaceSummary::WorkspaceSummary(Json run) : run_(std::move(run)), axes_(run_.at("axes").size()) {
  lo_.assign(rangeNames().size(), std::numeric_limits<double>::infinity());
  hi_.assign(rangeNames().size(), -std::numeric_limits<double>::infinity());
  const std::size_t n = run_.at("samples").get<std::size_t>();
  if (run_.at("grid").get<int>() > 0) {
    alphaStride_ = std::max<std::size_t>(1, (n + kWorkspaceAlphaSamples - 1) / kWorkspaceAlphaSamples);
    drawnStride_ = std::max<std::size_t>(1, (n + kWorkspaceDrawnSamples - 1) / kWorkspaceDrawnSamples);
  } else {
    alphaPrefix_ = kWorkspaceAlphaSamples;
    drawnPrefix_ = kWorkspaceDrawnSamples;
  }
}

namespace {

struct RowValues {
  std::size_t index = 0;
  std::vector<double> actuation;
  bool converged = false, warm = false, limitPoint = false, stable = false;
  std::vector<double> ranges;  // x y z tx ty tz rx ry rz tilt twist
  std::optional<double> condition;
  int rank = 0;
};

double field(const std::string& s) {
  std::size_t used = 0;
  const double v = std::stod(s, &used);
  if (used != s.size() || !std::isfinite(v)) throw std::invalid_argument("not a number: " + s);
  return v;
}

RowValues parse(const Json& run, const std::string& row, std::size_t axes) {
  RowValues v;
  const std::size_t sigmas = singularCount(axes);
  if (run.at("format") == "csv") {
    std::vector<std::string> f;
    std::size_t start = 0;
    std::string line = row;
    if (!line.empty() && line.back() == '\n') line.pop_back();
    for (;;) {
      const std::size_t c = line.find(',', start);
      f.push_back(line.substr(start, c == std::string::npos ? std::string::npos : c - start));
      if (c == std::string::npos) break;
      start = c + 1;
    }
    const std::size_t want = 1 + axes + 5 + 11 + 1 + sigmas + 1;
    if (f.size() != want) throw std::invalid_argument(fmt::format("a row of {} fields, where the run has {}", f.size(), want));
    std::size_t k = 0;
    v.index = static_cast<std::size_t>(std::stoull(f[k++]));
    for (std::size_t a = 0; a < axes; ++a) v.actuation.push_back(field(f[k++]));
    v.converged = f[k++] == "1";
    v.warm = f[k++] == "1";
    v.limitPoint = f[k++] == "1";
    v.stable = f[k++] == "1";
    ++k;  // residual
    for (std::size_t r = 0; r < 11; ++r) v.ranges.push_back(field(f[k++]));
    if (!f[k].empty()) v.rank = std::stoi(f[k]);
    ++k;
    for (std::size_t s = 0; s < sigmas; ++s) k++;
    if (!f[k].empty()) v.condition = field(f[k]);
    return v;
  }
  const Json j = Json::parse(row);
  v.index = j.at("index").get<std::size_t>();
  v.actuation = j.at("actuation").get<std::vector<double>>();
  v.converged = j.at("converged").get<bool>();
  v.warm = j.at("warm").get<bool>();
  v.limitPoint = j.at("limit_point").get<bool>();
  v.stable = j.at("stable").get<bool>();
  for (const char* key : {"point", "translation", "rotation"})
    for (const Json& x : j.at(key)) v.ranges.push_back(x.get<double>());
  v.ranges.push_back(j.at("tilt").get<double>());
  v.ranges.push_back(j.at("twist").get<double>());
  if (!j.at("rank").is_null()) v.rank = j.at("rank").get<int>();
  if (!j.at("condition").is_null()) v.condition = j.at("condition").get<double>();
  return v;
}

Json rowPlace(const RowValues& v) {
  return {{"index", v.index}, {"actuation", v.actuation}, {"point", {v.ranges[0], v.ranges[1], v.ranges[2]}}};
}

}  // namespace

void WorkspaceSummary::add(const std::string& row) {
  const RowValues v = parse(run_, row, axes_);
  ++rows_;
  warm_ += v.warm;
  limitPoints_ += v.limitPoint;
  if (!v.converged) return;
  ++converged_;
  unstable_ += !v.stable;
  for (std::size_t k = 0; k < v.ranges.size(); ++k) {
    lo_[k] = std::min(lo_[k], v.ranges[k]);
    hi_[k] = std::max(hi_[k], v.ranges[k]);
  }
  const fact::Vec3 p(v.ranges[0], v.ranges[1], v.ranges[2]);
  points_.push_back(p);
  if ((alphaPrefix_ > 0 && v.index < alphaPrefix_) || (alphaPrefix_ == 0 && v.index % alphaStride_ == 0)) alphaPoints_.push_back(p);
  if ((drawnPrefix_ > 0 && v.index < drawnPrefix_) || (drawnPrefix_ == 0 && v.index % drawnStride_ == 0)) drawn_.emplace_back(p, v.condition.value_or(0.0));
  // The extreme poses (ties: the first in row order).
  if (p.z() < lowestZ_) lowestZ_ = p.z(), lowest_ = rowPlace(v);
  if (p.z() > highestZ_) highestZ_ = p.z(), highest_ = rowPlace(v);
  if (v.ranges[9] > mostTilt_) mostTilt_ = v.ranges[9], mostTilted_ = rowPlace(v);
  // The worst conditioned place among those of the robot's full rank; a place of lower
  // rank is a singularity (the actuators lose a direction there), reported apart.
  if (v.rank > maxRank_) {
    maxRank_ = v.rank;
    worst_ = 0.0;
    lowerRank_ = 0;
    lowerRankRow_ = Json();
  }
  if (v.rank < maxRank_) {
    if (lowerRank_++ == 0) lowerRankRow_ = rowPlace(v);
  } else if (v.condition && *v.condition > worst_) {
    worst_ = *v.condition;
    worstRow_ = rowPlace(v);
  }
  if (points_.size() >= 65536) compact();
}

void WorkspaceSummary::compact() {
  // Only the hull's vertices can be vertices of the hull of more points.
  const std::vector<fact::Vec3> kept = geometry::hullVertices(points_);
  if (kept.size() < points_.size()) points_ = kept;
}

Json WorkspaceSummary::finish(std::optional<double> alpha) const {
  const std::string L = run_.at("units").at("length").get<std::string>();
  Json ranges = Json::object();
  for (std::size_t k = 0; k < rangeNames().size(); ++k)
    ranges[rangeNames()[k]] = converged_ > 0 ? Json::array({lo_[k], hi_[k]}) : Json();
  hull_ = geometry::convexHull(points_);
  alpha_ = geometry::alphaShape(alphaPoints_, alpha);
  Json s{{"samples", rows_},
         {"converged", converged_},
         {"converged_fraction", rows_ > 0 ? static_cast<double>(converged_) / static_cast<double>(rows_) : 0.0},
         {"warm_started", warm_},
         {"limit_points", limitPoints_},
         {"unstable", unstable_},
         {"ranges", ranges},
         {"units", {{"length", L}, {"angles", "deg"}, {"volume", L + "^3"}, {"sigma", run_.at("units").at("sigma")}}},
         {"convex_hull", {{"volume", hull_.volume}, {"vertices", hull_.vertices}, {"dimension", hull_.dimension}}},
         {"alpha_shape",
          {{"alpha", alpha_.alpha},
           {"alpha_unit", L + "^2"},
           {"alpha_radius", std::sqrt(alpha_.alpha)},
           {"chosen", alpha_.optimal ? "the smallest alpha for which the shape is one solid holding every sample" : "given (--alpha)"},
           {"volume", alpha_.volume},
           {"components", alpha_.components},
           {"samples", alphaPoints_.size()},
           {"dimension", alpha_.dimension}}}};
  s["rank"] = maxRank_;
  s["worst_condition"] = worst_ > 0 ? Json{{"condition", worst_}, {"at", worstRow_}} : Json();
  s["lower_rank"] = {{"samples", lowerRank_}, {"first", lowerRankRow_}};
  s["extremes"] = converged_ > 0 ? Json{{"lowest", lowest_}, {"highest", highest_}, {"most_tilted", mostTilted_}} : Json();
  s["run"] = run_;
  return s;
}

void addWorkspaceDrawing(geometry::DrawOptions& o, const Scene& scene, const Workspace& w, const WorkspaceSummary& summary, const Json& result) {
  const UnitSystem& u = scene.units;
  const double m = u.metresPerLength;
  geometry::WorkspaceDrawing d;
  d.hull = summary.hull().surface;
  for (auto& p : d.hull.positions) p *= static_cast<float>(m);
  // Five shades of the condition number, log-spaced from the best drawn to the worst.
  double lo = INFINITY, hi = 0.0;
  for (const auto& [p, c] : summary.drawn())
    if (c > 0) lo = std::min(lo, c), hi = std::max(hi, c);
  const int shades = hi > lo ? 5 : 1;
  for (int k = 0; k < shades && hi > 0; ++k) {
    const double a0 = lo * std::pow(hi / lo, double(k) / shades), a1 = lo * std::pow(hi / lo, double(k + 1) / shades);
    d.shades.emplace_back(shades == 1 ? fmt::format("samples, condition {:.3g}", lo) : fmt::format("condition {:.3g} to {:.3g}", a0, a1),
                          geometry::shadeColour(k, shades));
  }
  d.unshadedName = "samples (not steered)";
  for (const auto& [p, c] : summary.drawn()) {
    d.samples.push_back(p * m);
    int k = -1;
    if (c > 0) k = shades == 1 ? 0 : std::clamp(static_cast<int>(std::floor(shades * std::log(c / lo) / std::log(hi / lo))), 0, shades - 1);
    d.shade.push_back(k);
  }
  o.workspace = d;
  // The extremes as ghosts: each solved again, alone, for its legs.
  if (!result.at("extremes").is_null())
    for (const auto& [key, name] : {std::pair{"highest", "highest pose"}, std::pair{"most_tilted", "most tilted pose"}}) {
      const Json& place = result.at("extremes").at(key);
      Eigen::VectorXd values(static_cast<Eigen::Index>(w.options().axes.size()));
      for (std::size_t k = 0; k < w.options().axes.size(); ++k) {
        const Dimension dim = w.options().axes[k].dimension();
        const double v = place.at("actuation").at(k).get<double>();
        values[static_cast<Eigen::Index>(k)] = dim == Dimension::Number ? v : u.toSi(v, dim);
      }
      const Workspace::Pose pose = w.poseAt(values);
      if (!pose.converged) continue;
      geometry::ShownMotion g{name, fact::log(pose.stage), false, true, {}};
      g.axis = false;
      for (const fact::LegEquilibrium& leg : pose.legs) g.legShapes.push_back(leg.nodes);
      o.motions.push_back(g);
    }
  o.exaggeration = 1.0;
}

void drawWorkspaceView(geometry::DrawOptions& o, const Scene& scene, const fact::Analysis& a, const ViewSpec& view) {
  const ViewSpec::Workspace& spec = *view.workspace;
  WorkspaceOptions wo;
  try {
    wo.axes = workspaceAxes(scene, spec.actuate);
  } catch (const UnitError& e) {
    throw SceneError(spec.where, "views." + view.name + ".workspace.actuate", e.what());
  }
  wo.samples = spec.grid > 0 ? 0 : spec.samples;
  wo.grid = spec.grid;
  wo.point = spec.point.value_or(scene.mechanism.referencePoint);
  const ModelOptions model = scene.model.with(view.model);
  std::optional<Workspace> w;
  try {
    w.emplace(scene, a, model, wo);
  } catch (const UnitError& e) {
    throw SceneError(spec.where, "views." + view.name + ".workspace", e.what());
  }
  const WorkspaceSummary summary = summariseWorkspace(scene, *w, workspaceRun(scene, *w, model, "csv"));
  addWorkspaceDrawing(o, scene, *w, summary, summary.finish(std::nullopt));
}

// In waves of two blocks per thread, so that memory holds a wave's rows, not the run's.
void solveWorkspaceBlocks(const Workspace& w, std::size_t first, std::size_t last, int threads, bool quiet,
                 const std::function<void(const std::vector<WorkspaceSample>&)>& emit) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t n = static_cast<std::size_t>(threads > 0 ? threads : static_cast<int>(cores));
  std::vector<std::unique_ptr<Workspace::Solver>> solvers;
  for (std::size_t t = 0; t < std::min(n, std::max<std::size_t>(1, last - first)); ++t) solvers.push_back(w.solver());
  const std::size_t wave = 2 * solvers.size();
  std::size_t done = 0;
  const std::size_t total = std::min(w.size(), last * kWorkspaceBlock) - first * kWorkspaceBlock;
  for (std::size_t b0 = first; b0 < last; b0 += wave) {
    const std::size_t b1 = std::min(last, b0 + wave);
    std::vector<std::vector<WorkspaceSample>> results(b1 - b0);
    std::atomic<std::size_t> next{b0};
    std::vector<std::exception_ptr> errors(solvers.size());
    std::vector<std::thread> pool;
    for (std::size_t t = 0; t < solvers.size(); ++t)
      pool.emplace_back([&, t] {
        try {
          for (std::size_t b = next++; b < b1; b = next++) results[b - b0] = w.block(*solvers[t], b);
        } catch (...) {
          errors[t] = std::current_exception();
        }
      });
    for (std::thread& t : pool) t.join();
    for (const std::exception_ptr& e : errors)
      if (e) std::rethrow_exception(e);
    for (const auto& r : results) {
      emit(r);
      done += r.size();
    }
    if (!quiet) std::cerr << fmt::format("\rfactstudio: workspace: {} of {} samples", done, total) << std::flush;
  }
  if (!quiet) std::cerr << "\n";
}

WorkspaceSummary summariseWorkspace(const Scene& scene, const Workspace& w, const Json& run) {
  WorkspaceSummary summary(run);
  const auto solver = w.solver();
  for (std::size_t b = 0; b < w.blocks(); ++b)
    for (const WorkspaceSample& s : w.block(*solver, b)) summary.add(workspaceRow(run, scene.units, s));
  return summary;
}

void showWorkspace(geometry::Figure& fig) {
  // The stage at rest would hide the workspace it moves through: drawn as a sheet.
  for (geometry::Part& p : fig.parts)
    if (p.name == "stage") p.look.opacity = 0.3f;
}

void writeWorkspaceFigure(const Scene& scene, const fact::Analysis& a, const Workspace& w, const WorkspaceSummary& summary, const Json& result,
                          const render::RenderSettings& settings, const std::string& png, const std::string& glb) {
  ViewSpec view;
  view.name = "workspace";
  view.mechanism = true;
  geometry::DrawOptions o = drawOptionsFor(scene, a, view);
  addWorkspaceDrawing(o, scene, w, summary, result);
  geometry::Figure fig = geometry::drawFigure(scene.mechanism, a, o, extentFor(scene, view));
  showWorkspace(fig);
  if (!glb.empty()) render::writeGltf(fig, scene.name + ": workspace", nullptr, glb);
  if (!png.empty()) render::writePng(renderFigure(scene, view, fig, settings, false), png);
}

std::string workspaceSummaryText(const Json& s) {
  const Json& run = s.at("run");
  const std::string L = s.at("units").at("length").get<std::string>();
  std::string t = fmt::format("Workspace of {} samples ({}, {} model)\n", s.at("samples").get<std::size_t>(), run.at("sampling").get<std::string>(),
                              run.at("model").get<std::string>());
  t += "  actuation:";
  for (const Json& a : run.at("axes"))
    t += fmt::format(" {} {:.6g}:{:.6g} {};", a.at("name").get<std::string>(), a.at("from").get<double>(), a.at("to").get<double>(), axisUnit(a));
  t.back() = '\n';
  const Json& p = run.at("point");
  t += fmt::format("  point (at rest): ({:.6g}, {:.6g}, {:.6g}) {}\n", p[0].get<double>(), p[1].get<double>(), p[2].get<double>(), L);
  t += fmt::format("  converged: {} of {} ({:.4g} %), {} warm-started; limit points: {}; unstable: {}\n", s.at("converged").get<std::size_t>(),
                   s.at("samples").get<std::size_t>(), 100.0 * s.at("converged_fraction").get<double>(), s.at("warm_started").get<std::size_t>(),
                   s.at("limit_points").get<std::size_t>(), s.at("unstable").get<std::size_t>());
  const Json& r = s.at("ranges");
  if (!r.at("x").is_null()) {
    for (const char* k : {"x", "y", "z"}) t += fmt::format("  {}: {:.6g} to {:.6g} {}\n", k, r.at(k)[0].get<double>(), r.at(k)[1].get<double>(), L);
    for (const char* k : {"tilt", "twist"}) t += fmt::format("  {}: {:.6g} to {:.6g} deg\n", k, r.at(k)[0].get<double>(), r.at(k)[1].get<double>());
  }
  const Json& h = s.at("convex_hull");
  t += fmt::format("  convex hull: {:.6g} {}^3, {} vertices\n", h.at("volume").get<double>(), L, h.at("vertices").get<std::size_t>());
  const Json& a = s.at("alpha_shape");
  t += fmt::format("  alpha shape: {:.6g} {}^3 at alpha {:.6g} {}^2 (radius {:.6g} {}), {} component(s), from {} samples\n", a.at("volume").get<double>(), L,
                   a.at("alpha").get<double>(), L, a.at("alpha_radius").get<double>(), L, a.at("components").get<std::size_t>(), a.at("samples").get<std::size_t>());
  if (!s.at("worst_condition").is_null()) {
    const Json& w = s.at("worst_condition");
    t += fmt::format("  worst conditioned (sigma_1 / sigma_rank): {:.6g} at sample {}\n", w.at("condition").get<double>(), w.at("at").at("index").get<std::size_t>());
  }
  t += fmt::format("  steered directions (the actuation Jacobian's rank): {}\n", s.at("rank").get<int>());
  if (s.at("lower_rank").at("samples").get<std::size_t>() > 0)
    t += fmt::format("  {} samples where the rank drops (a singularity: a direction the actuators lose), the first at sample {}\n",
                     s.at("lower_rank").at("samples").get<std::size_t>(), s.at("lower_rank").at("first").at("index").get<std::size_t>());
  return t;
}

}  // namespace app
