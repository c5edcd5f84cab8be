#include "fact/arrowhead.h"

namespace fact {

namespace {

// The sign of det of an LU factorization, and whether a pivot is negligible.
int luSign(const Eigen::PartialPivLU<Mat6>& lu, bool& tiny) {
  const Vec6 d = lu.matrixLU().diagonal();
  const double largest = d.cwiseAbs().maxCoeff();
  tiny = !(d.cwiseAbs().minCoeff() > 1e-13 * largest);
  int s = static_cast<int>(lu.permutationP().determinant());
  for (int i = 0; i < 6; ++i) s *= d[i] < 0 ? -1 : 1;
  return s;
}

}  // namespace

ArrowheadMatrix::ArrowheadMatrix(std::size_t rods)
    : stageByRod(rods, Mat6::Zero()), rodByStage(rods, Mat6::Zero()), rod(rods, Mat6::Zero()) {}

void ArrowheadMatrix::scale(const Eigen::VectorXd& r, const Eigen::VectorXd& c) {
  const auto seg = [](const Eigen::VectorXd& v, std::size_t block) { return Vec6(v.segment<6>(static_cast<Eigen::Index>(6 * block))); };
  const Vec6 rs = seg(r, 0), cs = seg(c, 0);
  stage = rs.asDiagonal() * stage * cs.asDiagonal();
  for (std::size_t k = 0; k < rods(); ++k) {
    const Vec6 rk = seg(r, k + 1), ck = seg(c, k + 1);
    stageByRod[k] = rs.asDiagonal() * stageByRod[k] * ck.asDiagonal();
    rodByStage[k] = rk.asDiagonal() * rodByStage[k] * cs.asDiagonal();
    rod[k] = rk.asDiagonal() * rod[k] * ck.asDiagonal();
  }
}

Eigen::MatrixXd ArrowheadMatrix::dense() const {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(size(), size());
  m.topLeftCorner<6, 6>() = stage;
  for (std::size_t k = 0; k < rods(); ++k) {
    const auto o = static_cast<Eigen::Index>(6 + 6 * k);
    m.block<6, 6>(0, o) = stageByRod[k];
    m.block<6, 6>(o, 0) = rodByStage[k];
    m.block<6, 6>(o, o) = rod[k];
  }
  return m;
}

ArrowheadLu::ArrowheadLu(const ArrowheadMatrix& m) : stageByRod_(m.stageByRod), schur_(m.stage) {
  int sign = 1;
  rodLu_.reserve(m.rods());
  rodInvC_.reserve(m.rods());
  for (std::size_t k = 0; k < m.rods(); ++k) {
    rodLu_.emplace_back(m.rod[k]);
    bool tiny = false;
    blockSigns_.push_back(luSign(rodLu_.back(), tiny));
    sign *= blockSigns_.back();
    singular_ = singular_ || tiny;
    rodInvC_.push_back(rodLu_.back().solve(m.rodByStage[k]));
    schur_ -= m.stageByRod[k] * rodInvC_.back();
  }
  schurLu_.compute(schur_);
  bool tiny = false;
  blockSigns_.push_back(luSign(schurLu_, tiny));
  sign *= blockSigns_.back();
  singular_ = singular_ || tiny || !schur_.allFinite();
  sign_ = singular_ ? 0 : sign;
}

Eigen::VectorXd ArrowheadLu::solve(const Eigen::VectorXd& b) const {
  Eigen::VectorXd x(b.size());
  Vec6 rhs = b.head<6>();
  std::vector<Vec6> dInvB(rodLu_.size());
  for (std::size_t k = 0; k < rodLu_.size(); ++k) {
    dInvB[k] = rodLu_[k].solve(Vec6(b.segment<6>(static_cast<Eigen::Index>(6 + 6 * k))));
    rhs -= stageByRod_[k] * dInvB[k];
  }
  const Vec6 xs = schurLu_.solve(rhs);
  x.head<6>() = xs;
  for (std::size_t k = 0; k < rodLu_.size(); ++k) x.segment<6>(static_cast<Eigen::Index>(6 + 6 * k)) = dInvB[k] - rodInvC_[k] * xs;
  return x;
}

}  // namespace fact
