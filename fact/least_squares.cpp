#include "fact/least_squares.h"

#include <unsupported/Eigen/LevenbergMarquardt>

#include <cmath>
#include <stdexcept>

namespace fact {

namespace {

// The problem in scaled unknowns u, x = start + scale .* u, so that every unknown is of
// order one whatever its unit (a modulus in Pa beside a position in m).
struct ScaledResiduals : Eigen::DenseFunctor<double> {
  const LeastSquaresProblem& p;
  int evaluations = 0;
  ScaledResiduals(const LeastSquaresProblem& problem, int values)
      : Eigen::DenseFunctor<double>(static_cast<int>(problem.start.size()), values), p(problem) {}
  Eigen::VectorXd x(const Eigen::VectorXd& u) const { return p.start + p.scale.cwiseProduct(u); }
  int operator()(const Eigen::VectorXd& u, Eigen::VectorXd& r) {
    ++evaluations;
    r = p.residuals(x(u));
    return 0;
  }
  // Central differences: second-order accurate, at a step (1e-5 of each scale) well above
  // the round-off of models solved iteratively.
  int df(const Eigen::VectorXd& u, Eigen::MatrixXd& J) {
    const double h = 1e-5;
    J.resize(values(), inputs());
    for (int j = 0; j < inputs(); ++j) {
      Eigen::VectorXd a = u, b = u;
      a[j] += h;
      b[j] -= h;
      Eigen::VectorXd ra, rb;
      (*this)(a, ra);
      (*this)(b, rb);
      J.col(j) = (ra - rb) / (2 * h);
    }
    return 0;
  }
};

std::string statusText(Eigen::LevenbergMarquardtSpace::Status s) {
  using namespace Eigen::LevenbergMarquardtSpace;
  switch (s) {
    case RelativeReductionTooSmall: return "the sum of squares stopped decreasing";
    case RelativeErrorTooSmall: return "the parameters stopped changing";
    case RelativeErrorAndReductionTooSmall: return "the parameters and the sum of squares stopped changing";
    case CosinusTooSmall: return "the residuals are orthogonal to the Jacobian (a minimum)";
    case TooManyFunctionEvaluation: return "stopped after the most evaluations allowed";
    case FtolTooSmall: case XtolTooSmall: case GtolTooSmall: return "no further reduction is possible at double precision";
    case ImproperInputParameters: return "the problem is not well posed";
    default: return "stopped";
  }
}

}  // namespace

LeastSquaresFit fitLeastSquares(const LeastSquaresProblem& problem) {
  const Eigen::Index n = problem.start.size();
  if (problem.scale.size() != n || n == 0) throw std::invalid_argument("least squares: start and scale must have one entry per parameter");
  for (Eigen::Index j = 0; j < n; ++j)
    if (!(problem.scale[j] > 0) || !std::isfinite(problem.scale[j])) throw std::invalid_argument("least squares: each parameter's scale must be positive");
  const Eigen::VectorXd r0 = problem.residuals(problem.start);
  if (r0.size() < n) throw std::invalid_argument("least squares: fewer residuals than parameters");
  ScaledResiduals f(problem, static_cast<int>(r0.size()));
  Eigen::LevenbergMarquardt<ScaledResiduals> lm(f);
  lm.setMaxfev(problem.maxEvaluations);
  lm.setXtol(1e-12);
  lm.setFtol(1e-14);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
  const Eigen::LevenbergMarquardtSpace::Status status = lm.minimize(u);

  LeastSquaresFit out;
  out.x = f.x(u);
  out.residuals = problem.residuals(out.x);
  out.converged = status != Eigen::LevenbergMarquardtSpace::ImproperInputParameters && status != Eigen::LevenbergMarquardtSpace::TooManyFunctionEvaluation;
  out.message = statusText(status);
  out.iterations = static_cast<int>(lm.iterations());
  Eigen::MatrixXd Ju;
  f.df(u, Ju);
  out.evaluations = f.evaluations + 1;
  out.jacobian = Ju * problem.scale.cwiseInverse().asDiagonal();  // d r / d x

  // What the data see: the SVD of the scaled Jacobian. A right singular vector with a
  // (near) zero singular value is a combination of parameters that moves no residual;
  // every parameter with weight in one cannot be told from the others.
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Ju, Eigen::ComputeThinU | Eigen::ComputeThinV);
  out.singularValues = svd.singularValues();
  const double largest = out.singularValues.size() ? out.singularValues[0] : 0.0;
  out.identifiable.assign(static_cast<std::size_t>(n), true);
  out.rank = 0;
  for (Eigen::Index k = 0; k < out.singularValues.size(); ++k) {
    if (largest > 0 && out.singularValues[k] > problem.rankTolerance * largest) {
      ++out.rank;
      continue;
    }
    for (Eigen::Index j = 0; j < n; ++j)
      if (std::abs(svd.matrixV()(j, k)) > 1e-3) out.identifiable[static_cast<std::size_t>(j)] = false;
  }
  const Eigen::Index m = out.residuals.size();
  out.noise = problem.noise > 0 ? problem.noise : (m > out.rank ? std::sqrt(out.residuals.squaredNorm() / static_cast<double>(m - out.rank)) : 0.0);
  // Covariance in u from the pseudo-inverse on the seen directions, then back to x.
  Eigen::MatrixXd covU = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index k = 0; k < out.rank; ++k) {
    const Eigen::VectorXd v = svd.matrixV().col(k);
    covU += v * v.transpose() / (out.singularValues[k] * out.singularValues[k]);
  }
  covU *= out.noise * out.noise;
  out.covariance = problem.scale.asDiagonal() * covU * problem.scale.asDiagonal();
  out.standardErrors = Eigen::VectorXd::Zero(n);
  for (Eigen::Index j = 0; j < n; ++j)
    if (out.identifiable[static_cast<std::size_t>(j)]) out.standardErrors[j] = std::sqrt(std::max(0.0, out.covariance(j, j)));
  return out;
}

}  // namespace fact
