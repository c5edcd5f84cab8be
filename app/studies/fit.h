#pragma once
// `factstudio fit`: the scene's parameters identified from its measured motions. Chosen
// numbers of the scene (`--free constraints[0].from`, `--free materials.silicone.E`,
// `--free calibration`) are adjusted by nonlinear least squares until the model moves the
// measured stage points (three per motion) where they were measured; the report gives each
// fitted value with its standard error, says which the data cannot identify, and the
// residual of every point; the scene can be written back with the fitted values.

#include <optional>
#include <string>
#include <vector>

#include "app/scene/scene_paths.h"
#include "app/output/report.h"
#include "app/studies/study.h"
#include "fact/least_squares.h"

namespace app {

struct FitOptions {
  std::vector<std::string> free;      ///< paths (wildcards allowed); "calibration": every calibration's scale
  std::vector<std::string> measured;  ///< names of measured motions
  std::optional<double> noise;        ///< the points' measurement noise (scene length unit); empty: estimated
  int threads = 0;
  bool quiet = false;
};

/// One measured motion and the motion of the model it is compared with.
struct FitPairing {
  std::string measured, motion;
};

class SceneFit {
 public:
  /// Throws UnitError for a path the scene lacks, a value that is not a number, no
  /// measured motions, a measured motion no actuation entry is compared with.
  SceneFit(const Study& study, FitOptions options);
  const std::vector<SceneNumber>& parameters() const { return parameters_; }
  const std::vector<FitPairing>& pairings() const { return pairings_; }
  /// Residuals (model minus measured point, scene length unit) at parameter values `x`.
  Eigen::VectorXd residuals(const Eigen::VectorXd& x) const;
  /// Runs the fit: the report (JSON) and the scene's text with the fitted values.
  Json run(std::string* fittedScene = nullptr) const;

 private:
  std::vector<SceneOverride> overridesOf(const Eigen::VectorXd& x) const;
  const Study& study_;
  FitOptions options_;
  std::vector<SceneNumber> parameters_;
  std::vector<FitPairing> pairings_;
};

std::string fitText(const Json& report);

/// The scene file's text with `numbers` (found in it, SceneNumber::offset) replaced by
/// `values` in place, so its comments and layout stay; numbers not in the text (defaults)
/// are listed at its end as --set options. Throws UnitError if a number is not where its
/// offset says.
std::string replaceNumbers(const std::string& text, const std::vector<SceneNumber>& numbers, const std::vector<double>& values);

}  // namespace app
