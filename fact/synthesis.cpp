#include "fact/synthesis.h"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <random>
#include <sstream>
#include <stdexcept>

#include "fact/analysis.h"

namespace fact {

namespace {

using Matrix = Eigen::MatrixXd;
using Vector = Eigen::VectorXd;

// Below this smallest singular value two spaces share a twist.
constexpr double kOverlap = 1e-6;

std::string degrees(double rad) {
  std::ostringstream s;
  s.precision(rad * 180.0 / M_PI < 1e-3 ? 2 : 4);
  s << rad * 180.0 / M_PI << " deg";
  return s.str();
}

// Orthonormal basis (scaled coordinates) of the span of `columns`, each normalised first
// so that a weak load counts as much as a strong one.
Matrix orthonormalSpan(const Matrix& columns) {
  if (columns.cols() == 0) return Matrix(6, 0);
  Matrix A = columns;
  for (Eigen::Index k = 0; k < A.cols(); ++k) {
    const double n = A.col(k).norm();
    if (n > 0.0) A.col(k) /= n;
  }
  Eigen::ColPivHouseholderQR<Matrix> qr(A);
  qr.setThreshold(1e-9);
  const Eigen::Index r = qr.rank();
  return Matrix(qr.householderQ()).leftCols(r);
}

Matrix basisMatrix(const FreedomSpace& s, double L) {
  Matrix B(6, s.dimension());
  for (int k = 0; k < s.dimension(); ++k) B.col(k) = scaled(s.basis[static_cast<std::size_t>(k)], L);
  return orthonormalSpan(B);
}

double smallestSingularValue(const Matrix& A, const Matrix& B) {
  Matrix AB(6, A.cols() + B.cols());
  AB << A, B;
  if (AB.cols() != 6) return 0.0;
  return Eigen::JacobiSVD<Matrix>(AB).singularValues().minCoeff();
}

// The lines of a library entry, re-centred: each line's point is the one nearest the
// centroid of the lines, and the centroid is the origin. `radius` is how far the lines
// spread about it (0 when they all pass through one point).
struct Layout {
  std::vector<ConstraintLine> lines;  // unit directions
  double radius = 0.0;
};

Vec3 nearestPointOnLine(const ConstraintLine& l, const Vec3& x) {
  const Vec3 u = l.direction.normalized();
  return l.point + u * u.dot(x - l.point);
}

// Extra constraint lines drawn from the span of `lines` (redundant actuation, Step 5):
// of the lines the space holds, keep the one farthest from those already chosen.
std::vector<ConstraintLine> extraLines(const std::vector<ConstraintLine>& lines, int count) {
  std::vector<Wrench> ws;
  for (const ConstraintLine& l : lines) ws.push_back(l.wrench());
  const std::vector<ConstraintLine> pool = linesIn(spanOf(ws, 1.0), 96);
  std::vector<ConstraintLine> chosen = lines, out;
  for (int e = 0; e < count; ++e) {
    double bestScore = -1.0;
    ConstraintLine best{};
    for (const ConstraintLine& l : pool) {
      if (l.point.norm() > 3.0) continue;  // keep the layout compact
      double separation = 1.0;
      const Vec6 wl = l.wrench().vector().normalized();
      for (const ConstraintLine& c : chosen) {
        const double cosine = std::abs(wl.dot(c.wrench().vector().normalized()));
        separation = std::min(separation, std::sqrt(std::max(0.0, 1.0 - cosine * cosine)));
      }
      const double score = separation - 0.05 * l.point.norm();
      if (score > bestScore) bestScore = score, best = l;
    }
    if (bestScore < 0.0) break;  // no line found: the space holds only the chosen ones
    chosen.push_back(best);
    out.push_back(best);
  }
  return out;
}

Layout layoutOf(const LibraryEntry& e, int extra) {
  Layout lay;
  lay.lines = e.lines;
  for (ConstraintLine& l : lay.lines) l.direction.normalize();
  const std::vector<ConstraintLine> more = extraLines(lay.lines, extra);
  lay.lines.insert(lay.lines.end(), more.begin(), more.end());
  Vec3 c = Vec3::Zero();
  for (const ConstraintLine& l : lay.lines) c += l.point;
  c /= static_cast<double>(lay.lines.size());
  for (int pass = 0; pass < 2; ++pass) {  // points nearest the centroid, then their centroid
    Vec3 next = Vec3::Zero();
    for (ConstraintLine& l : lay.lines) next += (l.point = nearestPointOnLine(l, c));
    c = next / static_cast<double>(lay.lines.size());
  }
  for (ConstraintLine& l : lay.lines) {
    l.point = nearestPointOnLine(l, c) - c;
    lay.radius = std::max(lay.radius, l.point.norm());
  }
  return lay;
}

// Where a layout starts in Step 6: its frame, the sense of each wire, and where along its
// line each wire sits (0: the line's point at mid-length; -1/2: at the stage end).
struct Seed {
  Mat3 R = Mat3::Identity();
  std::vector<double> sense;
  double slide = 0.0;
  Vec3 offset = Vec3::Zero();  // from the centre, in units of L
};

// Tunable parameters, all dimensionless and 0 for the untuned layout:
// [rotation (3), translation / L (3), log scale, then per wire: slide, log length, log slenderness].
constexpr int kGlobal = 7;

double bounded(double x, double limit) { return limit * std::tanh(x / limit); }

struct Designer {
  const Layout& layout;
  const SynthesisOptions& opt;
  Vec3 center;
  double L;
  Matrix desiredUnit;  // 6 x k, each column a unit desired twist (scaled)
  Matrix afsBasis;     // the desired AFS, orthonormal (scaled)

  /// With `freeLines`, four more per wire tilt and shift its line off the library's
  /// (a type's shape parameters, e.g. the angle between two skew lines).
  int parameters(bool freeLines = false) const { return kGlobal + (freeLines ? 7 : 3) * static_cast<int>(layout.lines.size()); }

  Mechanism build(const Seed& s, const Vector& p) const {
    Mechanism m;
    m.name = "synthesized";
    m.referencePoint = center;
    const Vec3 r = p.segment<3>(0);
    const Mat3 R = s.R * (r.norm() > 0.0 ? Mat3(Eigen::AngleAxisd(r.norm(), r.normalized())) : Mat3::Identity());
    const double spread = layout.radius > 1e-9 ? 0.6 * L / layout.radius * std::exp(bounded(p[6], std::log(3.0))) : 0.0;
    for (std::size_t k = 0; k < layout.lines.size(); ++k) {
      const Eigen::Index o = kGlobal + 3 * static_cast<Eigen::Index>(k);
      Vec3 dir = layout.lines[k].direction, shift = s.offset + Vec3(p.segment<3>(3)).unaryExpr([](double x) { return bounded(x, 2.0); });
      if (p.size() == parameters(true)) {
        const Eigen::Index f = parameters() + 4 * static_cast<Eigen::Index>(k);
        const Vec3 e1 = dir.unitOrthogonal(), e2 = dir.cross(e1);
        dir = (dir + bounded(p[f], 1.0) * e1 + bounded(p[f + 1], 1.0) * e2).normalized();
        shift += R * (bounded(p[f + 2], 1.0) * e1 + bounded(p[f + 3], 1.0) * e2);
      }
      const Vec3 u = s.sense[k] * (R * dir);
      const Vec3 q = center + L * shift + spread * (R * layout.lines[k].point);
      const double len = L * std::exp(bounded(p[o + 1], std::log(2.0)));
      const Vec3 mid = q + (s.slide + p[o]) * len * u;
      const double d = len * opt.slenderness * std::exp(bounded(p[o + 2], std::log(3.0)));
      Constraint c;
      c.name = "wire" + std::to_string(k + 1);
      c.groundEnd = mid - 0.5 * len * u;
      c.stageEnd = mid + 0.5 * len * u;
      c.section = BeamSection::roundRod(d, opt.youngsModulus, opt.shearModulus);
      m.constraints.push_back(c);
    }
    return m;
  }

  // The AFS of a built system (Eq. (10)-(14)), orthonormal in scaled coordinates; empty
  // with `issue` set when a load has no defined motion.
  Matrix achievedAfs(const Mechanism& m, std::string* issue = nullptr, double* conditioning = nullptr) const {
    std::vector<Stiffness> Ki;
    const Stiffness K = systemStiffness(m, &Ki);
    const ActiveFreedomSpace afs = activeFreedomSpace(m, Ki, K);
    if (!afs.issues.empty()) {
      if (issue) *issue = afs.issues.front().message;
      return Matrix(6, 0);
    }
    Matrix cols(6, static_cast<Eigen::Index>(afs.loads.size()));
    for (std::size_t j = 0; j < afs.loads.size(); ++j) {
      const Vec6 x = scaled(afs.loads[j].twist, L);
      cols.col(static_cast<Eigen::Index>(j)) = x / x.norm();
    }
    if (conditioning) {
      const Vector sv = Eigen::JacobiSVD<Matrix>(cols).singularValues();
      *conditioning = sv.size() ? sv.minCoeff() / sv.maxCoeff() : 0.0;
    }
    return orthonormalSpan(cols);
  }

  // Step 6's residual: each desired twist's part outside the achieved AFS.
  Vector residual(const Seed& s, const Vector& p) const {
    Vector r(desiredUnit.size());
    Matrix Q;
    try {
      Q = achievedAfs(build(s, p));
    } catch (const MechanismError&) {
      Q = Matrix(6, 0);
    }
    const Matrix out = desiredUnit - Q * (Q.transpose() * desiredUnit);
    for (Eigen::Index k = 0; k < out.cols(); ++k) r.segment<6>(6 * k) = out.col(k);
    return r;
  }

  Matrix pfsOf(const Mechanism& m) const {
    std::vector<Wrench> ws;
    for (const Constraint& c : m.constraints) ws.push_back(c.constraintLine());
    return basisMatrix(reciprocal(spanOf(ws, L)), L);
  }
};

// Levenberg-Marquardt with forward-difference Jacobians. Small problems (at most a few
// dozen parameters), so dense normal equations are fine.
Vector levenbergMarquardt(const std::function<Vector(const Vector&)>& f, Vector p, double goal, int maxIterations) {
  Vector r = f(p);
  double cost = r.squaredNorm(), lambda = 1e-3;
  const Eigen::Index n = p.size();
  for (int it = 0; it < maxIterations && cost > goal * goal; ++it) {
    Matrix J(r.size(), n);
    for (Eigen::Index k = 0; k < n; ++k) {
      Vector q = p;
      const double h = 1e-6 * std::max(1.0, std::abs(p[k]));
      q[k] += h;
      J.col(k) = (f(q) - r) / h;
    }
    const Matrix A = J.transpose() * J;
    const Vector g = J.transpose() * r;
    bool improved = false;
    while (lambda < 1e10) {
      const Vector step = (A + lambda * Matrix::Identity(n, n)).ldlt().solve(-g);
      const Vector q = p + step;
      const Vector rq = f(q);
      if (rq.squaredNorm() < cost) {
        p = q, r = rq, cost = rq.squaredNorm();
        lambda = std::max(lambda / 3.0, 1e-12);
        improved = true;
        break;
      }
      lambda *= 4.0;
    }
    if (!improved) break;
  }
  return p;
}

// Directions the layouts are aligned with: the world axes and the AFS's own.
std::vector<Vec3> alignmentDirections(const FactType& t, const std::vector<Twist>& desired) {
  std::vector<Vec3> d{Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  const auto& g = t.geometry;
  for (const Vec3& v : g.translationDirections) d.push_back(v);
  for (const Vec3& v : g.rotationDirections) d.push_back(v);
  if (g.lineDirection) d.push_back(*g.lineDirection);
  if (g.planeNormal) d.push_back(*g.planeNormal);
  for (const Twist& tw : desired) d.push_back(tw.angular().norm() > 0.0 ? tw.angular() : tw.linear());
  std::vector<Vec3> unique;
  for (Vec3 v : d) {
    if (v.norm() < 1e-12) continue;
    v.normalize();
    bool seen = false;
    for (const Vec3& u : unique) seen = seen || std::abs(u.dot(v)) > 1.0 - 1e-9;
    if (!seen) unique.push_back(v);
  }
  return unique;
}

std::vector<Seed> seedsFor(const std::vector<Vec3>& dirs, std::size_t wires) {
  std::vector<std::vector<double>> senses{std::vector<double>(wires, 1.0)};
  if (wires <= 3) {
    for (unsigned mask = 1; mask < (1u << wires); ++mask) {
      std::vector<double> s(wires);
      for (std::size_t k = 0; k < wires; ++k) s[k] = (mask >> k) & 1u ? -1.0 : 1.0;
      senses.push_back(s);
    }
  }
  std::vector<Seed> seeds;
  for (const double slide : {0.0, -0.5, 0.5})
    for (const Vec3& e3 : dirs)
      for (const Vec3& b : dirs) {
        const Vec3 e1raw = b - b.dot(e3) * e3;
        if (e1raw.norm() < 1e-6) continue;
        const Vec3 e1 = e1raw.normalized();
        Mat3 R;
        R << e1, e3.cross(e1), e3;
        for (const auto& s : senses) seeds.push_back({R, s, slide});
      }
  return seeds;
}

// The largest angle between a desired twist and the AFS, from Step 6's residual (each
// unit desired twist's part outside the AFS, six entries per twist).
double worstAngle(const Vector& residual) {
  double angle = 0.0;
  for (Eigen::Index k = 0; 6 * k < residual.size(); ++k) angle = std::max(angle, std::asin(std::min(1.0, residual.segment<6>(6 * k).norm())));
  return angle;
}

Mat3 randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n;
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

SynthesisCandidate evaluate(const LibraryEntry& entry, const Synthesis& syn, const SynthesisOptions& opt) {
  SynthesisCandidate c;
  c.pfsName = entry.name;
  c.dof = entry.dof;
  const FactType libType = classify(freedomSpaceOf(entry));
  c.constraintSpace = libType.constraintSummary;
  const int m = 6 - entry.dof;
  if (!entry.buildable) {
    c.status = SynthesisCandidate::Status::NotBuildable;
    c.notes.push_back("its constraint space (" + libType.constraintSummary + ") holds fewer than " + std::to_string(m) +
                      " independent pure-force lines, so wires or TCAs cannot build it");
    return c;
  }
  const Layout layout = layoutOf(entry, opt.extraConstraints);
  const double L = syn.lengthScale;
  Designer d{layout, opt, syn.center, L, Matrix(6, static_cast<Eigen::Index>(syn.desired.size())), basisMatrix(syn.afs, L)};
  for (std::size_t k = 0; k < syn.desired.size(); ++k) d.desiredUnit.col(static_cast<Eigen::Index>(k)) = scaled(syn.desired[k], L).normalized();

  const Vector zero = Vector::Zero(d.parameters());
  std::vector<Seed> seeds = seedsFor(alignmentDirections(syn.afsType, syn.desired), layout.lines.size());

  // Step 3: can the PFS be placed to complete the AFS? Complementing is an open condition,
  // so if any placement does, random ones do too; they also seed Step 6 when no aligned
  // placement complements.
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (int trial = 0; trial < 24; ++trial) {
    Seed s{randomRotation(rng), std::vector<double>(layout.lines.size(), 1.0), 0.0, Vec3::Zero()};
    s.offset = Vec3(uni(rng), uni(rng), uni(rng));
    seeds.push_back(s);
  }
  double bestComplement = 0.0;
  struct Scored {
    std::size_t seed;
    double cost;
  };
  std::vector<Scored> scored;
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    const Mechanism mech = d.build(seeds[k], zero);
    const double sigma = smallestSingularValue(d.pfsOf(mech), d.afsBasis);
    bestComplement = std::max(bestComplement, sigma);
    if (sigma < kOverlap) continue;
    scored.push_back({k, d.residual(seeds[k], zero).squaredNorm()});
  }
  c.notes.push_back("Step 4: its constraint space has " + std::to_string(m) + (m == 1 ? " independent wrench: " : " independent wrenches: ") + libType.constraintSummary);
  if (scored.empty()) {
    c.status = SynthesisCandidate::Status::NoComplement;
    c.complement = bestComplement;
    c.notes.push_back("Step 3 fails: wherever it is placed, it shares a twist with the AFS, so PFS + AFS never spans all six twists");
    return c;
  }
  // A lone active wire (or any load without a defined motion) cannot be tuned away.
  {
    std::string issue;
    d.achievedAfs(d.build(seeds[scored.front().seed], zero), &issue);
    if (!issue.empty()) {
      c.status = SynthesisCandidate::Status::CannotActuate;
      c.notes.push_back("Step 5 fails: " + issue);
      return c;
    }
  }
  std::stable_sort(scored.begin(), scored.end(), [](const Scored& a, const Scored& b) { return a.cost < b.cost; });

  // Step 6: tune from the most promising placements.
  const double goal = std::sin(opt.angleTolerance) * 0.01;
  double bestAngle = std::numeric_limits<double>::infinity(), bestTuning = 0.0;
  std::size_t bestSeed = scored.front().seed;
  Vector bestP = zero;
  std::vector<double> tried;
  for (const Scored& sc : scored) {
    if (tried.size() >= 10 || (tried.size() >= 4 && bestAngle <= opt.angleTolerance)) break;
    bool duplicate = false;
    for (double t : tried) duplicate = duplicate || std::abs(t - sc.cost) < 1e-12;
    if (duplicate) continue;
    tried.push_back(sc.cost);
    const Seed& seed = seeds[sc.seed];
    const Vector p = sc.cost <= goal * goal ? zero : levenbergMarquardt([&](const Vector& x) { return d.residual(seed, x); }, zero, goal, 150);
    const Vector r = d.residual(seed, p);
    const double angle = worstAngle(r);
    const double tuning = p.norm();
    if (angle < bestAngle - 1e-12 || (angle <= opt.angleTolerance && bestAngle <= opt.angleTolerance && tuning < bestTuning - 1e-9)) {
      bestAngle = angle, bestSeed = sc.seed, bestP = p, bestTuning = tuning;
    }
    if (bestAngle <= opt.angleTolerance && bestTuning < 1e-9) break;  // exact without tuning
  }

  // Types with shape parameters of their own (skew lines at some angle, screws of some
  // pitch) may need their lines moved off the library's; keep the result only if the
  // built PFS is still of this type.
  if (bestAngle > opt.angleTolerance) {
    Vector start = Vector::Zero(d.parameters(true));
    start.head(bestP.size()) = bestP;
    const Seed& seed = seeds[bestSeed];
    const Vector p = levenbergMarquardt([&](const Vector& x) { return d.residual(seed, x); }, start, goal, 200);
    const Vector r = d.residual(seed, p);
    const double angle = worstAngle(r);
    if (angle < bestAngle && classify(passiveFreedomSpace(d.build(seed, p))).name == entry.name) bestAngle = angle, bestP = p, bestTuning = p.norm();
  }
  c.mechanism = d.build(seeds[bestSeed], bestP);
  c.tuning = bestTuning;
  const Analysis a = analyze(c.mechanism);
  c.achievedPfs = a.pfsType.name;
  c.achievedAfs = a.afsType.name;
  const Matrix Q = d.achievedAfs(c.mechanism, nullptr, &c.conditioning);
  c.complement = smallestSingularValue(d.pfsOf(c.mechanism), Q.cols() == m ? Q : d.afsBasis);
  for (Eigen::Index k = 0; k < d.desiredUnit.cols(); ++k) {
    const Vec6 out = d.desiredUnit.col(k) - Q * (Q.transpose() * d.desiredUnit.col(k));
    c.motionAngles.push_back(std::asin(std::min(1.0, out.norm())));
  }
  c.residualAngle = *std::max_element(c.motionAngles.begin(), c.motionAngles.end());
  std::ostringstream why;
  why << "Step 3: placed so that PFS + AFS spans all six twists (smallest singular value " << std::setprecision(3) << c.complement << ")";
  c.notes.insert(c.notes.begin(), why.str());
  c.notes.push_back("Step 5: " + std::to_string(c.mechanism.constraints.size()) + " wires along its constraint lines" +
                    (opt.extraConstraints > 0 ? " (" + std::to_string(opt.extraConstraints) + " beyond m, for redundant actuation)" : ""));
  const bool sameType = a.pfsType.name == entry.name;
  if (!sameType) c.notes.push_back("the built system's PFS classifies as " + a.pfsType.name + ", not " + entry.name);
  if (c.residualAngle <= opt.angleTolerance && sameType) {
    c.status = SynthesisCandidate::Status::Viable;
    c.notes.push_back("Step 6: tuned; every desired motion lies in the AFS (" + a.afsType.name + ") to within " + degrees(c.residualAngle));
  } else {
    c.status = SynthesisCandidate::Status::NotReached;
    c.notes.push_back("Step 6: tuning leaves a desired motion " + degrees(c.residualAngle) + " outside the AFS (" + a.afsType.name + ")");
  }
  return c;
}

int statusOrder(SynthesisCandidate::Status s) { return static_cast<int>(s); }

}  // namespace

const char* statusName(SynthesisCandidate::Status s) {
  switch (s) {
    case SynthesisCandidate::Status::Viable: return "viable";
    case SynthesisCandidate::Status::NotReached: return "not reached";
    case SynthesisCandidate::Status::CannotActuate: return "cannot be actuated";
    case SynthesisCandidate::Status::NoComplement: return "does not complement the AFS";
    case SynthesisCandidate::Status::NotBuildable: return "not buildable";
  }
  return "?";
}

double angleToSpace(const std::vector<Twist>& desired, const FreedomSpace& space, double L) {
  const Matrix Q = basisMatrix(space, L);
  double worst = 0.0;
  for (const Twist& t : desired) {
    const Vec6 x = scaled(t, L).normalized();
    worst = std::max(worst, std::asin(std::min(1.0, (x - Q * (Q.transpose() * x)).norm())));
  }
  return worst;
}

Synthesis synthesize(const std::vector<Twist>& desired, const SynthesisOptions& opt) {
  if (desired.empty()) throw std::invalid_argument("synthesis needs at least one desired motion");
  if (!(opt.size > 0.0) || !std::isfinite(opt.size)) throw std::invalid_argument("the design size must be positive");
  if (!(opt.youngsModulus > 0.0) || !(opt.shearModulus > 0.0)) throw std::invalid_argument("the moduli E and G must be positive");
  if (!(opt.slenderness > 0.0) || opt.slenderness > 0.2) throw std::invalid_argument("the diameter/length ratio must lie in (0, 0.2]: the beam model needs slender legs");
  if (opt.extraConstraints < 0) throw std::invalid_argument("the number of extra constraints cannot be negative");
  for (std::size_t k = 0; k < desired.size(); ++k) {
    if (!desired[k].vector().allFinite()) throw std::invalid_argument("desired motion " + std::to_string(k + 1) + " is not finite");
    if (desired[k].vector().norm() == 0.0) throw std::invalid_argument("desired motion " + std::to_string(k + 1) + " is zero");
  }
  Synthesis syn;
  syn.desired = desired;
  syn.lengthScale = opt.size;
  syn.afs = spanOf(desired, opt.size);  // Step 2
  syn.afsType = classify(syn.afs);
  const int m = syn.m();
  if (syn.afsType.geometry.point) {
    syn.center = *syn.afsType.geometry.point;
  } else {
    Vec3 sum = Vec3::Zero();
    int count = 0;
    for (const Twist& t : desired)
      if (t.angular().norm() > 1e-12 * t.linear().norm() / opt.size) {
        sum += t.angular().cross(t.linear()) / t.angular().squaredNorm();  // the axis point nearest the origin
        ++count;
      }
    if (count) syn.center = sum / count;
  }
  for (const LibraryEntry& e : factLibrary())
    if (e.dof == 6 - m) syn.candidates.push_back(evaluate(e, syn, opt));
  std::stable_sort(syn.candidates.begin(), syn.candidates.end(), [](const SynthesisCandidate& a, const SynthesisCandidate& b) {
    if (a.status != b.status) return statusOrder(a.status) < statusOrder(b.status);
    if (a.viable()) {
      // The most promising: the one whose symmetry puts the AFS in place with the least
      // tuning, then the one whose wires drive the AFS most evenly.
      const double ta = std::round(a.tuning * 20.0), tb = std::round(b.tuning * 20.0);
      if (ta != tb) return ta < tb;
      return a.conditioning > b.conditioning;
    }
    return a.residualAngle < b.residualAngle;
  });
  if (!syn.best()) {
    // Say whether the library rules the request out, or only Step 6's search fell short:
    // the paper warns the steps are not guaranteed to find a design (Sec. 4).
    const SynthesisCandidate* nearest = nullptr;
    for (const SynthesisCandidate& c : syn.candidates)
      if (c.status == SynthesisCandidate::Status::NotReached && (!nearest || c.residualAngle < nearest->residualAngle)) nearest = &c;
    std::ostringstream s;
    s << "the AFS is " << syn.afsType.name << " (m = " << m << "), and of the " << syn.candidates.size() << " PFS types with n = " << 6 - m << ":";
    for (std::size_t k = 0; k < syn.candidates.size(); ++k) {
      const SynthesisCandidate& c = syn.candidates[k];
      s << (k ? ";" : "") << " " << c.pfsName << " " << statusName(c.status);
      if (c.status == SynthesisCandidate::Status::CannotActuate) s << " (" << c.notes.back() << ")";
      if (c.status == SynthesisCandidate::Status::NotReached) s << " (best " << degrees(c.residualAngle) << ")";
    }
    syn.impossible = nearest ? "no candidate was tuned to within " + degrees(opt.angleTolerance) + " of the desired motions (the nearest, " + nearest->pfsName +
                                   ", leaves " + degrees(nearest->residualAngle) + "); " + s.str()
                             : "no wire topology can produce these motions: " + s.str();
  }
  return syn;
}

}  // namespace fact
