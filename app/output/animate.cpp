#include "app/output/animate.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "app/model/motions.h"

namespace app {

std::pair<double, double> parseSweep(const std::string& text, const UnitSystem& units) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) throw UnitError("--sweep: expected FROM:TO, e.g. 0:10psi, got \"" + text + "\"");
  std::string a = text.substr(0, colon), b = text.substr(colon + 1);
  // A unit on one side only applies to both ("0:10psi").
  const auto unitOf = [](const std::string& s) {
    const auto k = s.find_first_not_of("0123456789.+-eE ");
    return k == std::string::npos ? std::string() : s.substr(k);
  };
  if (unitOf(a).empty() && !unitOf(b).empty()) a += " " + unitOf(b);
  if (unitOf(b).empty() && !unitOf(a).empty()) b += " " + unitOf(a);
  const double p0 = parseQuantity(a, Dimension::Pressure, units), p1 = parseQuantity(b, Dimension::Pressure, units);
  if (p0 < 0 || p1 < 0) throw UnitError("--sweep: pressures cannot be negative: chambers can only push");
  if (!(p1 > p0)) throw UnitError("--sweep: the end pressure must exceed the start");
  return {p0, p1};
}

PressureSweep sweepPressures(const Scene& scene, const fact::Analysis& a, const std::string& target, double p0, double p1, int frames) {
  if (frames < 1 || frames > 100000) throw UnitError("--frames must be between 1 and 100000, got " + std::to_string(frames));
  PressureSweep sweep;
  sweep.name = target;
  std::array<double, 3> pattern{1, 1, 1};
  bool found = false;
  for (const ActuationSpec& s : scene.actuation)
    if (s.name == target && s.mode == ActuationSpec::Mode::Pressures) {
      sweep.constraint = s.constraint;
      const double top = *std::max_element(s.pressures.begin(), s.pressures.end());
      if (!(top > 0)) throw SceneError(s.where, "actuation", "'" + target + "' has no pressurised chamber to sweep");
      for (int k = 0; k < 3; ++k) pattern[k] = s.pressures[k] / top;
      found = true;
    }
  for (std::size_t i = 0; i < scene.mechanism.constraints.size() && !found; ++i)
    if (scene.mechanism.constraints[i].name == target) {
      sweep.constraint = i;
      found = true;
    }
  if (!found) throw SceneError({scene.path, 0, 0}, "actuation", "no actuation entry with pressures, and no TCA, named '" + target + "'");
  const TcaSpec& tca = scene.tcas[sweep.constraint];
  if (!tca.hasChambers || tca.calibration.empty())
    throw SceneError(scene.constraintLocations[sweep.constraint], "constraints", "'" + scene.mechanism.constraints[sweep.constraint].name +
                                                                                      "' needs chambers: and a calibration: to be driven by pressure");
  const fact::PressureCalibration cal = resolveCalibration(scene, a, tca.calibration);
  std::vector<const fact::LoadTwist*> cols;
  for (const auto& lt : a.afs.loads)
    if (lt.constraint == sweep.constraint) cols.push_back(&lt);
  if (cols.size() != 3) throw SceneError(scene.constraintLocations[sweep.constraint], "constraints", "the TCA's chamber loads have no defined motion");
  sweep.maxPressure = p1;
  std::optional<LargeDeflectionModel> large;
  if (scene.model.model == MotionModel::Large) large.emplace(scene, a, scene.model);
  for (int k = 0; k < frames; ++k) {
    AnimationFrame f;
    // The last frame is exactly the top of the sweep: p0 + (p1 - p0) * k / (frames - 1) can
    // round one ulp past it, outside a calibration that ends there.
    f.pressure = frames == 1 || k == frames - 1 ? p1 : p0 + (p1 - p0) * k / (frames - 1);
    for (std::size_t c = 0; c < 3; ++c) {
      f.chamberPressures[c] = pattern[c] * f.pressure;
      try {
        // Eq. (10), a third of the force per chamber; at an operating point, the change from it.
        const std::optional<double> operating = scene.tcas[sweep.constraint].operatingPressure;
        f.twist += cols[c]->twist * scene.tcas[sweep.constraint].chamberForce(c, cal.force(f.chamberPressures[c]) - (operating ? cal.force(*operating) : 0.0));
      } catch (const fact::CalibrationError& e) {
        throw UnitError("--sweep: " + std::string(e.what()));
      }
    }
    if (large) {
      std::vector<LargeDeflectionModel::Term> terms;
      try {
        terms = large->chamberTerms(sweep.constraint, f.chamberPressures);
      } catch (const fact::CalibrationError& e) {
        throw UnitError("--sweep: " + std::string(e.what()));
      }
      f.large = large->solve(terms, true);  // warm: from the frame before
      if (!f.large->converged) {
        sweep.stopped = fmt::format("the large-deflection sweep stopped at {:.4g} {}: {}", scene.units.fromSi(f.pressure, Dimension::Pressure),
                                    scene.units.label(Dimension::Pressure), f.large->message);
        break;
      }
    }
    sweep.frames.push_back(f);
  }
  if (sweep.frames.empty()) throw UnitError("--sweep: " + sweep.stopped);
  return sweep;
}

namespace {

// The sweep's curves: the stage's rotation, and the reference point's translation along X'
// and Z' (Table 2's rows); the components show where the two models part, which a length
// would hide. Linear FACT, the large-deflection model (read like the measurements, by the
// paper's three-point script on the same points), and the measured motions.
struct SweepData {
  struct Row {
    std::string source;  // linear, large, measured
    double pressure, rotation, x, z;  // the scene's units
  };
  std::vector<Row> rows;
};

SweepData sweepData(const Scene& scene, const PressureSweep& sweep) {
  const UnitSystem& u = scene.units;
  const fact::Vec3 ref = scene.mechanism.referencePoint;
  const double L = u.metresPerLength;
  SweepData d;
  const auto add = [&](const std::string& source, double pressure, const fact::Twist& t) {
    const fact::Vec3 at = t.displacementAt(ref);
    d.rows.push_back({source, u.fromSi(pressure, Dimension::Pressure), t.angular().norm(), at.x() / L, at.z() / L});
  };
  for (const AnimationFrame& f : sweep.frames) add("linear", f.pressure, f.twist);
  for (const AnimationFrame& f : sweep.frames)
    if (f.large) add("large", f.pressure, f.large->threePoint);
  for (const MeasuredMotion& m : scene.measured)
    if (m.pressure) add("measured", *m.pressure, fact::displacementTwist(m.before, m.after));
  return d;
}

constexpr const char* kLinearColour = "#c0100c";
constexpr const char* kLargeColour = "#1f4fbf";
constexpr const char* kMeasuredColour = "#2e8b3e";

}  // namespace

render::Plot sweepPlot(const Scene& scene, const PressureSweep& sweep) {
  const UnitSystem& u = scene.units;
  const SweepData d = sweepData(scene, sweep);
  const fact::Vec3 ref = scene.mechanism.referencePoint;
  const double L = u.metresPerLength;
  const auto series = [&](const std::string& source, const std::string& label, double SweepData::Row::*value) {
    render::PlotSeries s;
    s.label = label;
    s.colour = source == "linear" ? kLinearColour : source == "large" ? kLargeColour : kMeasuredColour;
    s.dashed = source == "large";
    s.dots = source == "measured";
    for (const SweepData::Row& r : d.rows)
      if (r.source == source) s.points.emplace_back(r.pressure, r.*value);
    return s;
  };
  const bool large = std::any_of(d.rows.begin(), d.rows.end(), [](const SweepData::Row& r) { return r.source == "large"; });
  const bool measured = std::any_of(d.rows.begin(), d.rows.end(), [](const SweepData::Row& r) { return r.source == "measured"; });
  // Zero to rounding: a billionth of a radian, a billionth of the mechanism's size.
  double size = 0;
  for (const fact::Constraint& c : scene.mechanism.constraints) size = std::max({size, c.groundEnd.norm(), c.stageEnd.norm(), c.length()});
  const std::string xLabel = "pressure (" + u.label(Dimension::Pressure) + ")";
  render::Plot plot;
  render::PlotPanel rotation{"stage rotation d\xCE\xB8 (rad)", xLabel, {}, 1e-9};
  rotation.series = {series("linear", "", &SweepData::Row::rotation)};
  if (large) rotation.series.push_back(series("large", "", &SweepData::Row::rotation));
  if (measured) rotation.series.push_back(series("measured", "", &SweepData::Row::rotation));
  render::PlotPanel translation{fmt::format("translation of ({:.3g}, {:.3g}, {:.3g}) along X' and Z' ({})", ref.x() / L, ref.y() / L, ref.z() / L, u.length), xLabel, {},
                                1e-9 * std::max(size, 1e-9) / L};
  translation.series = {series("linear", "X' linear", &SweepData::Row::x), series("linear", "Z' linear", &SweepData::Row::z)};
  if (large) translation.series.push_back(series("large", "X' large", &SweepData::Row::x)), translation.series.push_back(series("large", "Z' large", &SweepData::Row::z));
  if (measured) translation.series.push_back(series("measured", "", &SweepData::Row::x)), translation.series.push_back(series("measured", "", &SweepData::Row::z));
  plot.panels = {rotation, translation};
  plot.key.emplace_back("\xE2\x80\x94 linear FACT (small motion)", kLinearColour);
  if (large) plot.key.emplace_back("- - large deflection (rods)", kLargeColour);
  if (measured) plot.key.emplace_back("\xE2\x97\x8F measured", kMeasuredColour);
  return plot;
}

std::string sweepCsv(const Scene& scene, const PressureSweep& sweep) {
  const UnitSystem& u = scene.units;
  std::string csv = fmt::format("source,pressure ({}),rotation (rad),X' ({}),Z' ({})\n", u.label(Dimension::Pressure), u.length, u.length);
  for (const SweepData::Row& r : sweepData(scene, sweep).rows) csv += fmt::format("{},{:.12g},{:.12g},{:.12g},{:.12g}\n", r.source, r.pressure, r.rotation, r.x, r.z);
  return csv;
}

FrameState sweepFrame(const Scene& scene, const PressureSweep& sweep, std::size_t k, double exaggeration) {
  FrameState state;
  const AnimationFrame& af = sweep.frames.at(k);
  state.stageMotion = af.twist;
  state.exaggeration = exaggeration;
  if (af.large) {
    // The solved pose and leg shapes as they are: nothing to exaggerate.
    state.stageMotion = af.large->screw;
    state.exaggeration = 1.0;
    for (const fact::LegEquilibrium& leg : af.large->equilibrium.legs) state.legShapes.push_back(leg.nodes);
  }
  state.legHeat.assign(scene.mechanism.constraints.size(), 0.0);
  state.legHeat[sweep.constraint] = sweep.maxPressure > 0 ? af.pressure / sweep.maxPressure : 0.0;
  state.chamberHeat.assign(scene.mechanism.constraints.size(), std::nullopt);
  std::array<double, 3> heat{};
  for (std::size_t c = 0; c < 3; ++c) heat[c] = sweep.maxPressure > 0 ? af.chamberPressures[c] / sweep.maxPressure : 0.0;
  state.chamberHeat[sweep.constraint] = heat;
  return state;
}

}  // namespace app
