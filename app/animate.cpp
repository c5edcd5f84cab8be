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

std::string sweepPlotSvg(const Scene& scene, const PressureSweep& sweep) {
  const UnitSystem& u = scene.units;
  const fact::Vec3 ref = scene.mechanism.referencePoint;
  struct Series {
    std::vector<std::pair<double, double>> predicted, large, measured;
    std::string label;
  };
  Series rot{{}, {}, {}, "stage rotation dtheta (rad)"}, disp{{}, {}, {}, "displacement of " + fmt::format("({:.3g}, {:.3g}, {:.3g})", ref.x() / u.metresPerLength, ref.y() / u.metresPerLength, ref.z() / u.metresPerLength) + " (" + u.length + ")"};
  for (const AnimationFrame& f : sweep.frames) {
    const double p = u.fromSi(f.pressure, Dimension::Pressure);
    rot.predicted.emplace_back(p, f.twist.angular().norm());
    disp.predicted.emplace_back(p, f.twist.displacementAt(ref).norm() / u.metresPerLength);
    if (!f.large) continue;
    // Read as the measurements are: the paper's three-point script on the same points.
    rot.large.emplace_back(p, f.large->threePoint.angular().norm());
    disp.large.emplace_back(p, f.large->threePoint.displacementAt(ref).norm() / u.metresPerLength);
  }
  for (const MeasuredMotion& m : scene.measured) {
    if (!m.pressure) continue;
    const fact::Twist t = fact::displacementTwist(m.before, m.after);
    const double p = u.fromSi(*m.pressure, Dimension::Pressure);
    rot.measured.emplace_back(p, t.angular().norm());
    disp.measured.emplace_back(p, t.displacementAt(ref).norm() / u.metresPerLength);
  }
  const int W = 720, H = 300, pad = 56;
  std::string svg = fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"12\">\n", W, 2 * H);
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  int panel = 0;
  for (const Series* s : {&rot, &disp}) {
    const int top = panel++ * H;
    double xmax = 0, ymax = 0;
    for (const auto* pts : {&s->predicted, &s->large, &s->measured})
      for (const auto& [x, y] : *pts) xmax = std::max(xmax, x), ymax = std::max(ymax, y);
    xmax = xmax > 0 ? xmax : 1;
    ymax = ymax > 0 ? ymax * 1.1 : 1;
    const auto X = [&](double x) { return pad + (W - 2 * pad) * x / xmax; };
    const auto Y = [&](double y) { return top + H - pad + -(H - 2 * pad) * y / ymax; };
    svg += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"black\"/>\n", pad, top + H - pad, W - pad, top + H - pad);
    svg += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"black\"/>\n", pad, top + pad, pad, top + H - pad);
    for (int t = 0; t <= 4; ++t) {
      svg += fmt::format("<text x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\">{:.3g}</text>\n", X(xmax * t / 4), top + H - pad + 16, xmax * t / 4);
      svg += fmt::format("<text x=\"{}\" y=\"{:.1f}\" text-anchor=\"end\">{:.3g}</text>\n", pad - 6, Y(ymax * t / 4) + 4, ymax * t / 4);
    }
    svg += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">pressure ({})</text>\n", W / 2, top + H - 14, u.label(Dimension::Pressure));
    svg += fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", pad, top + pad - 14, s->label);
    std::string path;
    for (const auto& [x, y] : s->predicted) path += fmt::format("{}{:.1f},{:.1f}", path.empty() ? "M" : " L", X(x), Y(y));
    svg += "<path d=\"" + path + "\" fill=\"none\" stroke=\"#c0100c\" stroke-width=\"2\"/>\n";
    std::string largePath;
    for (const auto& [x, y] : s->large) largePath += fmt::format("{}{:.1f},{:.1f}", largePath.empty() ? "M" : " L", X(x), Y(y));
    if (!largePath.empty()) {
      svg += "<path d=\"" + largePath + "\" fill=\"none\" stroke=\"#1f4fbf\" stroke-width=\"2\" stroke-dasharray=\"7 4\"/>\n";
      svg += fmt::format("<text x=\"{}\" y=\"{}\" fill=\"#1f4fbf\">large deflection</text>\n", W - pad - 260, top + pad + 2);
    }
    for (const auto& [x, y] : s->measured)
      svg += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"5\" fill=\"#2e8b3e\"/>\n", X(x), Y(y));
    svg += fmt::format("<text x=\"{}\" y=\"{}\" fill=\"#c0100c\">linear FACT (small motion)</text>\n", W - pad - 260, top + pad - 14);
    if (!s->measured.empty()) svg += fmt::format("<text x=\"{}\" y=\"{}\" fill=\"#2e8b3e\">measured</text>\n", W - pad - 80, top + pad - 14);
  }
  return svg + "</svg>\n";
}

}  // namespace app
