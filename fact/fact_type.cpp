#include "fact/fact_type.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>

namespace fact {
namespace {

constexpr double kTol = 1e-6;  // relative to unit-normalised screws in scaled coordinates

using Mat3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

int rankOf(const Eigen::VectorXd& singular) {
  int r = 0;
  for (Eigen::Index i = 0; i < singular.size(); ++i)
    if (singular[i] > kTol) ++r;
  return r;
}

// Orthonormal basis of the null space of M (rows x cols), i.e. vectors y with M y = 0.
Eigen::MatrixXd nullSpace(const Eigen::MatrixXd& M) {
  const Eigen::Index cols = M.cols();
  if (cols == 0) return Eigen::MatrixXd(0, 0);
  if (M.rows() == 0) return Eigen::MatrixXd::Identity(cols, cols);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeFullV);
  const int r = rankOf(svd.singularValues());
  return svd.matrixV().rightCols(cols - r);
}

// Flips v so that its largest component is positive: reports read (0, 0, 1), not (0, 0, -1).
Vec3 canonicalSign(const Vec3& v) {
  Eigen::Index k;
  v.cwiseAbs().maxCoeff(&k);
  return v[k] < 0.0 ? Vec3(-v) : v;
}

// An orthonormal basis of the same subspace built from the coordinate axes where it can
// be (a disk of translations in the xy-plane reads as x and y, not as two skew vectors).
Mat3X canonicalBasis(const Mat3X& D) {
  const Mat3 P = D * D.transpose();
  Mat3X out(3, D.cols());
  std::array<int, 3> order{0, 1, 2};
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return P.col(a).norm() > P.col(b).norm() + kTol; });
  Eigen::Index filled = 0;
  for (int axis : order) {
    if (filled == D.cols()) break;
    Vec3 v = P.col(axis);
    for (Eigen::Index k = 0; k < filled; ++k) v -= out.col(k).dot(v) * out.col(k);
    if (v.norm() > kTol) out.col(filled++) = canonicalSign(v.normalized());
  }
  return out;
}

std::vector<Vec3> columns(const Mat3X& M) {
  std::vector<Vec3> out;
  for (Eigen::Index k = 0; k < M.cols(); ++k) out.emplace_back(M.col(k));
  return out;
}

struct Names {
  std::string name, summary, constraint;
  bool paper = false;
};

// The table from invariants to names. t translations, r rotation directions, f of them
// not perpendicular to every translation (so they admit any pitch), fpar of them exactly
// parallel to a translation, and the pitches of the rest.
Names nameFor(int n, int t, int r, int f, int fpar, const std::vector<double>& pitchesNorm) {
  const std::string dof = std::to_string(n) + "DOF";
  bool allZero = true, allEqual = true;
  for (double p : pitchesNorm) {
    allZero = allZero && std::abs(p) < kTol;
    allEqual = allEqual && std::abs(p - pitchesNorm.front()) < kTol;
  }
  if (n == 0)
    return {"0DOF Type 1", "no freedom: the stage is fully constrained (an empty box)",
            "every constraint line in space (a filled box): six independent lines", true};
  if (n == 6)
    return {"6DOF Type 1", "every twist: all rotation lines, screw lines and translations",
            "no constraint", true};
  if (r == 0) {
    if (t == 1) return {"1DOF translation", "a single translation arrow", "every wrench on which the translation does no work: all lines perpendicular to it, and all pure moments"};
    if (t == 2) return {"2DOF planar translations", "a disk of translation arrows", "the lines parallel to the disk's normal and all pure moments (not buildable from pure-force constraints alone)"};
    return {"3DOF translations", "a sphere of translation arrows in every direction", "pure moments only (not buildable from pure-force constraints alone)"};
  }
  if (f == 0) {
    if (allZero) {
      if (r == 1 && t == 0) return {"1DOF rotation line", "a single rotation line", "every line that intersects the rotation line or is parallel to it"};
      if (r == 1 && t == 1)
        return {"2DOF Type 2", "a plane of parallel rotation lines and a translation arrow perpendicular to that plane",
                "every line that lies in planes parallel to the rotation lines and perpendicular to the translation, or is parallel to the lines", true};
      if (r == 1 && t == 2)
        return {"3DOF Type 2", "a box of parallel rotation lines and a disk of translation arrows perpendicular to them",
                "a box of constraint lines parallel to the rotation lines", true};
      if (r == 2 && t == 0) return {"2DOF disk of rotation lines", "a flat pencil: every rotation line through one point in one plane", "every line through the point, and every line in the plane"};
      if (r == 2 && t == 1) return {"3DOF plane of rotation lines", "every rotation line in a plane, and the translation perpendicular to it", "every constraint line in that plane"};
      if (r == 3 && t == 0) return {"3DOF sphere of rotation lines", "a sphere of rotation lines: every line through one point", "every constraint line through that point"};
    } else if (allEqual) {
      if (r == 1 && t == 0) return {"1DOF screw line", "a single screw line of finite pitch", "the lines of the screw's linear complex (every line reciprocal to it)"};
      if (r == 1) return {dof + " parallel screw lines", "parallel screw lines of one pitch, with translations perpendicular to them", "lines reciprocal to every screw of the family"};
      return {dof + " pencil of screws", "screw lines of one common pitch through one point", "lines reciprocal to every screw of the pencil"};
    } else {
      if (r == 2 && t == 0) return {"2DOF cylindroid", "a cylindroid of screw lines with two principal pitches", "the congruence of lines reciprocal to both principal screws"};
      if (r == 2 && t == 1) return {"3DOF cylindroid and translation", "a cylindroid of screw lines and the translation perpendicular to it", "lines reciprocal to the cylindroid and perpendicular to the translation"};
      if (r == 3 && t == 0) return {"3DOF screw system", "a general three-system of screws with three principal pitches", "the regulus-spanned three-system reciprocal to it"};
    }
  } else {
    if (r == 1 && t == 1 && fpar == 1) return {"2DOF cylinder", "a rotation line and the translation along it: screws of every pitch about one line", "every line that intersects the axis at a right angle"};
    if (r == 1 && t == 1)
      return {"2DOF parallel screws and an oblique translation", "parallel screw lines filling a plane, their pitch changing steadily across it, and a translation oblique to them",
              "the lines perpendicular to the translation that are reciprocal to every screw of the plane"};
    if (r == 2 && t == 1 && f == 1) {
      const std::string lines = allZero ? "parallel rotation lines" : "parallel screw lines of one pitch";
      if (fpar == 1)
        return {"3DOF parallel " + std::string(allZero ? "lines" : "screws") + " and a cylinder",
                "a plane of " + lines + ", and screws of every pitch about one axis perpendicular to that plane",
                "lines meeting that axis at right angles and reciprocal to the plane's " + std::string(allZero ? "lines" : "screws")};
      return {"3DOF parallel " + std::string(allZero ? "lines" : "screws") + " and oblique screws",
              "a plane of " + lines + ", and screws whose pitch changes with position about a second direction, with a translation oblique to both",
              "lines perpendicular to the translation and reciprocal to every screw of the system"};
    }
    if (r == 2 && t == 2 && fpar == 1 && allZero)
      return {"4DOF Type 2", "a box of rotation lines parallel to the constraint plane's lines, rotation and screw lines of every pitch perpendicular to them in that plane, and a disk of translations perpendicular to the lines",
              "a plane of parallel constraint lines", true};
    if (r == 3 && t == 1 && allZero)
      return {"4DOF Type 1", "a sphere of rotation lines through one point and a translation arrow; screws of every pitch about lines parallel to the translation",
              "every line through the point in the plane perpendicular to the translation (a flat pencil)"};
    if (r == 3 && t == 1) return {"4DOF screw system", "rotations about every direction with one translation; the screws perpendicular to the translation have two distinct principal pitches", "a regulus of lines reciprocal to it (e.g. two skew lines)"};
    if (r == 3 && t == 2 && allZero)
      return {"5DOF single constraint line", "every rotation line that intersects or parallels the constraint line, and every translation perpendicular to it", "a single constraint line"};
  }
  // Not reached by pure-force constraint systems (see the catalogue test): say so.
  return {dof + " unnamed screw system",
          "a screw system of " + std::to_string(n) + " independent twists (" + std::to_string(t) +
              " translations) with no FACT name: not one of the spaces that systems of wires were found to produce",
          "its reciprocal wrench system"};
}

}  // namespace

FactType classify(const FreedomSpace& space) {
  const double s = space.lengthScale;
  FactType ft;

  // Orthonormal basis Q of the space in normalised coordinates [w; v / s].
  Eigen::Matrix<double, 6, Eigen::Dynamic> F(6, space.dimension());
  for (int k = 0; k < space.dimension(); ++k) {
    F.col(k) << space.basis[static_cast<std::size_t>(k)].angular(), space.basis[static_cast<std::size_t>(k)].linear() / s;
    const double nk = F.col(k).norm();
    if (nk > 0.0) F.col(k) /= nk;
  }
  int n = 0;
  Eigen::Matrix<double, 6, Eigen::Dynamic> Q(6, 0);
  if (F.cols() > 0) {
    Eigen::JacobiSVD<Eigen::MatrixXd> svdF(F, Eigen::ComputeThinU);
    n = rankOf(svdF.singularValues());
    Q = svdF.matrixU().leftCols(n);
  }
  ft.dof = n;

  // (A 6 x 0 basis has no data to take rows of: a 0-DOF space keeps empty blocks.)
  const Mat3X A = n > 0 ? Mat3X(Q.topRows(3)) : Mat3X(3, 0), B = n > 0 ? Mat3X(Q.bottomRows(3)) : Mat3X(3, 0);
  int r = 0, t = 0, rPerp = 0, fpar = 0;
  Mat3X Omega(3, 0), Dt(3, 0), E(3, 0);
  Mat3 G = Mat3::Zero();
  if (n > 0) {
    Eigen::JacobiSVD<Eigen::MatrixXd> svdA(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
    r = rankOf(svdA.singularValues());
    t = n - r;
    Omega = svdA.matrixU().leftCols(r);
    // Twists with w = 0 are the translations; their v parts span Dt.
    if (t > 0) {
      Eigen::JacobiSVD<Eigen::MatrixXd> svdT(B * svdA.matrixV().rightCols(t), Eigen::ComputeThinU);
      Dt = svdT.matrixU().leftCols(t);
    }
    // G maps a rotation direction w to the linear part of the twist in the space that has
    // that w, with translations projected out: [w; G w] is the canonical representative.
    Eigen::MatrixXd pinvA = Eigen::MatrixXd::Zero(n, 3);
    for (int k = 0; k < r; ++k)
      pinvA += svdA.matrixV().col(k) * svdA.matrixU().col(k).transpose() / svdA.singularValues()[k];
    const Mat3 Pperp = Mat3::Identity() - Dt * Dt.transpose();
    G = Pperp * B * pinvA;
    // Rotation directions perpendicular to every translation: only these have a fixed pitch.
    E = Omega * nullSpace(Dt.transpose() * Omega);
    rPerp = static_cast<int>(E.cols());
    Eigen::Matrix<double, 3, Eigen::Dynamic> both(3, r + t);
    both << Omega, Dt;
    Eigen::JacobiSVD<Eigen::MatrixXd> svdBoth(both);
    fpar = r + t - rankOf(svdBoth.singularValues());
  }
  const int f = r - rPerp;

  std::vector<double> pitchesNorm;
  Eigen::MatrixXd pitchDirs;
  if (rPerp > 0) {
    const Eigen::MatrixXd H = E.transpose() * (0.5 * (G + G.transpose())) * E;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(H);
    for (Eigen::Index k = 0; k < eig.eigenvalues().size(); ++k) pitchesNorm.push_back(eig.eigenvalues()[k]);
    pitchDirs = E * eig.eigenvectors();
  }
  ft.translations = t;
  ft.rotationDirections = r;
  ft.freePitchDirections = f;
  ft.parallelTranslations = fpar;
  for (double p : pitchesNorm) ft.principalPitches.push_back(std::abs(p) < kTol ? 0.0 : p * s);
  for (int k = 0; k < rPerp; ++k) {
    const Vec3 e = pitchDirs.col(k).normalized();
    const double p = pitchesNorm[static_cast<std::size_t>(k)];
    // The representative [e; G e] = rotation about the line through c with pitch p, where
    // G e = c x e + p e and c . e = 0, so c = e x (G e).
    const Vec3 c = e.cross(G * e);
    ft.geometry.principalScrews.push_back({canonicalSign(e), c * s, std::abs(p) < kTol ? 0.0 : p * s});
  }
  ft.geometry.translationDirections = columns(canonicalBasis(Dt));
  ft.geometry.rotationDirections = columns(canonicalBasis(Omega));

  // Where the axes meet: a point P with [e; G e] = a screw about a line through P (modulo
  // translations) for every fixed-pitch direction e, and for every rotation direction
  // along a translation (screws of every pitch about one axis: the translation removes the
  // pitch, not the axis). The latter fix the point across the translation, which the
  // former cannot see (two intersecting wires: the sphere's centre, not its projection).
  if (rPerp > 0) {
    const Mat3 Pperp = Mat3::Identity() - Dt * Dt.transpose();
    std::vector<std::pair<Vec3, double>> axes;  // direction, pitch
    for (int k = 0; k < rPerp; ++k) axes.emplace_back(pitchDirs.col(k), pitchesNorm[static_cast<std::size_t>(k)]);
    if (f > 0) {
      // The free-pitch directions: Omega's complement of E, kept where a translation runs along them.
      const Eigen::MatrixXd rest = Omega - E * (E.transpose() * Omega);
      Eigen::JacobiSVD<Eigen::MatrixXd> svdRest(rest, Eigen::ComputeThinU);
      const int nf = rankOf(svdRest.singularValues());
      for (int k = 0; k < nf; ++k) {
        const Vec3 e = svdRest.matrixU().col(k);
        if ((Pperp * e).norm() < kTol) axes.emplace_back(e, 0.0);
      }
    }
    const auto rows = static_cast<Eigen::Index>(3 * axes.size());
    Eigen::MatrixXd M(rows, 3);
    Eigen::VectorXd rhs(rows);
    for (std::size_t k = 0; k < axes.size(); ++k) {
      const auto [e, p] = axes[k];
      const auto at = static_cast<Eigen::Index>(3 * k);
      M.middleRows(at, 3) = -Pperp * skew(e);  // P x e = -[e]x P
      rhs.segment(at, 3) = G * e - p * Pperp * e;
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svdM(M, Eigen::ComputeThinU | Eigen::ComputeThinV);
    // Where the axes leave P free (lines filling a plane or a line of points), the smallest
    // P: the foot of the perpendicular from the origin, not a rounding-noise point.
    svdM.setThreshold(kTol);
    const Vec3 P = svdM.solve(rhs);
    if ((M * P - rhs).norm() < kTol * std::max(1.0, P.norm())) ft.geometry.point = P * s;
  }
  if (r == 1) ft.geometry.lineDirection = canonicalSign(Omega.col(0));
  if (r == 2) ft.geometry.planeNormal = canonicalSign(Omega.col(0).cross(Omega.col(1)).normalized());
  if ((r == 1 && t == 1 && f == 0) || (r == 2 && t == 1 && f == 1 && rPerp == 1)) {
    // The plane of parallel rotation lines holds the line direction and the direction the
    // perpendicular translation shifts the lines in, so its normal is the translation. With
    // a second, free-pitch rotation direction, the parallel lines are the fixed-pitch ones.
    ft.geometry.planeNormal = canonicalSign(Dt.col(0));
    if (r == 2) ft.geometry.lineDirection = canonicalSign(pitchDirs.col(0).normalized());
  }
  // Lines that fill a box (parallel lines in every position) pass through no special point.
  if (t >= 2 && rPerp <= 1) ft.geometry.point.reset();

  const Names nm = nameFor(n, t, r, f, fpar, pitchesNorm);
  ft.name = nm.name;
  ft.summary = nm.summary;
  ft.constraintSummary = nm.constraint;
  ft.paperName = nm.paper;
  return ft;
}

}  // namespace fact
