#pragma once
// Nonlinear least squares for identifying a model's parameters from measurements: Eigen's
// Levenberg-Marquardt (MINPACK's lmder) on residuals r(x), with a central-difference
// Jacobian, then what the data say about each parameter at the solution: the covariance
// s^2 (J^T J)^-1, standard errors, and which parameters the data cannot pin down at all
// (directions in which J is rank-deficient), which get no standard error.

#include <Eigen/Dense>

#include <functional>
#include <string>
#include <vector>

namespace fact {

struct LeastSquaresProblem {
  /// Residuals at x (each of about the same noise, e.g. point errors in one length unit).
  std::function<Eigen::VectorXd(const Eigen::VectorXd&)> residuals;
  Eigen::VectorXd start;
  /// Each parameter's typical size: steps and the rank test are relative to it.
  Eigen::VectorXd scale;
  /// The residuals' noise (standard deviation) when known; 0: estimated from the fit,
  /// s^2 = |r|^2 / (m - n).
  double noise = 0.0;
  int maxEvaluations = 2000;
  /// Singular values of the scaled Jacobian below this fraction of the largest are taken
  /// as zero: directions the data do not see.
  double rankTolerance = 1e-7;
};

struct LeastSquaresFit {
  Eigen::VectorXd x, residuals;
  bool converged = false;
  std::string message;  ///< how the solver stopped
  int iterations = 0, evaluations = 0;
  Eigen::MatrixXd jacobian;     ///< at x
  int rank = 0;                 ///< of the Jacobian
  Eigen::VectorXd singularValues;  ///< of the scaled Jacobian, largest first
  std::vector<bool> identifiable;  ///< per parameter: not in a direction the data do not see
  double noise = 0.0;              ///< the noise used for the covariance (given or estimated)
  Eigen::MatrixXd covariance;      ///< of the identifiable parameters (pseudo-inverse)
  Eigen::VectorXd standardErrors;  ///< sqrt of its diagonal; 0 where not identifiable
};

/// Minimises |r(x)|^2. Throws std::invalid_argument for sizes that do not agree or fewer
/// residuals than parameters.
LeastSquaresFit fitLeastSquares(const LeastSquaresProblem& problem);

}  // namespace fact
