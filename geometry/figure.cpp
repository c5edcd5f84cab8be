#include "geometry/figure.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "fact/fact_library.h"
#include "fact/rigid_transform.h"
#include "fact/screw.h"
#include "fact/tca.h"
#include "geometry/part_frames.h"
#include "geometry/tca_mesh.h"

namespace geometry {

using fact::Vec3;

Appearance style::motion(int k) {
  static constexpr unsigned char kOkabeIto[][3] = {{213, 94, 0}, {0, 158, 115}, {204, 121, 167}, {86, 180, 233}, {230, 159, 0}, {0, 114, 178}, {0, 0, 0}};
  const auto& c = kOkabeIto[static_cast<std::size_t>(std::max(k, 0)) % 7];
  const auto linear = [](unsigned char v) {  // the palette is sRGB; an Appearance is linear
    const double x = v / 255.0;
    return static_cast<float>(x <= 0.04045 ? x / 12.92 : std::pow((x + 0.055) / 1.055, 2.4));
  };
  return Appearance{linear(c[0]), linear(c[1]), linear(c[2]), 1.0f};
}

Appearance shadeColour(int k, int n) {
  // Blue, cyan, green, yellow, red: a rainbow that stays clear of the stage's grey.
  const float t = n > 1 ? static_cast<float>(k) / static_cast<float>(n - 1) : 0.0f;
  const float r = std::clamp(2.0f * t - 0.5f, 0.0f, 1.0f) * 0.9f + 0.05f;
  const float g = (t < 0.75f ? std::clamp(2.0f * t, 0.0f, 1.0f) : std::clamp(4.0f * (1.0f - t), 0.0f, 1.0f)) * 0.8f + 0.05f;
  const float b = std::clamp(1.0f - 2.0f * t, 0.0f, 1.0f) * 0.85f + 0.05f;
  return Appearance{r, g, b, 1.0f};
}

std::vector<Vec3> Figure::drawnPoints() const {
  std::vector<Vec3> points;
  for (const Part& p : parts)
    for (const Point3& q : p.mesh.positions) points.push_back(q.cast<double>());
  for (const Label& l : labels) points.push_back(l.anchor);
  return points;
}

void Figure::add(const std::string& name, TriangleMesh mesh, const Appearance& look) {
  if (!mesh.empty()) parts.push_back(Part{name, std::move(mesh), look});
}

bool clipLine(const Vec3& point, const Vec3& direction, const ExtentBox& box, Vec3& a, Vec3& b) {
  const Vec3 d = direction.normalized();
  double t0 = -INFINITY, t1 = INFINITY;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (point[k] < box.lower[k] || point[k] > box.upper[k]) return false;
      continue;
    }
    double ta = (box.lower[k] - point[k]) / d[k], tb = (box.upper[k] - point[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (!(t0 < t1)) return false;
  a = point + t0 * d;
  b = point + t1 * d;
  return true;
}

std::vector<Vec3> clipPlane(const Vec3& point, const Vec3& normal, const ExtentBox& box) {
  const Vec3 n = normal.normalized();
  std::vector<Vec3> hits;
  // Intersect the plane with the box's 12 edges.
  for (const auto& [a, b] : edgesOf(box)) {
    const double da = n.dot(a - point), db = n.dot(b - point);
    if ((da <= 0 && db >= 0) || (da >= 0 && db <= 0)) {
      if (std::abs(da - db) < 1e-15) continue;
      hits.push_back(a + (da / (da - db)) * (b - a));
    }
  }
  if (hits.size() < 3) return {};
  Vec3 c = Vec3::Zero();
  for (const Vec3& h : hits) c += h;
  c /= static_cast<double>(hits.size());
  const fact::Mat3 frame = fact::frameAroundAxis(n);
  std::sort(hits.begin(), hits.end(), [&](const Vec3& p, const Vec3& q) {
    return std::atan2((p - c).dot(frame.col(1)), (p - c).dot(frame.col(0))) < std::atan2((q - c).dot(frame.col(1)), (q - c).dot(frame.col(0)));
  });
  hits.erase(std::unique(hits.begin(), hits.end(), [](const Vec3& p, const Vec3& q) { return (p - q).norm() < 1e-12; }), hits.end());
  return hits.size() >= 3 ? hits : std::vector<Vec3>{};
}

namespace {

// A tube along a solved rod, `offset` (world axes at rest) carried by the rod's frames.
TriangleMesh rodTube(const std::vector<fact::RodNode>& nodes, const fact::Vec3& offset, double radius, int segments) {
  const fact::Vec3 local = nodes.front().frame.transpose() * offset;
  std::vector<fact::Vec3> centres;
  std::vector<fact::Mat3> sections;
  for (const fact::RodNode& n : nodes) {
    centres.push_back(n.position + n.frame * local);
    sections.push_back(n.frame);
  }
  return tube(centres, sections, radius, segments);
}

}  // namespace

namespace {

struct Sizes {
  double line, arrow, head, arrowLength;
};

Sizes sizesFor(const ExtentBox& box) {
  const double diag = box.size().norm();
  return {0.004 * diag, 0.004 * diag, 0.035 * diag, 0.22 * diag};
}

void addLine(Figure& fig, const std::string& name, const Vec3& p, const Vec3& d, const ExtentBox& box, double radius, const Appearance& look) {
  Vec3 a, b;
  if (clipLine(p, d, box, a, b)) fig.add(name, cylinder(a, b, radius, 12), look);
}

// A screw line: banded dark and light, so its pitch reads as a screw, not a rotation. The
// spaces' screws are green with light green bands (the paper's); a motion's, its own colour
// with white ones.
void addScrewLine(Figure& fig, const std::string& name, const Vec3& p, const Vec3& d, const ExtentBox& box, double radius,
                  const Appearance& dark = style::kScrew, const Appearance& light = style::kScrewStripe, const std::string& lightName = " (stripes)") {
  Vec3 a, b;
  if (!clipLine(p, d, box, a, b)) return;
  const int bands = 24;
  TriangleMesh darkBands, lightBands;
  for (int k = 0; k < bands; ++k) {
    const Vec3 s = a + (b - a) * (double(k) / bands), e = a + (b - a) * (double(k + 1) / bands);
    (k % 2 ? lightBands : darkBands).append(cylinder(s, e, radius * 1.05, 12));
  }
  fig.add(name, std::move(darkBands), dark);
  fig.add(name + lightName, std::move(lightBands), light);
}

void addArrow(Figure& fig, const std::string& name, const Vec3& from, const Vec3& dir, const Sizes& s, const Appearance& look) {
  fig.add(name, arrow(from, from + dir.normalized() * s.arrowLength, s.arrow, s.head), look);
}

// A line drawn in dashes, so that it reads as measured in a grey-scale print too.
void addDashedLine(Figure& fig, const std::string& name, const Vec3& p, const Vec3& d, const ExtentBox& box, double radius, const Appearance& look) {
  Vec3 a, b;
  if (!clipLine(p, d, box, a, b)) return;
  const double dash = 0.03 * box.size().norm(), period = 1.6 * dash, length = (b - a).norm();
  if (length <= 0) return;
  TriangleMesh dashes;
  for (double t = 0; t < length; t += period) dashes.append(cylinder(a + (b - a) * (t / length), a + (b - a) * (std::min(t + dash, length) / length), radius, 12));
  fig.add(name, std::move(dashes), look);
}

// A motion's axis in its own colour: a line (dashed when measured), banded for a screw of
// non-zero pitch, or an arrow for a translation.
void addMotionAxis(Figure& fig, const std::string& name, const fact::Twist& t, const ExtentBox& box, const Sizes& s, double scale, const Appearance& look,
                   bool measured) {
  const fact::ScrewParameters sp = fact::decompose(t, scale, 1e-6);  // drawings: round-off rotations read as translations
  if (sp.kind == fact::ScrewParameters::Kind::Translation) {
    addArrow(fig, name, box.center(), sp.direction, s, look);
  } else if (sp.kind == fact::ScrewParameters::Kind::Screw) {
    if (measured) {
      addDashedLine(fig, name, sp.point, sp.direction, box, s.line, look);
    } else if (std::abs(sp.pitch) <= 1e-9 * scale) {
      addLine(fig, name, sp.point, sp.direction, box, s.line, look);
    } else {
      addScrewLine(fig, name, sp.point, sp.direction, box, s.line, look, Appearance{0.9f, 0.9f, 0.9f, 1.0f}, " (bands)");
    }
  }
}

// A basis twist on its own: its axis line, or an arrow for a translation.
void addTwist(Figure& fig, const std::string& name, const fact::Twist& t, const ExtentBox& box, const Sizes& s, double scale,
              const Appearance& rotationLook, bool measured) {
  const fact::ScrewParameters sp = fact::decompose(t, scale, 1e-6);  // drawings: round-off rotations read as translations
  if (sp.kind == fact::ScrewParameters::Kind::Translation) {
    addArrow(fig, name, box.center(), sp.direction, s, style::kTranslation);
  } else if (sp.kind == fact::ScrewParameters::Kind::Screw) {
    if (measured || std::abs(sp.pitch) <= 1e-9 * scale)
      addLine(fig, name, sp.point, sp.direction, box, s.line, rotationLook);
    else
      addScrewLine(fig, name, sp.point, sp.direction, box, s.line);
  }
}

// A family of twists drawn the way the paper draws it, from its FACT type.
void addSpace(Figure& fig, const std::string& label, const fact::FreedomSpace& space, const fact::FactType& type, const ExtentBox& box,
              const Sizes& s, bool planeSheet) {
  const auto& g = type.geometry;
  const int t = type.translations, r = type.rotationDirections;
  const bool lines = type.freePitchDirections == 0 &&
                     std::all_of(type.principalPitches.begin(), type.principalPitches.end(), [](double p) { return p == 0.0; });
  const Vec3 c = box.center();
  const double span = 0.35 * box.size().maxCoeff();
  bool drewRotations = false;

  if (type.dof == 0 || type.dof == 6) return;  // empty box / everything: drawn by the caption, not by lines
  if (lines && r == 1 && g.lineDirection) {
    const Vec3 d = *g.lineDirection;
    if (t == 0 && g.point) {
      addLine(fig, label + " rotation line", *g.point, d, box, s.line, style::kRotation);
    } else if (t == 1 && g.point && g.planeNormal) {
      const Vec3 across = d.cross(*g.planeNormal).normalized();
      for (int k = -2; k <= 2; ++k) addLine(fig, label + " rotation line", *g.point + across * (k * span / 2), d, box, s.line, style::kRotation);
      if (planeSheet) fig.add(label + " plane", polygon(clipPlane(*g.point, *g.planeNormal, box)), style::kAfsPlane);
    } else if (t == 2) {  // a box of parallel lines: a lattice, and the box outline
      for (const auto& [e0, e1] : edgesOf(box)) fig.add(label + " box outline", cylinder(e0, e1, 0.4 * s.line, 8), style::kOutline);
      const fact::Mat3 frame = fact::frameAroundAxis(d);
      for (int i = -1; i <= 1; ++i)
        for (int j = -1; j <= 1; ++j)
          addLine(fig, label + " rotation line", c + frame.col(0) * (i * span) + frame.col(1) * (j * span), d, box, s.line, style::kRotation);
    }
    drewRotations = true;
  } else if (lines && r == 2 && g.point && g.planeNormal) {
    const fact::Mat3 frame = fact::frameAroundAxis(*g.planeNormal);
    if (t == 1 && g.lineDirection) {
      // Parallel lines filling the plane, and (screws of every pitch) the axis along the
      // translation through the point.
      const Vec3 d = *g.lineDirection, across = d.cross(*g.planeNormal).normalized();
      for (int k = -2; k <= 2; ++k) addLine(fig, label + " rotation line", *g.point + across * (k * span / 2), d, box, s.line, style::kRotation);
      if (type.parallelTranslations > 0) addLine(fig, label + " rotation line", *g.point, *g.planeNormal, box, s.line, style::kRotation);
    } else if (t == 1) {
      // Every line of the plane: a grid of two parallel families and the two diagonals.
      for (int k = -1; k <= 1; ++k) {
        addLine(fig, label + " rotation line", *g.point + frame.col(1) * (k * span), frame.col(0), box, s.line, style::kRotation);
        addLine(fig, label + " rotation line", *g.point + frame.col(0) * (k * span), frame.col(1), box, s.line, style::kRotation);
      }
      addLine(fig, label + " rotation line", *g.point, frame.col(0) + frame.col(1), box, s.line, style::kRotation);
      addLine(fig, label + " rotation line", *g.point, frame.col(0) - frame.col(1), box, s.line, style::kRotation);
    } else {
      // A flat pencil: lines through the point, fanned in the plane.
      for (int k = 0; k < 6; ++k) {
        const double ang = M_PI * k / 6;
        addLine(fig, label + " rotation line", *g.point, std::cos(ang) * frame.col(0) + std::sin(ang) * frame.col(1), box, s.line, style::kRotation);
      }
    }
    if (planeSheet || t == 1) fig.add(label + " plane", polygon(clipPlane(*g.point, *g.planeNormal, box)), style::kAfsPlane);
    drewRotations = true;
  } else if (lines && r == 3 && t == 0 && g.point) {
    const std::vector<Vec3> dirs{Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ(), Vec3(1, 1, 1), Vec3(1, -1, 1), Vec3(-1, 1, 1), Vec3(1, 1, -1)};
    for (const Vec3& d : dirs) addLine(fig, label + " rotation line", *g.point, d, box, s.line, style::kRotation);
    drewRotations = true;
  }

  // Translations: an arrow per direction, or a fan of them for a disk.
  const Vec3 origin = (g.point && drewRotations) ? Vec3(*g.point) : c;
  if (t == 2 && g.translationDirections.size() == 2) {
    for (int k = 0; k < 6; ++k) {
      const double ang = 2 * M_PI * k / 6;
      addArrow(fig, label + " translation", c, std::cos(ang) * g.translationDirections[0] + std::sin(ang) * g.translationDirections[1], s, style::kTranslation);
    }
  } else if (drewRotations || r == 0) {
    for (const Vec3& d : g.translationDirections) addArrow(fig, label + " translation", origin, d, s, style::kTranslation);
  }
  if (!drewRotations && r > 0) {
    // No drawing of its own: its principal screws (red when pure rotations, green striped
    // otherwise) and, for rotation directions that come with a translation along them,
    // a striped line through the middle (screws of every pitch).
    for (std::size_t k = 0; k < g.principalScrews.size(); ++k) {
      const auto& ps = g.principalScrews[k];
      if (ps.pitch == 0.0)
        addLine(fig, label + " rotation line (principal)", ps.point, ps.direction, box, s.line, style::kRotation);
      else
        addScrewLine(fig, label + " screw line (principal)", ps.point, ps.direction, box, s.line);
    }
    for (const Vec3& d : g.rotationDirections) {
      const bool fixedPitch = std::any_of(g.principalScrews.begin(), g.principalScrews.end(), [&](const auto& ps) { return std::abs(ps.direction.dot(d)) > 0.999; });
      const bool alongTranslation = std::any_of(g.translationDirections.begin(), g.translationDirections.end(), [&](const Vec3& tr) { return std::abs(tr.dot(d)) > 0.999; });
      if (!fixedPitch && alongTranslation) addScrewLine(fig, label + " screw line (every pitch)", c, d, box, s.line);
    }
    if (g.principalScrews.empty())
      for (std::size_t k = 0; k < space.basis.size(); ++k)
        addTwist(fig, label + " twist " + std::to_string(k + 1), space.basis[k], box, s, space.lengthScale, style::kRotation, false);
  }
}

// "T" + subscript digits, e.g. T₁₂ (U+2080..U+2089 in UTF-8).
std::string subscripted(const std::string& base, std::size_t n) {
  std::string digits = std::to_string(n), out = base;
  for (char d : digits) out += std::string("\xE2\x82") + static_cast<char>(0x80 + (d - '0'));
  return out;
}

bool anyPart(const Figure& f, const std::string& piece) {
  return std::any_of(f.parts.begin(), f.parts.end(), [&](const Part& p) { return p.name.find(piece) != std::string::npos; });
}



// A motion too small to be anything but round-off (an animation's first frame at 0 psi,
// solved to 1e-17 m): it has no axis, and drawing one would draw noise as an arrow.
bool noMotion(const fact::Twist& t, double scale) { return t.angular().norm() * scale + t.linear().norm() <= 1e-12 * scale; }

// The colour key: one entry per kind of part the figure shows.
void addLegend(Figure& fig, const std::vector<ShownMotion>& motions, double scale) {
  // The spaces' lines and arrows (the motions' axes are keyed by their marks below).
  const auto spaceShows = [&](const Appearance& look, const std::string& piece) {
    return std::any_of(fig.parts.begin(), fig.parts.end(), [&](const Part& p) {
      const bool space = p.name.rfind("PFS ", 0) == 0 || p.name.rfind("AFS ", 0) == 0;
      return space && p.name.find(piece) != std::string::npos && p.look.r == look.r && p.look.g == look.g && p.look.b == look.b;
    });
  };
  if (spaceShows(style::kRotation, "")) fig.legend.push_back({"rotation lines", style::kRotation, Swatch::kSolid, ""});
  if (spaceShows(style::kTranslation, "")) fig.legend.push_back({"translations", style::kTranslation, Swatch::kSolid, ""});
  if (spaceShows(style::kScrewStripe, "(stripes)")) fig.legend.push_back({"screw lines", style::kScrew, Swatch::kStriped, ""});
  if (anyPart(fig, "constraint line")) fig.legend.push_back({"constraint lines", style::kConstraint, Swatch::kSolid, ""});
  if (anyPart(fig, "AFS plane")) fig.legend.push_back({"AFS plane", style::kAfsPlane, Swatch::kPlane, ""});
  for (std::size_t k = 0; k < motions.size(); ++k) {
    if (motions[k].axis && noMotion(motions[k].twist, scale) && !motions[k].keyedWhenStill) continue;
    if (!motions[k].axis) {
      Appearance ghost = style::kStage;
      ghost.opacity = 0.45f;
      fig.legend.push_back({motions[k].name, ghost, Swatch::kSolid, ""});
      continue;
    }
    fig.legend.push_back({motions[k].name, style::motion(static_cast<int>(k)), Swatch::kMark, subscripted("T", k + 1)});
  }
}

// The workspace: its hull as a translucent sheet, the samples as dots, one part per shade
// (so that a shade is one material in a glTF file, and the key names it once).
void addWorkspace(Figure& fig, const WorkspaceDrawing& w, double line) {
  if (!w.hull.empty()) {
    const Appearance sheet{0.30f, 0.55f, 0.90f, 0.22f};
    fig.add(w.hullName, w.hull, sheet);
    fig.legend.push_back({w.hullName, sheet, Swatch::kPlane, ""});
  }
  const double r = 1.2 * line;
  for (int k = -1; k < static_cast<int>(w.shades.size()); ++k) {
    TriangleMesh dots;
    for (std::size_t i = 0; i < w.samples.size(); ++i)
      if ((i < w.shade.size() ? w.shade[i] : -1) == k) dots.append(box(w.samples[i] - Vec3::Constant(r), w.samples[i] + Vec3::Constant(r)));
    if (dots.empty()) continue;
    const Appearance look = k < 0 ? Appearance{0.55f, 0.55f, 0.55f} : w.shades[static_cast<std::size_t>(k)].second;
    const std::string name = k < 0 ? w.unshadedName : w.shades[static_cast<std::size_t>(k)].first;
    fig.add("workspace samples: " + name, std::move(dots), look);
    if (!name.empty()) fig.legend.push_back({name, look, Swatch::kSolid, ""});
  }
}

// The plate the stage or the ground forms through a set of attachment points.
// A plate only where the points lie in one plane across `outward` and every leg arrives
// from the inner side (the paper's robots); otherwise a disc through scattered points
// would hide the legs, and each leg end gets a small pad of its own, across the leg.
TriangleMesh plate(const std::vector<Vec3>& points, const std::vector<Vec3>& arriving, const Vec3& outward, double margin, double thickness, double pad) {
  Vec3 c = Vec3::Zero();
  for (const Vec3& p : points) c += p;
  c /= static_cast<double>(points.size());
  const Vec3 n = outward.normalized();
  bool flat = true;
  for (std::size_t k = 0; k < points.size(); ++k)
    flat = flat && std::abs((points[k] - c).dot(n)) <= 0.5 * thickness && arriving[k].normalized().dot(n) > 0.5;
  if (!flat) {
    TriangleMesh pads;
    for (std::size_t k = 0; k < points.size(); ++k) {
      const Vec3 d = arriving[k].normalized();
      pads.append(disk(points[k] + d * (0.5 * thickness), d, pad, thickness, 32));
    }
    return pads;
  }
  double radius = margin;
  for (const Vec3& p : points) radius = std::max(radius, (p - c).norm() + margin);
  return disk(c + n * (0.5 * thickness), n, radius, thickness, 64);
}

Vec3 meanAxis(const fact::Mechanism& m) {
  Vec3 a = Vec3::Zero();
  for (const auto& c : m.constraints) a += c.axis();
  return a.norm() > 1e-9 ? Vec3(a.normalized()) : Vec3::UnitZ();
}

}  // namespace

Figure drawFigure(const fact::Mechanism& m, const fact::Analysis& a, const DrawOptions& o, const ExtentBox& extent) {
  Figure fig;
  fig.extent = extent;
  const Sizes s = sizesFor(extent);
  const double scale = a.lengthScale;
  const Vec3 up = meanAxis(m);
  const double thickness = 0.03 * extent.size().maxCoeff();

  std::vector<Vec3> stagePts, groundPts, intoStage, intoGround;
  for (const auto& c : m.constraints) {
    stagePts.push_back(c.stageEnd);
    groundPts.push_back(c.groundEnd);
    intoStage.push_back(c.stageEnd - c.groundEnd);
    intoGround.push_back(c.groundEnd - c.stageEnd);
  }
  const double pad = 0.05 * extent.size().maxCoeff();
  TriangleMesh stage = o.stageMesh;
  if (stage.empty() && !m.constraints.empty()) stage = plate(stagePts, intoStage, up, 0.06 * extent.size().maxCoeff(), thickness, pad);
  // An animated frame: the stage where the motion takes it (exponential map).
  fact::RigidTransform moved;
  if (o.stageMotion) {
    moved = fact::exp(*o.stageMotion * o.exaggeration);
    for (auto& p : stage.positions) p = moved.applyToPoint(p.cast<double>()).cast<float>();
  }

  if (o.mechanism && !m.constraints.empty()) {
    fig.add("ground", o.groundMesh.empty() ? plate(groundPts, intoGround, -up, 0.09 * extent.size().maxCoeff(), thickness, pad) : o.groundMesh, style::kGround);
    fig.add("stage", stage, style::kStage);
    for (std::size_t i = 0; i < m.constraints.size(); ++i) {
      const auto& c = m.constraints[i];
      Appearance look = c.kind == fact::ConstraintKind::Tca ? style::kTca : style::kWire;
      if (i < o.legHeat.size() && o.legHeat[i] > 0.0) {  // pressurised: toward red
        const float h = static_cast<float>(std::clamp(o.legHeat[i], 0.0, 1.0));
        look.r += (0.85f - look.r) * h, look.g += (0.15f - look.g) * h, look.b += (0.10f - look.b) * h;
      }
      if (o.stageMotion) {  // legs bend with the beam shape functions that meet the moved stage
        const double d = 4.0 * std::sqrt(c.section.EI1 / c.section.EA);
        const Vec3 tipMove = moved.applyToPoint(c.stageEnd) - c.stageEnd;
        const Vec3 tipTurn = fact::rotationLog(moved.rotation());
        // ...or, solved as rods, along their own centre lines, offsets carried by their frames.
        const std::vector<fact::RodNode>* shape = i < o.legShapes.size() && !o.legShapes[i].empty() ? &o.legShapes[i] : nullptr;
        const auto legTube = [&](const Vec3& offset, double radius, int segments) {
          if (!shape) return bentTube(c.groundEnd + offset, c.stageEnd + offset, radius, tipMove, tipTurn, 24, segments);
          return rodTube(*shape, offset, radius, segments);
        };
        // An imported leg: carried along the same centre line.
        const TriangleMesh* imported = i < o.legMeshes.size() && !o.legMeshes[i].empty() ? &o.legMeshes[i] : nullptr;
        const auto legSolid = [&](double radius) {
          if (!imported) return legTube(Vec3::Zero(), radius, 20);
          return bentAlong(*imported, c, shape ? *shape : beamCentreLine(c.groundEnd, c.stageEnd, tipMove, tipTurn, 24));
        };
        const bool chambers = i < o.chamberHeat.size() && o.chamberHeat[i] && i < o.chamberLayouts.size() && o.chamberLayouts[i];
        if (chambers) {
          // The chambers, each tinted by its own pressure, seen through a translucent wall.
          const ChamberLayout& lay = *o.chamberLayouts[i];
          const fact::Mat3 frame = fact::chamberFrame(c.axis());
          for (int k = 0; k < 3; ++k) {
            const double ang = lay.phase + 2.0 * M_PI * k / 3.0;
            const Vec3 off = lay.radialOffset * (std::cos(ang) * frame.col(0) + std::sin(ang) * frame.col(1));
            const float h = static_cast<float>(std::clamp((*o.chamberHeat[i])[static_cast<std::size_t>(k)], 0.0, 1.0));
            const Appearance cl{0.95f + (0.85f - 0.95f) * h, 0.92f + (0.12f - 0.92f) * h, 0.85f + (0.08f - 0.85f) * h, 1.0f};
            fig.add(c.name + " chamber " + std::to_string(k + 1), legTube(off, 0.5 * lay.diameter, 12), cl);
          }
          look = style::kTca;
          look.opacity = 0.35f;
        }
        fig.add(c.name, legSolid(std::max(0.5 * d, 1.5 * s.line)), look);
        continue;
      }
      if (i < o.legMeshes.size() && !o.legMeshes[i].empty()) {
        const bool cut = o.cutaway && c.kind == fact::ConstraintKind::Tca;  // its own chambers show, as a generated TCA's
        fig.add(c.name, cut ? cutAway(o.legMeshes[i], c.groundEnd, c.stageEnd, o.viewer) : o.legMeshes[i], look);
        continue;
      }
      // A round section has EI / EA = d^2 / 16; draw legs at their diameter, never thinner
      // than a visible line.
      const double d = 4.0 * std::sqrt(c.section.EI1 / c.section.EA);
      const double radius = std::max(0.5 * d, 1.5 * s.line);
      if (c.kind == fact::ConstraintKind::Tca) {  // a TCA shows its three chambers
        const ChamberLayout layout = i < o.chamberLayouts.size() && o.chamberLayouts[i] ? *o.chamberLayouts[i] : ChamberLayout::proportional(2.0 * radius);
        fig.add(c.name, tcaMesh(c.groundEnd, c.stageEnd, 2.0 * radius, layout, o.cutaway, o.viewer), look);
        continue;
      }
      fig.add(c.name, cylinder(c.groundEnd, c.stageEnd, radius, 24), look);
    }
  }
  if (o.constraintSpace) {
    // The legs' own constraint lines, labelled, and beside them a spread of other lines of
    // the same constraint space (as the paper draws a constraint space: all its lines).
    std::vector<std::pair<Vec3, Vec3>> shown;  // clipped segments
    for (std::size_t i = 0; i < m.constraints.size(); ++i) {
      const auto& c = m.constraints[i];
      addLine(fig, c.name + " constraint line", c.stageEnd, c.axis(), extent, 0.8 * s.line, style::kConstraint);
      Vec3 lo, hi;
      if (clipLine(c.stageEnd, c.axis(), extent, lo, hi)) {
        fig.labels.push_back({subscripted("W", i + 1), hi, style::kConstraint});
        shown.push_back({lo, hi});
      }
    }
    const double size = extent.size().norm();
    const auto distance = [&](const std::pair<Vec3, Vec3>& p, const std::pair<Vec3, Vec3>& q) {
      const Vec3 dp = (p.second - p.first).normalized(), dq = (q.second - q.first).normalized();
      return (0.5 * (p.first + p.second) - 0.5 * (q.first + q.second)).norm() + size * dp.cross(dq).norm();
    };
    std::vector<std::pair<Vec3, Vec3>> pool;
    for (const fact::ConstraintLine& l : fact::linesIn(a.constraintSpace, 96)) {
      Vec3 lo, hi;
      if (clipLine(l.point, l.direction, extent, lo, hi) && (hi - lo).norm() > 0.3 * size) pool.push_back({lo, hi});
    }
    Appearance faint = style::kConstraint;
    faint.opacity = 0.45f;
    for (int added = 0; added < 8 && !pool.empty(); ++added) {  // farthest-point choice: an even spread
      std::size_t best = 0;
      double bestGap = -1.0;
      for (std::size_t k = 0; k < pool.size(); ++k) {
        double gap = std::numeric_limits<double>::infinity();
        for (const auto& sh : shown) gap = std::min(gap, distance(pool[k], sh));
        if (gap > bestGap) bestGap = gap, best = k;
      }
      if (bestGap < 0.08 * size) break;  // the space holds no line far from those drawn
      const auto seg = pool[best];
      addLine(fig, "constraint space line", seg.first, seg.second - seg.first, extent, 0.45 * s.line, faint);
      shown.push_back(seg);
      pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(best));
    }
  }
  if (o.freedomSpace) addSpace(fig, "PFS", a.pfs, a.pfsType, extent, s, false);
  if (o.afs) {
    addSpace(fig, "AFS", a.afs.span, a.afsType, extent, s, true);
    const Vec3 at = a.afsType.geometry.point ? Vec3(*a.afsType.geometry.point) : extent.center();
    fig.labels.push_back({"AFS", Vec3(extent.lower.x() + 0.1 * extent.size().x(), extent.lower.y() + 0.1 * extent.size().y(), at.z()), style::kRotation});
  }

  std::vector<std::string> axisOutside;  // marks of motions whose axis misses the figure's box
  for (std::size_t k = 0; k < o.motions.size(); ++k) {
    const ShownMotion& mo = o.motions[k];
    // Nothing to draw; its mark T_k (and colour) stay reserved, so that the others keep theirs.
    if (mo.axis && noMotion(mo.twist, scale)) continue;
    if (mo.axis) {
      const Appearance look = style::motion(static_cast<int>(k));
      addMotionAxis(fig, mo.name + " axis", mo.twist, extent, s, scale, look, mo.measured);
      const Appearance labelLook = look;
      const fact::ScrewParameters sp = fact::decompose(mo.twist, scale, 1e-6);  // as addTwist draws it
      Vec3 lo, hi;
      if (sp.isScrew() && clipLine(sp.point, sp.direction, extent, lo, hi))
        fig.labels.push_back({subscripted("T", k + 1), hi, labelLook});  // the layout keeps labels of one point apart
      else if (sp.isScrew())
        axisOutside.push_back(subscripted("T", k + 1));
    }
    if (!stage.empty() && mo.ghost) {
      // The stage moved by the motion (exponential map), exaggerated for small motions.
      const fact::RigidTransform X = fact::exp(mo.twist * o.exaggeration);
      TriangleMesh ghostStage = stage;
      // Grown by 1 % about its centre: a motion that keeps the stage in its own plane (a
      // rotation about its normal) would otherwise leave two faces at one depth, which
      // render as speckle.
      Vec3 centre = Vec3::Zero();
      for (const auto& p : stage.positions) centre += p.cast<double>();
      centre /= std::max<double>(1.0, double(stage.positions.size()));
      for (auto& p : ghostStage.positions) p = X.applyToPoint(centre + 1.01 * (p.cast<double>() - centre)).cast<float>();
      Appearance ghost = style::kStage;
      ghost.opacity = 0.45f;
      fig.add(mo.name + " moved stage", std::move(ghostStage), ghost);
      for (std::size_t i = 0; i < mo.legShapes.size() && i < m.constraints.size(); ++i) {
        if (mo.legShapes[i].empty()) continue;
        const auto& c = m.constraints[i];
        const double radius = std::max(0.5 * 4.0 * std::sqrt(c.section.EI1 / c.section.EA), 1.5 * s.line);
        Appearance leg = c.kind == fact::ConstraintKind::Tca ? style::kTca : style::kWire;
        leg.opacity = 0.45f;
        const bool imported = i < o.legMeshes.size() && !o.legMeshes[i].empty();
        fig.add(mo.name + " " + c.name + " solved shape", imported ? bentAlong(o.legMeshes[i], c, mo.legShapes[i]) : rodTube(mo.legShapes[i], Vec3::Zero(), radius, 16), leg);
      }
    }
  }
  // One solved large-deflection pose, drawn as it is (not exaggerated): the pose reached is
  // the figure's subject, so it is drawn solid and the rest pose is the faint ghost under it.
  const auto solved = [&](const ShownMotion& mo) { return mo.ghost && !mo.legShapes.empty() && !noMotion(mo.twist, scale); };
  if (!o.stageMotion && o.exaggeration == 1.0 && std::count_if(o.motions.begin(), o.motions.end(), solved) == 1) {
    const ShownMotion& mo = *std::find_if(o.motions.begin(), o.motions.end(), solved);
    std::set<std::string> rest{"stage"};
    for (const auto& c : m.constraints) {
      rest.insert(c.name);
      for (int k = 1; k <= 3; ++k) rest.insert(c.name + " chamber " + std::to_string(k));
    }
    for (Part& p : fig.parts) {
      if (rest.count(p.name)) p.look.opacity = std::min(p.look.opacity, 0.25f);
      if (p.name == mo.name + " moved stage") p.look = style::kStage;
      for (const auto& c : m.constraints)
        if (p.name == mo.name + " " + c.name + " solved shape") p.look = c.kind == fact::ConstraintKind::Tca ? style::kTca : style::kWire;
    }
  }
  for (std::size_t k = 0; k < o.markers.size(); ++k) fig.add("marker " + std::to_string(k + 1), sphere(o.markers[k], 2.5 * s.line, 16), style::kTranslation);
  if (o.workspace) addWorkspace(fig, *o.workspace, s.line);
  for (const Label& l : o.labels) fig.labels.push_back(l);
  addLegend(fig, o.motions, scale);
  if (!o.axisFamily.empty()) {
    // Thin and faint, so that where many samples agree the family reads dark and the
    // nominal axis, drawn solid, stays in front of it.
    Appearance faint = style::kRotation;
    faint.opacity = 0.18f;
    for (std::size_t k = 0; k < o.axisFamily.size(); ++k)
      addLine(fig, o.axisFamilyName + " " + std::to_string(k + 1), o.axisFamily[k].first, o.axisFamily[k].second, extent, 0.5 * s.line, faint);
    fig.legend.push_back({o.axisFamilyName, faint, Swatch::kSolid, ""});
  }
  // An axis far from the robot draws nothing: the key says so rather than leave it unsaid.
  for (LegendEntry& e : fig.legend)
    if (e.swatch == Swatch::kMark && std::find(axisOutside.begin(), axisOutside.end(), e.mark) != axisOutside.end()) e.text += " (its axis lies outside the figure)";
  // The PFS's type names the whole drawing of it: a heading of the key, not a label at a point.
  if (o.freedomSpace) fig.legend.insert(fig.legend.begin(), LegendEntry{"PFS: " + a.pfsType.name, style::kRotation, Swatch::kNone, ""});
  return fig;
}

}  // namespace geometry
