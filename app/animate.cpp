#include "app/animate.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "app/motions.h"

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
        f.twist += cols[c]->twist * (cal.force(f.chamberPressures[c]) / 3.0);  // Eq. (10), a third of the force per chamber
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

// One panel of the sweep plot: curves against pressure, and measured points.
struct PlotCurve {
  std::vector<std::pair<double, double>> points;
  std::string colour, label;
  bool dashed = false, dots = false;  ///< dots: measured points, no line
};

std::string plotPanel(const std::vector<PlotCurve>& curves, const std::string& title, const std::string& xLabel, int top, int W, int H) {
  const int pad = 56, right = 110;  // room on the right for the curves' end labels
  double xmax = 0, ymin = 0, ymax = 0;
  for (const PlotCurve& c : curves)
    for (const auto& [x, y] : c.points) xmax = std::max(xmax, x), ymin = std::min(ymin, y), ymax = std::max(ymax, y);
  xmax = xmax > 0 ? xmax : 1;
  const double span = ymax - ymin > 0 ? ymax - ymin : 1;
  ymax += 0.08 * span * (ymax > 0);
  ymin -= 0.08 * span * (ymin < 0);
  if (!(ymax > ymin)) ymax = ymin + 1;
  const auto X = [&](double x) { return pad + (W - pad - right) * x / xmax; };
  const auto Y = [&](double y) { return top + H - pad - (H - 2 * pad) * (y - ymin) / (ymax - ymin); };
  std::string svg;
  svg += fmt::format("<line x1=\"{}\" y1=\"{:.1f}\" x2=\"{}\" y2=\"{:.1f}\" stroke=\"black\"/>\n", pad, Y(0), W - right, Y(0));
  svg += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"black\"/>\n", pad, top + pad, pad, top + H - pad);
  // Ticks at round numbers: 1, 2 or 5 times a power of ten, about four to an axis.
  const auto niceStep = [](double range) {
    const double raw = range / 4, mag = std::pow(10.0, std::floor(std::log10(raw))), r = raw / mag;
    return (r < 1.5 ? 1.0 : r < 3.5 ? 2.0 : r < 7.5 ? 5.0 : 10.0) * mag;
  };
  const double xs = niceStep(xmax), ys = niceStep(ymax - ymin);
  for (double x = 0; x <= xmax * (1 + 1e-9); x += xs) {
    svg += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\" stroke=\"black\"/>\n", X(x), top + H - pad, top + H - pad + 4);
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\">{:g}</text>\n", X(x), top + H - pad + 18, x);
  }
  for (double y = std::ceil(ymin / ys - 1e-9) * ys; y <= ymax * (1 + 1e-9) + 1e-12 * ys; y += ys) {
    const double shown = std::abs(y) < 1e-9 * ys ? 0.0 : y;
    svg += fmt::format("<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2}\" y2=\"{1:.1f}\" stroke=\"#dddddd\"/>\n", pad, Y(y), W - right);
    svg += fmt::format("<text x=\"{}\" y=\"{:.1f}\" text-anchor=\"end\">{:g}</text>\n", pad - 6, Y(y) + 4, shown);
  }
  svg += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", (W - right + pad) / 2, top + H - 14, xLabel);
  svg += fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", pad, top + pad - 14, title);
  for (const PlotCurve& c : curves) {
    if (c.points.empty()) continue;
    if (c.dots) {
      for (const auto& [x, y] : c.points) svg += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"5\" fill=\"{}\"/>\n", X(x), Y(y), c.colour);
      continue;
    }
    std::string path;
    for (const auto& [x, y] : c.points) path += fmt::format("{}{:.1f},{:.1f}", path.empty() ? "M" : " L", X(x), Y(y));
    svg += "<path d=\"" + path + "\" fill=\"none\" stroke=\"" + c.colour + "\" stroke-width=\"2\"" + (c.dashed ? " stroke-dasharray=\"7 4\"" : "") + "/>\n";
    if (!c.label.empty())
      svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" fill=\"{}\">{}</text>\n", X(c.points.back().first) + 6, Y(c.points.back().second) + 4, c.colour, c.label);
  }
  return svg;
}

}  // namespace

std::string sweepPlotSvg(const Scene& scene, const PressureSweep& sweep) {
  const UnitSystem& u = scene.units;
  const fact::Vec3 ref = scene.mechanism.referencePoint;
  const double L = u.metresPerLength;
  const char* kLinear = "#c0100c";
  const char* kLarge = "#1f4fbf";
  const char* kMeasured = "#2e8b3e";
  // Rotation, and the reference point's translation along X' and Z' (Table 2's rows): the
  // components show where the two models part, which a length would hide.
  PlotCurve rotLinear{{}, kLinear, "", false, false}, rotLarge{{}, kLarge, "", true, false}, rotMeasured{{}, kMeasured, "", false, true};
  std::array<PlotCurve, 2> trLinear{PlotCurve{{}, kLinear, "X' linear", false, false}, PlotCurve{{}, kLinear, "Z' linear", false, false}};
  std::array<PlotCurve, 2> trLarge{PlotCurve{{}, kLarge, "X' large", true, false}, PlotCurve{{}, kLarge, "Z' large", true, false}};
  PlotCurve trMeasured{{}, kMeasured, "", false, true};
  const int axes[2] = {0, 2};
  for (const AnimationFrame& f : sweep.frames) {
    const double p = u.fromSi(f.pressure, Dimension::Pressure);
    rotLinear.points.emplace_back(p, f.twist.angular().norm());
    for (int k = 0; k < 2; ++k) trLinear[static_cast<std::size_t>(k)].points.emplace_back(p, f.twist.displacementAt(ref)[axes[k]] / L);
    if (!f.large) continue;
    // Read as the measurements are: the paper's three-point script on the same points.
    rotLarge.points.emplace_back(p, f.large->threePoint.angular().norm());
    for (int k = 0; k < 2; ++k) trLarge[static_cast<std::size_t>(k)].points.emplace_back(p, f.large->threePoint.displacementAt(ref)[axes[k]] / L);
  }
  for (const MeasuredMotion& m : scene.measured) {
    if (!m.pressure) continue;
    const fact::Twist t = fact::displacementTwist(m.before, m.after);
    const double p = u.fromSi(*m.pressure, Dimension::Pressure);
    rotMeasured.points.emplace_back(p, t.angular().norm());
    for (int k = 0; k < 2; ++k) trMeasured.points.emplace_back(p, t.displacementAt(ref)[axes[k]] / L);
  }
  const bool large = !rotLarge.points.empty();
  const int W = 760, H = 300;
  std::string svg = fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"12\">\n", W, 2 * H + 24);
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  const std::string xLabel = "pressure (" + u.label(Dimension::Pressure) + ")";
  svg += plotPanel({rotLinear, rotLarge, rotMeasured}, "stage rotation dtheta (rad)", xLabel, 0, W, H);
  svg += plotPanel({trLinear[0], trLinear[1], trLarge[0], trLarge[1], trMeasured},
                   fmt::format("translation of ({:.3g}, {:.3g}, {:.3g}) along X' and Z' ({})", ref.x() / L, ref.y() / L, ref.z() / L, u.length), xLabel, H, W, H);
  // The key.
  std::string key = fmt::format("<text x=\"56\" y=\"{}\" fill=\"{}\">&#8212; linear FACT (small motion)</text>", 2 * H + 12, kLinear);
  if (large) key += fmt::format("<text x=\"290\" y=\"{}\" fill=\"{}\">- - large deflection (rods)</text>", 2 * H + 12, kLarge);
  if (!rotMeasured.points.empty()) key += fmt::format("<text x=\"500\" y=\"{}\" fill=\"{}\">&#9679; measured</text>", 2 * H + 12, kMeasured);
  return svg + key + "\n</svg>\n";
}

}  // namespace app
