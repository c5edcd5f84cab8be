#include "fact/tca.h"

#include <algorithm>
#include <array>
#include <Eigen/QR>
#include <cmath>

namespace fact {

PressureCalibration::PressureCalibration(std::vector<double> p, std::vector<double> f, Outside outside)
    : p_(std::move(p)), f_(std::move(f)), outside_(outside) {
  if (p_.size() != f_.size()) throw CalibrationError("the calibration needs as many forces as pressures");
  if (p_.size() < 2) throw CalibrationError("the calibration needs at least two (pressure, force) points");
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (!std::isfinite(p_[i]) || !std::isfinite(f_[i])) throw CalibrationError("calibration values must be finite numbers");
    if (i > 0 && !(p_[i] > p_[i - 1])) throw CalibrationError("calibration pressures must increase strictly (point " + std::to_string(i + 1) + ")");
    if (i > 0 && f_[i] < f_[i - 1])
      throw CalibrationError("the calibration is not monotonic: the force drops between points " + std::to_string(i) + " and " + std::to_string(i + 1));
  }
  // Fritsch-Carlson slopes: a cubic Hermite interpolant that never overshoots, so the
  // force stays monotonic in pressure and can be inverted.
  const std::size_t n = p_.size();
  std::vector<double> d(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) d[i] = (f_[i + 1] - f_[i]) / (p_[i + 1] - p_[i]);
  slope_.assign(n, 0.0);
  slope_[0] = d[0];
  slope_[n - 1] = d[n - 2];
  for (std::size_t i = 1; i + 1 < n; ++i) slope_[i] = (d[i - 1] * d[i] <= 0.0) ? 0.0 : 0.5 * (d[i - 1] + d[i]);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (d[i] == 0.0) {
      slope_[i] = slope_[i + 1] = 0.0;
      continue;
    }
    const double a = slope_[i] / d[i], b = slope_[i + 1] / d[i], h = std::hypot(a, b);
    if (h > 3.0) {
      slope_[i] = 3.0 * a / h * d[i];
      slope_[i + 1] = 3.0 * b / h * d[i];
    }
  }
}

double PressureCalibration::force(double p) const {
  if (!std::isfinite(p)) throw CalibrationError("the pressure must be a finite number");
  if (p < p_.front() || p > p_.back()) {
    if (outside_ == Outside::Error)
      throw CalibrationError("pressure " + std::to_string(p) + " Pa lies outside the calibration table (" + std::to_string(p_.front()) + " to " +
                             std::to_string(p_.back()) + " Pa)");
    if (outside_ == Outside::Clamp) p = std::clamp(p, p_.front(), p_.back());
    else {
      const std::size_t i = p < p_.front() ? 0 : p_.size() - 1;
      return f_[i] + slope_[i] * (p - p_[i]);
    }
  }
  const auto it = std::upper_bound(p_.begin(), p_.end(), p);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, it - p_.begin() - 1)), p_.size() - 2);
  const double h = p_[i + 1] - p_[i], t = (p - p_[i]) / h;
  const double h00 = (1 + 2 * t) * (1 - t) * (1 - t), h10 = t * (1 - t) * (1 - t), h01 = t * t * (3 - 2 * t), h11 = t * t * (t - 1);
  return h00 * f_[i] + h10 * h * slope_[i] + h01 * f_[i + 1] + h11 * h * slope_[i + 1];
}

double PressureCalibration::pressure(double f) const {
  double lo = p_.front(), hi = p_.back();
  // A force that the caller clamped to the table's range and then scaled back (x3 for the
  // three chambers, a chamber's force scale) can land a rounding error outside it.
  const double f0 = force(lo), f1 = force(hi), slack = 1e-9 * std::max(std::abs(f0), std::abs(f1));
  if (f < f0 && f >= f0 - slack) f = f0;
  if (f > f1 && f <= f1 + slack) f = f1;
  if (f < f0 || f > f1) {
    if (outside_ != Outside::Extrapolate) throw CalibrationError("force " + std::to_string(f) + " N lies outside the calibration table");
    const std::size_t i = f < f_.front() ? 0 : p_.size() - 1;
    if (slope_[i] <= 0.0) throw CalibrationError("the calibration is flat at its end: no pressure gives that force");
    return p_[i] + (f - f_[i]) / slope_[i];
  }
  if (f <= force(lo)) return lo;  // the bottom of the table exactly (a chamber at rest), not a bisection's crumb
  for (int it = 0; it < 200 && hi - lo > 1e-12 * std::max(1.0, std::abs(hi)); ++it) {
    const double mid = 0.5 * (lo + hi);
    (force(mid) < f ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Mat3 chamberFrame(const Vec3& axis) {
  const Vec3 a = axis.normalized();
  Vec3 ref = Vec3::UnitX() - a.x() * a;
  if (ref.norm() < 0.1) ref = Vec3::UnitY() - a.y() * a;
  Mat3 n;
  n.col(0) = ref.normalized();
  n.col(1) = a.cross(n.col(0));
  n.col(2) = a;
  return n;
}

Vec3 chamberOffset(const Constraint& tca, const ChamberGeometry& g, int k) {
  const Mat3 n = chamberFrame(tca.axis());
  const double a = g.phase + 2.0 * M_PI * k / 3.0;
  return g.radialOffset * (std::cos(a) * n.col(0) + std::sin(a) * n.col(1));
}

std::vector<LoadSpec> chamberLoads(const Constraint& tca, const ChamberGeometry& g) {
  std::vector<LoadSpec> loads;
  for (int k = 0; k < 3; ++k) {
    // Eq. (11) for a unit force along the chamber's own line, parallel to the TCA axis.
    LoadSpec s;
    s.kind = LoadSpec::Kind::Force;
    s.direction = tca.axis();
    s.offset = chamberOffset(tca, g, k);
    s.label = "chamber " + std::to_string(k + 1);
    loads.push_back(s);
  }
  return loads;
}

Wrench chamberWrench(const Constraint& tca, const ChamberGeometry& g, const PressureCalibration& c, const std::array<double, 3>& p) {
  Wrench w;
  for (int k = 0; k < 3; ++k) {
    if (!(p[static_cast<std::size_t>(k)] >= 0.0)) throw CalibrationError("chamber pressures cannot be negative: chambers can only push");
    const double f = c.force(p[static_cast<std::size_t>(k)]) / 3.0;
    w += Wrench::forceAlongLine(tca.stageEnd + chamberOffset(tca, g, k), tca.axis()) * f;
  }
  return w;
}

BoundedLoadSolution solveBoundedLoads(const ActiveFreedomSpace& afs, const Twist& desired, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                                      double tol) {
  const double s = afs.span.lengthScale;
  const auto n = static_cast<Eigen::Index>(afs.loads.size());
  Eigen::MatrixXd T(6, n);
  for (Eigen::Index k = 0; k < n; ++k) T.col(k) = scaled(afs.loads[static_cast<std::size_t>(k)].twist, s);
  const Vec6 target = scaled(desired, s);
  // A whisper of Tikhonov regularisation picks, among equally good loads (redundant
  // actuation: the three parallel chambers of a TCA), the smallest ones, so equal chamber
  // pressures come out equal. It moves the fit by ~1e-8 relative, far below `tol`.
  const double lambda = 1e-4 * T.norm() / std::sqrt(static_cast<double>(std::max<Eigen::Index>(n, 1)));
  Eigen::MatrixXd A(6 + n, n);
  A << T, lambda * Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd rhsAll = Eigen::VectorXd::Zero(6 + n);
  rhsAll.head<6>() = target;
  // Bounded-variable least squares (Stark and Parker's active-set method): move the free
  // variable set until the unconstrained solution on it lies inside the bounds and every
  // variable held at a bound would only make the fit worse by leaving it.
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n).cwiseMax(lo).cwiseMin(hi);
  std::vector<bool> isFree(static_cast<std::size_t>(n), false);
  const double gradTol = 1e-15 * std::max(1e-300, target.norm()) * A.norm();
  const auto solveFree = [&](Eigen::VectorXd& z) {
    std::vector<Eigen::Index> idx;
    for (Eigen::Index k = 0; k < n; ++k)
      if (isFree[static_cast<std::size_t>(k)]) idx.push_back(k);
    z = f;
    if (idx.empty()) return;
    Eigen::MatrixXd Af(6 + n, static_cast<Eigen::Index>(idx.size()));
    Eigen::VectorXd rhs = rhsAll;
    for (Eigen::Index k = 0; k < n; ++k)
      if (!isFree[static_cast<std::size_t>(k)]) rhs -= A.col(k) * f[k];
    for (std::size_t j = 0; j < idx.size(); ++j) Af.col(static_cast<Eigen::Index>(j)) = A.col(idx[j]);
    const Eigen::VectorXd y = Af.colPivHouseholderQr().solve(rhs);
    for (std::size_t j = 0; j < idx.size(); ++j) z[idx[j]] = y[static_cast<Eigen::Index>(j)];
  };
  for (int outer = 0; outer < 10 * static_cast<int>(n) + 10; ++outer) {
    const Eigen::VectorXd g = A.transpose() * (rhsAll - A * f);  // descent direction
    Eigen::Index best = -1;
    double bestGain = gradTol;
    for (Eigen::Index k = 0; k < n; ++k) {
      if (isFree[static_cast<std::size_t>(k)]) continue;
      const bool canRise = f[k] < hi[k] && g[k] > 0, canFall = f[k] > lo[k] && g[k] < 0;
      if ((canRise || canFall) && std::abs(g[k]) > bestGain) {
        bestGain = std::abs(g[k]);
        best = k;
      }
    }
    if (best < 0) break;  // optimal: no bound variable wants to move
    isFree[static_cast<std::size_t>(best)] = true;
    for (int inner = 0; inner < static_cast<int>(n) + 2; ++inner) {
      Eigen::VectorXd z;
      solveFree(z);
      double alpha = 1.0;
      Eigen::Index hit = -1;
      for (Eigen::Index k = 0; k < n; ++k) {
        if (!isFree[static_cast<std::size_t>(k)]) continue;
        const double step = z[k] - f[k];
        if (z[k] > hi[k] && step > 0) {
          const double a = (hi[k] - f[k]) / step;
          if (a < alpha) alpha = a, hit = k;
        } else if (z[k] < lo[k] && step < 0) {
          const double a = (lo[k] - f[k]) / step;
          if (a < alpha) alpha = a, hit = k;
        }
      }
      f += alpha * (z - f);
      if (hit < 0) break;
      f[hit] = z[hit] > hi[hit] ? hi[hit] : lo[hit];
      isFree[static_cast<std::size_t>(hit)] = false;
    }
    f = f.cwiseMax(lo).cwiseMin(hi);
  }
  BoundedLoadSolution out;
  out.magnitudes = f;
  out.achieved = motionFor(afs, f);
  out.residual = desired - out.achieved;
  const double denom = target.norm();
  out.relativeResidual = denom > 0 ? scaled(out.residual, s).norm() / denom : 0.0;
  out.reachable = out.relativeResidual <= tol;
  for (Eigen::Index k = 0; k < n; ++k)
    if (f[k] <= lo[k] + 1e-15 * std::max(1.0, std::abs(lo[k])) || f[k] >= hi[k] - 1e-12 * std::max(1.0, std::abs(hi[k])))
      out.atBound.push_back(static_cast<std::size_t>(k));
  return out;
}

}  // namespace fact
