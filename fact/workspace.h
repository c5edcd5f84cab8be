#pragma once
// The workspace of a robot driven by m actuators: the stage poses over a box of actuation
// values. What is model-free lives here: samples that cover the box evenly, an order of
// them along a path through it (so that each equilibrium starts from a neighbour's), and
// the exact workspace of the linear model (a zonotope), against which a sampled one is
// checked.

#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

namespace fact {

/// Point `index` of the Kronecker (additive recurrence) sequence in [0, 1)^dims with the
/// generalised golden ratio's powers as its steps (Roberts' R_d): low discrepancy in any
/// dimension, every prefix spread evenly, and each point computed alone (a shard computes
/// its block without the others).
Eigen::VectorXd kroneckerPoint(std::uint64_t index, int dims);

/// The order of `points` (columns, each in [0, 1]^d) along a Hilbert curve through the
/// cube, cut into 2^b cells per axis with b = min(16, 128 / d) bits: consecutive points
/// are near each other, so a solve warm-started from the last one moves little. Ties (two
/// points in one cell) keep their index order.
std::vector<std::size_t> hilbertOrder(const Eigen::MatrixXd& points);
/// The same for `count` points `point(i, dims)`, computed one at a time (none kept).
std::vector<std::size_t> hilbertOrder(std::size_t count, int dims, const std::function<Eigen::VectorXd(std::size_t, int)>& point);

/// The order of an n^d grid's points, index i = sum_k i_k n^k, as a serpentine: every
/// step changes one coordinate by one level.
std::vector<std::size_t> serpentineOrder(int n, int dims);

/// The volume of the zonotope {sum_k t_k g_k : t in [0, 1]^m} with generators g_k (the
/// columns): the sum over every three of them of |det(g_i, g_j, g_k)|.
double zonotopeVolume(const Eigen::Matrix3Xd& generators);

}  // namespace fact
