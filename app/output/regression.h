#pragma once
// Regression tests of figures (`factstudio figures --baseline DIR`, docs/regression.md): a
// batch's images and analysis reports compared with a baseline folder of earlier ones,
// images by RMSE and SSIM with thresholds per view, numbers by a relative tolerance per
// field, and `--update-baseline` to accept what changed.
//
// May include: render, app/scene, app/output

#include <string>
#include <vector>

#include "app/output/report.h"
#include "render/image_diff.h"

namespace app {

/// The thresholds of a baseline folder, from its `tolerances.yaml` (defaults without one).
/// Patterns are file names (images) or field paths (numbers) with `*` for any text; the
/// last pattern that matches wins, and fields it leaves out keep the defaults.
struct RegressionTolerances {
  struct Image {
    double maxRmse = 0.5;           ///< RMSE over RGBA channels, 0..255
    double minSsim = 0.99;          ///< mean SSIM of the luminances
    double maxPixelFraction = 0.001;  ///< pixels with a channel off by more than 2
  };
  struct Number {
    double relative = 1e-9;   ///< of the larger of the two values, or of the largest entry of their list
    double absolute = 1e-12;  ///< in the report's units: what round-off makes of a zero
  };
  std::vector<std::pair<std::string, Image>> images{{"*", Image{}}};
  std::vector<std::pair<std::string, Number>> numbers{{"*", Number{}}};

  Image imageFor(const std::string& file) const;
  Number numberFor(const std::string& field) const;
};

/// The tolerances in `path` (YAML); defaults when it does not exist. Throws SceneError (file,
/// line, field) for a file that does not read as tolerances.
RegressionTolerances readRegressionTolerances(const std::string& path);
/// The text `--update-baseline` writes when the baseline has no tolerances.yaml yet.
std::string defaultRegressionTolerancesText();

/// `*` matches any run of characters, and everything else itself.
bool globMatch(const std::string& pattern, const std::string& text);

struct ImageComparison {
  std::string file;  ///< its name in both folders
  render::DiffStats stats;
  RegressionTolerances::Image limits;
  bool changed = false;
  std::string why;  ///< "RMSE 3.1 > 0.5; SSIM 0.981 < 0.99" when changed
};

struct NumberChange {
  std::string file, field;          ///< the report, and the path of the value in it: motions[2].twist[4]
  std::string baseline, current;    ///< as JSON text ("(none)" where one side lacks the field)
  double relative = 0.0;            ///< |a - b| / scale, when both are numbers
  double tolerance = 0.0;           ///< the relative tolerance it exceeded
};

struct RegressionResult {
  std::vector<ImageComparison> images;  ///< every image found in both folders, in name order
  std::vector<NumberChange> numbers;    ///< every value beyond its tolerance
  std::vector<std::string> missing;     ///< in the baseline, not made now
  std::vector<std::string> added;       ///< made now, not in the baseline
  std::vector<std::string> refused;     ///< baseline entries that are links or not files
  int reportsCompared = 0, valuesCompared = 0;
  bool changed() const;
};

/// The images (`*.png`) and analysis reports (`*-analysis.json`) of a finished batch in
/// `outDir` against those in `baselineDir`. Throws UnitError when `baselineDir` is not a folder.
RegressionResult compareWithBaseline(const std::string& outDir, const std::string& baselineDir, const RegressionTolerances& tolerances);

/// The values of two reports that differ beyond their tolerances (`file` names them).
std::vector<NumberChange> compareReports(const Json& baseline, const Json& current, const std::string& file, const RegressionTolerances& tolerances,
                                         int* valuesCompared = nullptr);

/// `outDir/regression/index.html` (with heat maps and copies of the changed baseline images
/// beside it, so that the folder stands alone): each changed view side by side with its
/// baseline, a wipe slider between them and the heat map, and the changed numbers.
/// Returns the page's path.
std::string writeRegressionReport(const RegressionResult& r, const std::string& outDir, const std::string& baselineDir);

/// One line per change, for stderr.
std::string regressionSummary(const RegressionResult& r);

/// Makes `baselineDir` the batch in `outDir`: its images and reports copied in, those of
/// earlier batches that it no longer makes removed, and a tolerances.yaml written if there
/// is none. Returns how many files it holds.
int updateBaseline(const std::string& outDir, const std::string& baselineDir);

}  // namespace app
