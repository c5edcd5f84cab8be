#pragma once
// `factstudio tolerance`: how far fabrication errors move a robot's motions. Stated
// tolerances on scene values (`constraints[*].from=±0.02 in`, `materials.*.E=±5%`) are
// sampled by Monte Carlo; each motion's twist axis point c, direction v, pitch p, rotation
// dtheta and the translation of X'Y'Z' get their mean, standard deviation and 5/50/95 %
// quantiles, beside the first-order prediction from each parameter's sensitivity (central
// differences at the nominal design) and the parameters ranked by how much of the spread
// of c they cause.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/studies/shards.h"
#include "app/studies/study.h"

namespace app {

/// `PATH=±X`: X in the value's own unit, X with a unit (`±0.02 in`), or `±X%` of the value.
/// `+-` may stand for ±.
struct ToleranceSpec {
  std::string pattern;
  double amount = 0.0;  ///< half-width: in `unit`, or a percentage
  bool relative = false;
  std::string unit;  ///< empty: the value's own unit
};
/// Throws UnitError for text that is not PATH=±X (a negative X, an unknown unit...).
ToleranceSpec parseTolerance(const std::string& text);

/// One toleranced number of the scene, in the unit its tolerance is stated in.
struct ToleranceParameter {
  std::string path;   ///< concrete: "constraints[1].from[0]"
  std::string unit;   ///< what `nominal` and `halfWidth` are in ("" : the scene's unit for the field)
  double nominal = 0.0;
  double halfWidth = 0.0;
  std::string textOf(double value) const;  ///< the YAML text of a value
};

struct ToleranceOptions {
  std::vector<ToleranceSpec> specs;
  std::size_t samples = 1000;
  std::uint64_t seed = 1;
  std::string distribution = "uniform";  ///< uniform on [-X, X], or normal with X = 3 sigma
  int threads = 0;
  bool quiet = false;
};

/// The numbers reported for each motion, in this order.
const std::vector<std::string>& toleranceQuantities();

class ToleranceStudy {
 public:
  /// Expands every tolerance over the scene (UnitError for a path it lacks, a value that is
  /// not a number, a unit of another kind than the value's).
  ToleranceStudy(const Study& study, ToleranceOptions options);
  const std::vector<ToleranceParameter>& parameters() const { return parameters_; }
  /// Sample i's parameter values.
  std::vector<double> sample(std::size_t i) const;
  /// The variance of a parameter's error under the distribution.
  double variance(std::size_t j) const;

  /// Part of the run: sample lines for samples [first, last) (what a part holds).
  std::vector<std::string> sampleLines(std::size_t first, std::size_t last) const;
  /// What the report needs besides the samples: the parameters, the motions, the nominal
  /// design and its sensitivities (2 evaluations per parameter).
  Json runDescription() const;

 private:
  std::vector<SceneOverride> overridesOf(const std::vector<double>& values) const;
  const Study& study_;
  ToleranceOptions options_;
  std::vector<ToleranceParameter> parameters_;
};

/// The report from the run's description and its sample lines, in sample order. The whole
/// run and a merge of its parts both come here, so their outputs are the same bytes.
Json toleranceReport(const Json& run, const std::vector<std::string>& sampleLines);
std::string toleranceText(const Json& report);
/// Whether some samples (or some motions of them) could not be analysed.
bool toleranceIncomplete(const Json& report);

/// Figures of a report into `dir`: histograms (SVG and PNG) and the sampled twist axes
/// drawn as a translucent family beside the nominal one, with an index.html gallery.
void writeToleranceFigures(const Json& report, const std::vector<std::string>& sampleLines, const Study& study, const std::string& dir, bool quiet);

}  // namespace app
