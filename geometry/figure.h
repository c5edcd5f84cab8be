#pragma once
// A figure: the mechanism and its spaces as tagged triangle meshes, drawn in the paper's
// colour conventions (rotation lines red, translations black, screws green, constraint
// lines blue, the AFS plane translucent red, measured twists in shades of blue-green).
//
// geometry/ turns the model into shapes (meshes, figures) and reads mesh files.
// May include: fact

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "fact/analysis.h"
#include "fact/rod.h"
#include "geometry/extent.h"
#include "geometry/mesh.h"
#include "geometry/tca_mesh.h"

namespace geometry {

/// Surface colour (linear RGB) and opacity.
struct Appearance {
  float r = 0.8f, g = 0.8f, b = 0.8f;
  float opacity = 1.0f;
};

namespace style {
inline constexpr Appearance kRotation{0.75f, 0.04f, 0.03f};
inline constexpr Appearance kTranslation{0.03f, 0.03f, 0.03f};
inline constexpr Appearance kScrew{0.05f, 0.50f, 0.10f};
inline constexpr Appearance kScrewStripe{0.80f, 0.95f, 0.80f};
inline constexpr Appearance kConstraint{0.05f, 0.20f, 0.80f};
inline constexpr Appearance kAfsPlane{0.85f, 0.10f, 0.08f, 0.28f};
inline constexpr Appearance kStage{0.62f, 0.64f, 0.68f};
inline constexpr Appearance kGround{0.35f, 0.36f, 0.38f};
inline constexpr Appearance kWire{0.72f, 0.72f, 0.75f};
inline constexpr Appearance kTca{0.93f, 0.86f, 0.70f, 0.85f};
inline constexpr Appearance kOutline{0.25f, 0.25f, 0.25f};
/// The colour of a figure's k-th motion (from 0; T_{k+1}), predicted or measured: Okabe and
/// Ito's qualitative palette, which colour-blind readers tell apart (vermillion, bluish
/// green, reddish purple, sky blue, orange, blue, black; its yellow is too faint on white).
Appearance motion(int k);
}  // namespace style

/// Text placed next to a point of the figure (T1 beside a twist axis, W1 beside a
/// constraint line, "AFS" beside the plane).
struct Label {
  std::string text;
  fact::Vec3 anchor;
  Appearance look;
};

/// How a key entry shows what it stands for: a filled square, a striped one (a screw's
/// axis is drawn striped), a translucent outlined square (a plane), the label that marks
/// the item in the figure (T₁ in its colour), or no swatch (a heading such as the PFS type).
enum class Swatch { kSolid, kStriped, kPlane, kMark, kNone };

/// One line of the colour key.
struct LegendEntry {
  std::string text;
  Appearance look;
  Swatch swatch = Swatch::kSolid;
  std::string mark;  ///< kMark: the label drawn as the swatch
};

struct Part {
  std::string name;  ///< what it shows, e.g. "leg1", "PFS rotation line"
  TriangleMesh mesh;
  Appearance look;
};

struct Figure {
  std::vector<Part> parts;
  std::vector<Label> labels;
  std::vector<LegendEntry> legend;
  ExtentBox extent;
  void add(const std::string& name, TriangleMesh mesh, const Appearance& look);
  /// What a camera must keep in view: every vertex of every part and every label's anchor.
  std::vector<fact::Vec3> drawnPoints() const;
};

/// A motion to show: the stage moved by `twist` (scaled by `exaggeration`) and its axis.
struct ShownMotion {
  std::string name;
  fact::Twist twist;
  bool measured = false;
  bool ghost = true;  ///< also draw a translucent copy of the stage where the motion takes it
  /// A solved large-deflection motion: each leg's centre line and frames (by constraint
  /// index), drawn translucent beside the ghost stage. Empty: a small motion, no legs.
  std::vector<std::vector<fact::RodNode>> legShapes;
  /// Its axis and mark T_k drawn and keyed; false: only the ghost stage and legs, keyed by
  /// its name (a pose, not a motion: the extremes of a workspace).
  bool axis = true;
  /// Keyed even while it is no motion (an animation's first frame), so that an animation's
  /// key is the same in every frame.
  bool keyedWhenStill = false;
};

/// A workspace (`factstudio workspace`): the reached positions' hull, translucent, and the
/// samples as dots shaded by a per-sample value with a key entry per shade (a colour bar).
struct WorkspaceDrawing {
  TriangleMesh hull;  ///< world coordinates (SI); empty: the samples span no solid
  std::string hullName = "workspace (convex hull)";
  std::vector<fact::Vec3> samples;
  std::vector<int> shade;  ///< per sample: index into `shades`, or -1 (drawn grey: no value)
  std::vector<std::pair<std::string, Appearance>> shades;  ///< key text and colour, low to high
  std::string unshadedName;  ///< the key entry for samples without a value ("" : none)
};

/// Colour k of n of the workspace's shades: blue (best) through green and yellow to red.
Appearance shadeColour(int k, int n);

struct DrawOptions {
  /// Imported meshes that replace the generated stage, ground and legs (empty: generate),
  /// in world coordinates with the robot at rest. A leg mesh bends with its leg's centre
  /// line when the stage moves (part_frames.h), and a TCA's is cut away as a generated one.
  TriangleMesh stageMesh, groundMesh;
  std::vector<TriangleMesh> legMeshes;  ///< by constraint index
  /// Chamber layouts of TCAs (by constraint index; missing: proportioned to the diameter).
  std::vector<std::optional<ChamberLayout>> chamberLayouts;
  bool mechanism = true;
  bool cutaway = false;  ///< cut a quarter out of each TCA so its chambers show...
  fact::Vec3 viewer = fact::Vec3(1e3, -1e3, 1e3);  ///< ...on the side facing this point
  bool freedomSpace = false;
  bool constraintSpace = false;
  bool afs = false;
  std::vector<ShownMotion> motions;
  double exaggeration = 1.0;
  /// Animation: the stage itself moved by this twist (times `exaggeration`), the legs bent
  /// to follow it, and each leg tinted by `legHeat` (0..1, e.g. chamber pressure / maximum).
  std::optional<fact::Twist> stageMotion;
  std::vector<double> legHeat;
  /// With `stageMotion`: each leg's solved centre line and frames (large deflection, by
  /// constraint index), drawn as they are instead of bent by beam shape functions.
  std::vector<std::vector<fact::RodNode>> legShapes;
  /// Per TCA (by constraint index), each chamber's pressure / maximum: drawn as chamber
  /// tubes inside a translucent TCA, tinted by their own pressure.
  std::vector<std::optional<std::array<double, 3>>> chamberHeat;
  /// A family of axes (a point on each and its direction), drawn thin and translucent with
  /// one key entry: the sampled twist axes of a tolerance study around the nominal one.
  std::vector<std::pair<fact::Vec3, fact::Vec3>> axisFamily;
  std::string axisFamilyName;  ///< its key entry
  std::vector<fact::Vec3> markers;  ///< points to mark (e.g. measured posts), drawn as small spheres
  std::vector<Label> labels;        ///< extra text placed by the scene
  std::optional<WorkspaceDrawing> workspace;
};

/// The whole figure for one view. Infinite families are clipped to `extent`.
Figure drawFigure(const fact::Mechanism& m, const fact::Analysis& a, const DrawOptions& options, const ExtentBox& extent);

/// The segment of the infinite line through `point` along `direction` inside `box`;
/// false when the line misses the box.
bool clipLine(const fact::Vec3& point, const fact::Vec3& direction, const ExtentBox& box, fact::Vec3& a, fact::Vec3& b);

/// The polygon where the plane through `point` with `normal` cuts `box` (empty if none).
std::vector<fact::Vec3> clipPlane(const fact::Vec3& point, const fact::Vec3& normal, const ExtentBox& box);

}  // namespace geometry
