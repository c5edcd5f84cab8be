// The block-arrowhead solve of the large-deflection Newton system against a dense LU, over
// random systems of many sizes.
#include <catch2/catch.hpp>

#include <Eigen/LU>
#include <random>

#include "fact/arrowhead.h"

using fact::ArrowheadLu;
using fact::ArrowheadMatrix;
using fact::Mat6;

namespace {

ArrowheadMatrix randomArrowhead(std::size_t rods, std::mt19937& rng) {
  std::normal_distribution<double> g;
  const auto random6 = [&] {
    Mat6 m;
    for (int i = 0; i < 36; ++i) m(i / 6, i % 6) = g(rng);
    return m;
  };
  ArrowheadMatrix m(rods);
  m.stage = random6() + 6.0 * Mat6::Identity() * static_cast<double>(rods + 1);
  for (std::size_t k = 0; k < rods; ++k) {
    m.stageByRod[k] = random6();
    m.rodByStage[k] = random6();
    m.rod[k] = random6() + 4.0 * Mat6::Identity();
  }
  return m;
}

}  // namespace

TEST_CASE("ArrowheadLu solves as a dense LU does, and its Schur complement and signs are the dense ones") {
  std::mt19937 rng(7);
  for (std::size_t rods : {0u, 1u, 2u, 3u, 6u, 17u}) {
    for (int trial = 0; trial < 10; ++trial) {
      INFO(rods << " rods, trial " << trial);
      const ArrowheadMatrix m = randomArrowhead(rods, rng);
      const Eigen::MatrixXd dense = m.dense();
      Eigen::VectorXd b = Eigen::VectorXd::Random(m.size());
      const ArrowheadLu lu(m);
      REQUIRE_FALSE(lu.singular());
      const Eigen::VectorXd x = lu.solve(b);
      const Eigen::PartialPivLU<Eigen::MatrixXd> ref(dense);
      CHECK((x - ref.solve(b)).norm() <= 1e-10 * (1.0 + x.norm()));
      CHECK((dense * x - b).norm() <= 1e-10 * (1.0 + b.norm()));
      // det M = det S * prod det D_k, with S the dense Schur complement.
      const double det = ref.determinant();
      CHECK(lu.determinantSign() == (det > 0 ? 1 : -1));
      if (rods > 0) {
        const Eigen::MatrixXd D = dense.bottomRightCorner(m.size() - 6, m.size() - 6);
        const Eigen::MatrixXd S = dense.topLeftCorner(6, 6) - dense.topRightCorner(6, m.size() - 6) * D.lu().solve(dense.bottomLeftCorner(m.size() - 6, 6));
        CHECK((lu.schur() - S).norm() <= 1e-10 * S.norm());
        for (std::size_t k = 0; k < rods; ++k) CHECK(lu.blockSigns()[k] == (m.rod[k].determinant() > 0 ? 1 : -1));
      }
    }
  }
}

TEST_CASE("ArrowheadLu: a rod block or a stage without stiffness is singular") {
  std::mt19937 rng(3);
  ArrowheadMatrix m = randomArrowhead(3, rng);
  m.rod[1].row(2).setZero();
  CHECK(ArrowheadLu(m).singular());
  CHECK(ArrowheadLu(m).determinantSign() == 0);
  ArrowheadMatrix free = randomArrowhead(2, rng);
  // The stage rows a combination of what the rods give: S loses rank.
  free.stage = free.stageByRod[0] * free.rod[0].inverse() * free.rodByStage[0] + free.stageByRod[1] * free.rod[1].inverse() * free.rodByStage[1];
  free.stage.col(4).setZero();
  for (std::size_t k = 0; k < 2; ++k) free.rodByStage[k].col(4).setZero();
  CHECK(ArrowheadLu(free).singular());
}
