// The figures of a tolerance study: a histogram plot per motion and the sampled twist axes
// drawn as a translucent family around the nominal axis, with a gallery page.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cctype>
#include <filesystem>
#include <iostream>

#include "app/output/figures.h"
#include "app/output/gallery.h"
#include "app/studies/tolerance.h"
#include "fact/analysis.h"
#include "render/plot.h"
#include "render/png.h"
#include "render/output_file.h"

namespace app {

namespace {

namespace fs = std::filesystem;

std::string slug(const std::string& name) {
  std::string s;
  for (char c : name) s += std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(static_cast<unsigned char>(c))) : '-';
  std::string out;
  for (char c : s)
    if (!(c == '-' && (out.empty() || out.back() == '-'))) out += c;
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out.empty() ? "motion" : out;
}

// The sampled values of one quantity of motion m, in sample order.
std::vector<double> samplesOf(const std::vector<std::string>& lines, std::size_t m, std::size_t q) {
  std::vector<double> v;
  for (const std::string& line : lines) {
    const Json s = Json::parse(line);
    const Json& outcome = s.at(2);
    if (!outcome.is_array() || !outcome.at(m).is_array() || !outcome.at(m).at(q).is_number()) continue;
    v.push_back(outcome.at(m).at(q).get<double>());
  }
  return v;
}

// A histogram as a stepped outline: 20 bins over the samples' range.
render::PlotSeries histogram(const std::vector<double>& v, const std::string& colour) {
  render::PlotSeries s{"", colour, false, false, {}};
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  const int bins = 20;
  const double width = (*hi - *lo) / bins;
  std::vector<int> count(bins, 0);
  for (double x : v) ++count[std::min(bins - 1, static_cast<int>((x - *lo) / width))];
  s.points.emplace_back(*lo, 0.0);
  for (int b = 0; b < bins; ++b) {
    s.points.emplace_back(*lo + b * width, count[b]);
    s.points.emplace_back(*lo + (b + 1) * width, count[b]);
  }
  s.points.emplace_back(*hi, 0.0);
  return s;
}

}  // namespace

void writeToleranceFigures(const Json& report, const std::vector<std::string>& lines, const Study& study, const std::string& dir, bool quiet) {
  render::makeOutputFolder(dir);
  const Scene& scene = study.nominal();
  const std::string L = report["length_unit"].get<std::string>();
  const render::Font font;
  GallerySection sec;
  sec.id = "tolerance";
  sec.title = "Tolerance study of " + scene.name;
  sec.description = fmt::format("{} samples ({} model, seed {}), {} toleranced numbers.", report["samples"].get<std::size_t>(), report["model"].get<std::string>(),
                                report["seed"].get<std::uint64_t>(), report["parameters"].size());
  const fact::Analysis a = fact::analyze(scene.mechanism);
  const ViewSpec base = viewsOf(scene).front();
  const std::vector<std::string>& names = toleranceQuantities();
  for (std::size_t m = 0; m < report["motions"].size(); ++m) {
    const Json& rm = report["motions"][m];
    const std::string name = rm["name"].get<std::string>(), stem = "tolerance-" + slug(name);
    // Histograms of the axis point and the rotation, the quantities a designer reads first.
    render::Plot plot;
    for (std::size_t q : {std::size_t{0}, std::size_t{1}, std::size_t{2}, std::size_t{7}}) {
      const std::vector<double> v = samplesOf(lines, m, q);
      const Json& stats = rm["quantities"][q];
      // A spread at round-off (the rotation a matched load holds fixed) is not plotted.
      const double nominalSize = stats["nominal"].is_number() ? std::abs(stats["nominal"].get<double>()) : 0.0;
      if (v.size() < 2 || !stats.contains("sd") || !(stats["sd"].get<double>() > 1e-9 * std::max(nominalSize, 1e-9))) continue;
      render::PlotPanel panel;
      panel.xFromZero = false;
      panel.title = fmt::format("{} of '{}': {} samples, sd {:.4g} (first order {:.4g})", names[q], name, v.size(), stats["sd"].get<double>(),
                                stats["predicted_sd"].is_number() ? stats["predicted_sd"].get<double>() : 0.0);
      panel.xLabel = names[q] + (q == 7 ? " (rad)" : " (" + L + ")");
      panel.series.push_back(histogram(v, "#b0201a"));
      if (stats["nominal"].is_number()) {
        const double x = stats["nominal"].get<double>();
        const double top = std::max_element(panel.series[0].points.begin(), panel.series[0].points.end(),
                                             [](const auto& p, const auto& q2) { return p.second < q2.second; })->second;
        panel.series.push_back(render::PlotSeries{"nominal", "#202020", true, false, {{x, 0.0}, {x, top}}});
      }
      plot.panels.push_back(panel);
    }
    if (!plot.panels.empty()) {
      plot.panelHeight = 220;
      render::writeFileAtomically((fs::path(dir) / (stem + "-histograms.svg")).string(), render::plotSvg(plot, font));
      render::writePng(render::plotImage(plot, font), (fs::path(dir) / (stem + "-histograms.png")).string());
      sec.items.push_back({stem + "-histograms.svg", name + " (histograms)",
                           "Sampled axis point c and rotation dtheta; the dashed line is the nominal design. Titles give the Monte Carlo standard deviation "
                           "and the first-order prediction from the sensitivities.",
                           GalleryItem::Kind::Plot,
                           {{"PNG", stem + "-histograms.png"}}});
    }
    // The family of sampled axes around the nominal axis, as Fig. 11(a) draws twist axes.
    const Json& nominal = rm["quantities"];
    if (!nominal[0]["nominal"].is_number()) continue;
    const double Lm = scene.units.metresPerLength;
    ViewSpec view = base;
    view.motions.clear();
    view.name = stem + "-axes";
    const fact::Vec3 c(nominal[0]["nominal"].get<double>() * Lm, nominal[1]["nominal"].get<double>() * Lm, nominal[2]["nominal"].get<double>() * Lm);
    const fact::Vec3 v(nominal[3]["nominal"].get<double>(), nominal[4]["nominal"].get<double>(), nominal[5]["nominal"].get<double>());
    const double p = nominal[6]["nominal"].is_number() ? nominal[6]["nominal"].get<double>() * Lm : 0.0;
    const fact::Vec3 w = v * nominal[7]["nominal"].get<double>();
    view.extraTwists.push_back({"nominal axis of '" + name + "'", fact::Twist(w, c.cross(w) + p * w)});
    const std::vector<double> cx = samplesOf(lines, m, 0), cy = samplesOf(lines, m, 1), cz = samplesOf(lines, m, 2), vx = samplesOf(lines, m, 3),
                              vy = samplesOf(lines, m, 4), vz = samplesOf(lines, m, 5);
    const std::size_t shown = std::min<std::size_t>({cx.size(), vx.size(), 200});
    // Fabrication errors move an axis by a small fraction of the robot: the family's
    // deviations from the nominal axis are drawn enlarged by a round factor that makes
    // their spread read (about 4 % of the robot), and the key says by how much.
    double spread = 0;
    for (std::size_t k = 0; k < shown; ++k) {
      const fact::Vec3 dc = fact::Vec3(cx[k], cy[k], cz[k]) * Lm - c;
      const fact::Vec3 dv = fact::Vec3(vx[k], vy[k], vz[k]) - v;
      spread = std::max({spread, dc.norm(), dv.norm() * a.lengthScale});
    }
    double gain = 1;
    if (spread > 0) {
      const double want = 0.04 * a.lengthScale / spread;
      if (want > 1) {
        const double mag = std::pow(10.0, std::floor(std::log10(want)));
        gain = want / mag >= 5 ? 5 * mag : want / mag >= 2 ? 2 * mag : mag;
      }
    }
    for (std::size_t k = 0; k < shown; ++k) {
      const fact::Vec3 ck = fact::Vec3(cx[k], cy[k], cz[k]) * Lm, vk(vx[k], vy[k], vz[k]);
      view.axisFamily.push_back({c + gain * (ck - c), (v + gain * (vk - v)).normalized()});
    }
    view.axisFamilyName = gain > 1 ? fmt::format("{} sampled axes, their deviations enlarged {:g} times", shown, gain) : fmt::format("{} sampled axes", shown);
    render::RenderSettings rs;
    rs.width = 640;
    rs.height = 480;
    rs.samplesPerPixel = 8;
    const render::Image img = renderFigure(scene, a, view, rs, false);
    render::writePng(img, (fs::path(dir) / (stem + "-axes.png")).string());
    sec.items.push_back({stem + "-axes.png", name + " (axes)",
                         fmt::format("The nominal twist axis (solid) and {} sampled axes (faint red){}: where they crowd is where fabrication errors leave the axis.", shown,
                                     gain > 1 ? fmt::format(", their deviations from the nominal axis enlarged {:g} times", gain) : ""),
                         GalleryItem::Kind::Image});
  }
  PageOptions page;
  page.title = "FACT Studio tolerance study";
  page.intro = "Figures of a tolerance study; the report beside them gives every quantity's statistics and the parameters that matter most.";
  writeFileAtomically((fs::path(dir) / "index.html").string(), pageHtml({sec}, page));
  if (!quiet) std::cerr << "tolerance: figures and gallery in " << dir << "\n";
}

}  // namespace app
