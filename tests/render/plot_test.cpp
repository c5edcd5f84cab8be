// Plots: round ticks over random ranges, a zero-to-rounding series drawn flat, and the SVG
// and PNG drawn from one layout.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <regex>

#include "render/plot.h"

namespace {

// The step's mantissa: 1, 2 or 5 (10 counts as 1).
double mantissa(double step) {
  const double m = step / std::pow(10.0, std::floor(std::log10(step)));
  return m > 9.5 ? 1.0 : m;
}

}  // namespace

TEST_CASE("niceTicks: multiples of 1, 2 or 5 x 10^n that cover the range, over random ranges", "[plot]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> exponent(-25, 6), unit(-1, 1);
  for (int trial = 0; trial < 2000; ++trial) {
    const double scale = std::pow(10.0, exponent(rng));
    double lo = unit(rng) * scale, hi = unit(rng) * scale;
    if (lo > hi) std::swap(lo, hi);
    if (!(hi > lo)) continue;
    const std::vector<double> t = render::niceTicks(lo, hi);
    INFO("range [" << lo << ", " << hi << "]");
    REQUIRE(t.size() >= 2);
    CHECK(t.size() <= 9);
    const double step = t[1] - t[0];
    const double m = mantissa(step);
    CHECK((std::abs(m - 1) < 1e-6 || std::abs(m - 2) < 1e-6 || std::abs(m - 5) < 1e-6));
    for (double v : t) CHECK(std::abs(v / step - std::round(v / step)) < 1e-6);
    CHECK(t.front() >= lo - 1e-9 * step);  // inside the range, a step from its ends at most
    CHECK(t.back() <= hi + 1e-9 * step);
    CHECK(t.front() - lo < step * (1 + 1e-9));
    CHECK(hi - t.back() < step * (1 + 1e-9));
  }
  // The odd ticks once printed, 2.33, 4.65, 6.98, cannot come out.
  CHECK(render::niceTicks(0, 9.3) == std::vector<double>{0, 2, 4, 6, 8});
  CHECK(render::tickText(0.25, 0.05) == "0.25");
  CHECK(render::tickText(1e-3, 5e-4) == "0.001");
  // Whole ticks stay whole: a histogram's counts read 10, 20, 30, not 1e+01.
  CHECK(render::tickText(10, 10) == "10");
  CHECK(render::tickText(30, 10) == "30");
  CHECK(render::tickText(250, 50) == "250");
  CHECK(render::tickText(-0.0, 5) == "0");
}

TEST_CASE("A series that is zero to rounding is drawn flat on the zero line, not as noise", "[plot]") {
  render::Plot plot;
  render::PlotPanel panel{"stage rotation (rad)", "pressure (psi)", {}, 1e-9};
  panel.series.push_back({"", "#c0100c", false, false, {{0, 0}, {1, 3e-22}, {2, -1e-22}, {3, 2e-22}}});
  plot.panels = {panel};
  const render::Font font;
  const std::string svg = render::plotSvg(plot, font);
  std::smatch m;
  REQUIRE(std::regex_search(svg, m, std::regex("<path d=\"([^\"]+)\"")));
  const std::string d = m[1];
  std::vector<double> ys;
  const std::regex point("([0-9.]+),([0-9.]+)");
  for (auto it = std::sregex_iterator(d.begin(), d.end(), point); it != std::sregex_iterator(); ++it) ys.push_back(std::stod((*it)[2]));
  REQUIRE(ys.size() == 4);
  for (double y : ys) CHECK(y == ys[0]);
  // On the line labelled 0, and no tick label shows noise like 1e-22.
  REQUIRE(std::regex_search(svg, m, std::regex("y1=\"([0-9.]+)\" x2=\"[0-9.]+\" y2=\"[0-9.]+\" stroke=\"#dddddd\" stroke-width=\"1\"/>\n<text x=\"[0-9.]+\" y=\"[0-9.]+\" fill=\"#000000\" text-anchor=\"end\">0</text>")));
  CHECK(std::stod(m[1]) == Approx(ys[0]).margin(0.01));
  CHECK(svg.find("e-2") == std::string::npos);
  // The PNG is drawn from the same layout: the flat line is one row of red.
  const render::Image img = render::plotImage(plot, font);
  CHECK(img.width() == plot.width);
  int redRows = 0;
  for (int y = 0; y < img.height(); ++y) {
    int red = 0;
    for (int x = 0; x < img.width(); ++x) red += img.at(x, y).r > 0.4f && img.at(x, y).g < 0.1f;
    redRows += red > img.width() / 2;
  }
  CHECK(redRows >= 1);
  CHECK(redRows <= 3);  // a 2 px stroke, not a wiggle
}
