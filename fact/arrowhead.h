#pragma once
// The Newton system of a parallel robot of rods is block-arrowhead: the unknowns are the
// stage's pose increment and, per rod, its base force and moment; a rod's closure residual
// depends only on its own unknowns and the stage, and the stage's equilibrium on every rod.
//
//     [ A   B_1  B_2 ... ] [ x_s ]   [ b_s ]
//     [ C_1 D_1          ] [ x_1 ] = [ b_1 ]
//     [ C_2      D_2     ] [ x_2 ]   [ b_2 ]
//
// Eliminating the rods leaves the 6 x 6 Schur complement S = A - sum B_k D_k^-1 C_k, so a
// solve costs O(legs) instead of the dense LU's O(legs^3), and S is the stage's tangent
// stiffness as the rods see it (negated: A holds d(net wrench)/d(pose)), whose lowest
// eigenvalue says whether an equilibrium is stable.

#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "fact/types.h"

namespace fact {

struct ArrowheadMatrix {
  Mat6 stage = Mat6::Zero();          ///< A: stage rows, stage columns
  std::vector<Mat6> stageByRod;       ///< B_k: stage rows, rod k's columns
  std::vector<Mat6> rodByStage;       ///< C_k: rod k's rows, stage columns
  std::vector<Mat6> rod;              ///< D_k: rod k's rows and columns

  explicit ArrowheadMatrix(std::size_t rods = 0);
  std::size_t rods() const { return rod.size(); }
  Eigen::Index size() const { return static_cast<Eigen::Index>(6 + 6 * rods()); }
  /// Row and column scaling: diag(r) M diag(c), each of length size().
  void scale(const Eigen::VectorXd& r, const Eigen::VectorXd& c);
  Eigen::MatrixXd dense() const;  ///< for tests and small checks
};

/// The factorization of an ArrowheadMatrix by its Schur complement.
class ArrowheadLu {
 public:
  explicit ArrowheadLu(const ArrowheadMatrix& m);

  /// A pivot of some D_k or of S is below 1e-13 of that block's largest: no unique solve.
  bool singular() const { return singular_; }
  /// The sign of det M = prod det D_k * det S (0 when singular).
  int determinantSign() const { return sign_; }
  /// The signs of det D_1 ... det D_n, then of det S. Along a path of equilibria they change
  /// only where a block becomes singular: a rod buckles between its clamps (D_k), or the
  /// stage loses its stiffness in some direction (S). Two signs that change together are
  /// two such events, which a short step of a continuous path does not cross at once.
  const std::vector<int>& blockSigns() const { return blockSigns_; }
  /// The solution of M x = b.
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  /// S = A - sum B_k D_k^-1 C_k.
  const Mat6& schur() const { return schur_; }

 private:
  std::vector<Mat6> stageByRod_;
  std::vector<Eigen::PartialPivLU<Mat6>> rodLu_;
  std::vector<Mat6> rodInvC_;  ///< D_k^-1 C_k
  Mat6 schur_;
  Eigen::PartialPivLU<Mat6> schurLu_;
  bool singular_ = false;
  int sign_ = 0;
  std::vector<int> blockSigns_;
};

}  // namespace fact
