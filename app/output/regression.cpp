// Regression tests of figures: a batch against its baseline folder (app/output/regression.h).

#include "app/output/regression.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "app/scene/scene_paths.h"
#include "app/scene/units.h"
#include "app/scene/yaml_reader.h"
#include "render/output_file.h"
#include "render/png.h"

namespace app {

namespace fs = std::filesystem;

bool globMatch(const std::string& pattern, const std::string& text) {
  // Greedy matching with backtracking to the last `*` only: linear in practice.
  std::size_t p = 0, t = 0, star = std::string::npos, mark = 0;
  while (t < text.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = t;
    } else if (p < pattern.size() && pattern[p] == text[t]) {
      ++p;
      ++t;
    } else if (star != std::string::npos) {
      p = star + 1;
      t = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

RegressionTolerances::Image RegressionTolerances::imageFor(const std::string& file) const {
  Image out;
  for (const auto& [pattern, limits] : images)
    if (globMatch(pattern, file)) out = limits;
  return out;
}

RegressionTolerances::Number RegressionTolerances::numberFor(const std::string& field) const {
  Number out;
  for (const auto& [pattern, tol] : numbers)
    if (globMatch(pattern, field)) out = tol;
  return out;
}

std::string defaultRegressionTolerancesText() {
  return "# Thresholds for `factstudio figures --baseline` (docs/regression.md). Patterns are image\n"
         "# file names or report fields with * for any text; the last that matches wins.\n"
         "images:\n"
         "  \"*\": {max_rmse: 0.5, min_ssim: 0.99, max_pixel_fraction: 0.001}\n"
         "numbers:\n"
         "  \"*\": {relative: 1e-9, absolute: 1e-12}\n";
}

RegressionTolerances readRegressionTolerances(const std::string& path) {
  RegressionTolerances t;
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(path, ec))) return t;
  const YAML::Node root = detail::parseYaml(detail::readTextFile(path, "tolerances file"), path, "tolerances file");
  const detail::Reader rd(path);
  if (!root.IsMap()) rd.fail(root, "", "expected a mapping with images: and numbers:");
  rd.expectMap(root, "", {"images", "numbers"});
  const auto positive = [&](const YAML::Node& n, const std::string& field, bool mayBeZero) {
    double v = 0;
    std::string unit;
    if (!n.IsScalar() || !splitSceneNumber(n.Scalar(), v, unit) || !unit.empty() || !(mayBeZero ? v >= 0 : v > 0))
      rd.fail(n, field, mayBeZero ? "expected a number from 0 up" : "expected a positive number");
    return v;
  };
  const auto entries = [&](const char* key, const auto& each) {
    const YAML::Node m = root[key];
    if (!m) return;
    if (!m.IsMap()) rd.fail(m, key, "expected a mapping of patterns to thresholds");
    for (const auto& kv : m) each(rd.key(kv.first, key), kv.second, std::string(key) + "." + kv.first.Scalar());
  };
  t.images.clear();
  t.numbers.clear();
  t.images.push_back({"*", {}});
  t.numbers.push_back({"*", {}});
  entries("images", [&](const std::string& pattern, const YAML::Node& v, const std::string& field) {
    if (!v.IsMap()) rd.fail(v, field, "expected {max_rmse, min_ssim, max_pixel_fraction}");
    rd.expectMap(v, field, {"max_rmse", "min_ssim", "max_pixel_fraction"});
    RegressionTolerances::Image limits = t.imageFor(pattern);
    if (v["max_rmse"]) limits.maxRmse = positive(v["max_rmse"], field + ".max_rmse", true);
    if (v["min_ssim"]) {
      limits.minSsim = positive(v["min_ssim"], field + ".min_ssim", true);
      if (limits.minSsim > 1) rd.fail(v["min_ssim"], field + ".min_ssim", "SSIM is at most 1");
    }
    if (v["max_pixel_fraction"]) {
      limits.maxPixelFraction = positive(v["max_pixel_fraction"], field + ".max_pixel_fraction", true);
      if (limits.maxPixelFraction > 1) rd.fail(v["max_pixel_fraction"], field + ".max_pixel_fraction", "a fraction is at most 1");
    }
    t.images.push_back({pattern, limits});
  });
  entries("numbers", [&](const std::string& pattern, const YAML::Node& v, const std::string& field) {
    RegressionTolerances::Number tol = t.numberFor(pattern);
    if (v.IsScalar()) {
      tol.relative = positive(v, field, true);
    } else {
      if (!v.IsMap()) rd.fail(v, field, "expected a relative tolerance, or {relative, absolute}");
      rd.expectMap(v, field, {"relative", "absolute"});
      if (v["relative"]) tol.relative = positive(v["relative"], field + ".relative", true);
      if (v["absolute"]) tol.absolute = positive(v["absolute"], field + ".absolute", true);
    }
    t.numbers.push_back({pattern, tol});
  });
  return t;
}

bool RegressionResult::changed() const {
  return !numbers.empty() || !missing.empty() || !added.empty() || !refused.empty() ||
         std::any_of(images.begin(), images.end(), [](const ImageComparison& c) { return c.changed; });
}

namespace {

// The fields of a report that name where it was made, not what it says.
bool ignoredField(const std::string& path) { return path == "scene"; }

struct ReportWalk {
  const std::string& file;
  const RegressionTolerances& tol;
  std::vector<NumberChange>& out;
  int compared = 0;

  void differ(const std::string& field, const Json* a, const Json* b, double relative = 0, double tolerance = 0) {
    out.push_back({file, field, a ? a->dump() : "(none)", b ? b->dump() : "(none)", relative, tolerance});
  }

  // `scale`: the largest magnitude among the list that holds these values (a twist's six).
  void walk(const Json& a, const Json& b, const std::string& field, double scale) {
    if (ignoredField(field)) return;
    if (a.is_number() && b.is_number()) {
      ++compared;
      const double x = a.get<double>(), y = b.get<double>();
      const RegressionTolerances::Number t = tol.numberFor(field);
      const double size = std::max({std::abs(x), std::abs(y), scale});
      const double diff = std::abs(x - y);
      if (diff > std::max(t.relative * size, t.absolute)) differ(field, &a, &b, size > 0 ? diff / size : INFINITY, t.relative);
      return;
    }
    if (a.is_object() && b.is_object()) {
      for (const auto& [k, v] : a.items()) {
        const std::string f = field.empty() ? k : field + "." + k;
        if (b.contains(k)) walk(v, b.at(k), f, 0.0);
        else if (!ignoredField(f)) differ(f, &v, nullptr);
      }
      for (const auto& [k, v] : b.items())
        if (!a.contains(k) && !ignoredField(field.empty() ? k : field + "." + k)) differ(field.empty() ? k : field + "." + k, nullptr, &v);
      return;
    }
    if (a.is_array() && b.is_array()) {
      if (a.size() != b.size()) {
        differ(field + fmt::format(" (a list of {}, now {})", a.size(), b.size()), &a, &b);
        return;
      }
      double s = 0;
      for (const Json& e : a)
        if (e.is_number()) s = std::max(s, std::abs(e.get<double>()));
      for (std::size_t i = 0; i < a.size(); ++i) walk(a[i], b[i], field + "[" + std::to_string(i) + "]", s);
      return;
    }
    ++compared;
    if (a != b) differ(field, &a, &b);
  }
};

bool isImage(const fs::path& p) { return p.extension() == ".png"; }
bool isReport(const fs::path& p) {
  const std::string n = p.filename().string();
  return n.size() > 14 && n.compare(n.size() - 14, 14, "-analysis.json") == 0;
}

// The regular files of `dir` that a baseline holds, by name; links and other entries in
// `refused` (a baseline may come from a stranger's pull request: nothing is read through a link).
std::set<std::string> baselineFiles(const fs::path& dir, std::vector<std::string>* refused) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!(isImage(e.path()) || isReport(e.path()))) continue;
    std::error_code ec;
    const fs::file_status st = fs::symlink_status(e.path(), ec);
    if (st.type() == fs::file_type::regular) out.insert(e.path().filename().string());
    else if (refused) refused->push_back(e.path().filename().string() + " (not a regular file: a link or a folder)");
  }
  return out;
}

Json readReport(const fs::path& p) {
  try {
    return Json::parse(detail::readTextFile(p.string(), "analysis report"));
  } catch (const Json::exception& e) {
    throw UnitError(p.string() + ": not a JSON analysis report (" + e.what() + ")");
  }
}

}  // namespace

std::vector<NumberChange> compareReports(const Json& baseline, const Json& current, const std::string& file, const RegressionTolerances& tolerances,
                                         int* valuesCompared) {
  std::vector<NumberChange> out;
  ReportWalk w{file, tolerances, out};
  w.walk(baseline, current, "", 0.0);
  if (valuesCompared) *valuesCompared += w.compared;
  return out;
}

RegressionResult compareWithBaseline(const std::string& outDir, const std::string& baselineDir, const RegressionTolerances& tolerances) {
  std::error_code ec;
  if (!fs::is_directory(fs::symlink_status(baselineDir, ec)))
    throw UnitError("--baseline " + baselineDir + ": no such folder (make one from this batch with --update-baseline)");
  RegressionResult r;
  const std::set<std::string> base = baselineFiles(baselineDir, &r.refused), now = baselineFiles(outDir, nullptr);
  for (const std::string& f : base)
    if (!now.count(f)) r.missing.push_back(f);
  for (const std::string& f : now)
    if (!base.count(f)) r.added.push_back(f);
  for (const std::string& f : now) {
    if (!base.count(f)) continue;
    const fs::path a = fs::path(baselineDir) / f, b = fs::path(outDir) / f;
    if (isReport(f)) {
      ++r.reportsCompared;
      for (NumberChange& c : compareReports(readReport(a), readReport(b), f, tolerances, &r.valuesCompared)) r.numbers.push_back(std::move(c));
      continue;
    }
    ImageComparison c;
    c.file = f;
    c.limits = tolerances.imageFor(f);
    const render::Png pa = render::readPng(a.string()), pb = render::readPng(b.string());
    if (pa.width != pb.width || pa.height != pb.height) {
      c.changed = true;
      c.why = fmt::format("its size is {}x{}, the baseline's {}x{}", pb.width, pb.height, pa.width, pa.height);
      r.images.push_back(c);
      continue;
    }
    c.stats = render::compare(pa, pb);
    std::vector<std::string> why;
    if (c.stats.rmse > c.limits.maxRmse) why.push_back(fmt::format("RMSE {:.3g} > {:.3g}", c.stats.rmse, c.limits.maxRmse));
    if (c.stats.ssim < c.limits.minSsim) why.push_back(fmt::format("SSIM {:.5f} < {:.5f}", c.stats.ssim, c.limits.minSsim));
    if (c.stats.fractionDiffering > c.limits.maxPixelFraction)
      why.push_back(fmt::format("{:.3g}% of pixels differ > {:.3g}%", 100 * c.stats.fractionDiffering, 100 * c.limits.maxPixelFraction));
    c.changed = !why.empty();
    for (const std::string& w : why) c.why += (c.why.empty() ? "" : "; ") + w;
    r.images.push_back(c);
  }
  return r;
}

std::string regressionSummary(const RegressionResult& r) {
  std::string s;
  for (const ImageComparison& c : r.images)
    if (c.changed) s += "changed: " + c.file + ": " + c.why + "\n";
  // The first few changes of each report; the page lists them all.
  constexpr int kPerReport = 8;
  std::map<std::string, int> shown;
  for (const NumberChange& n : r.numbers) {
    const int k = shown[n.file]++;
    if (k < kPerReport)
      s += "changed: " + n.file + ": " + n.field + ": " + n.baseline + " -> " + n.current +
           (n.tolerance > 0 ? fmt::format(" (relative difference {:.3g} > {:.3g})", n.relative, n.tolerance) : "") + "\n";
  }
  for (const auto& [file, count] : shown)
    if (count > kPerReport) s += fmt::format("changed: {}: and {} more values (the page lists them)\n", file, count - kPerReport);
  for (const std::string& f : r.missing) s += "missing: " + f + " is in the baseline but was not made\n";
  for (const std::string& f : r.added) s += "new: " + f + " has no baseline (--update-baseline adds it)\n";
  for (const std::string& f : r.refused) s += "refused: baseline entry " + f + "\n";
  return s;
}

int updateBaseline(const std::string& outDir, const std::string& baselineDir) {
  render::makeOutputFolder(baselineDir);
  const std::set<std::string> now = baselineFiles(outDir, nullptr);
  std::vector<std::string> refused;
  for (const std::string& f : baselineFiles(baselineDir, &refused))
    if (!now.count(f)) fs::remove(fs::path(baselineDir) / f);
  // A link where a baseline file goes is replaced, never written through (the copy is a
  // new file renamed over it).
  for (const std::string& f : now) render::copyFileAtomically((fs::path(outDir) / f).string(), (fs::path(baselineDir) / f).string());
  const fs::path tol = fs::path(baselineDir) / "tolerances.yaml";
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(tol, ec))) render::writeFileAtomically(tol.string(), defaultRegressionTolerancesText());
  return static_cast<int>(now.size());
}

}  // namespace app
