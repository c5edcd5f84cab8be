#pragma once
// Scene files: one YAML file describes one robot (stage, constraints, materials, loads,
// actuation, measured motions). See docs/scene-files.md for the reference.
//
// app/scene/ reads what users write: scene files, units, `--set` paths, point files and
// motions files. The scene types here (this header, units.h) need nothing but fact/; the
// readers also use geometry/ (file access) and render/ (escaping).
// May include: fact, geometry, render

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/scene/units.h"
#include "fact/analysis.h"
#include "fact/mechanism.h"
#include "fact/point_twist.h"
#include "fact/screw.h"
#include "fact/tca.h"

namespace app {

/// Where something is in a scene file (1-based line and column; 0 when unknown).
struct SceneLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

/// A problem in a scene file. what() is one line: "file:line:col: field: message".
/// The most constraints a scene may hold. Both models scale with the number of legs (the
/// large one by its Schur complement): 10,000 legs take seconds; this bound keeps a stray
/// pattern or a hostile file from asking for hours.
inline constexpr std::size_t kMaxConstraints = 20'000;

class SceneError : public std::runtime_error {
 public:
  SceneError(const SceneLocation& where, const std::string& field, const std::string& message);
  const SceneLocation& where() const { return where_; }
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }

 private:
  SceneLocation where_;
  std::string field_, message_;
};

/// An actuation entry: one load of one active constraint, driven by a given magnitude or
/// by the magnitude that produces a given rotation (the paper's way of picking f).
struct ActuationSpec {
  enum class Mode { Magnitude, MatchRotation, MatchMotion, Pressures, SolvePressures, SolveLoads };
  std::string name;
  std::size_t constraint = 0;  ///< index into the mechanism's constraints
  std::size_t load = 0;        ///< j, 0-based
  Mode mode = Mode::Magnitude;
  double value = 0.0;          ///< SI magnitude (N or N m), or rotation in rad
  std::string motion;          ///< MatchMotion: name of a measured motion
  std::array<double, 3> pressures{};  ///< Pressures: chamber pressures (Pa)
  fact::Twist desired;                ///< SolvePressures/SolveLoads: the wanted twist (SI); every chambered TCA (or every active load) takes part
  /// For a TCA with chambers, no `load:` means all three chambers alike (a pure axial force).
  bool allChambers = false;
  SceneLocation where;
};

/// A pressure -> axial-force table (`calibrations:`); a point may ask for the force that
/// rotates the stage by a given angle, as the paper paired 5 psi with 0.0299 rad.
struct CalibrationSpec {
  std::string name;
  struct Point {
    double pressure = 0.0;        ///< Pa
    double force = 0.0;           ///< N (when not matched)
    bool matchRotation = false;
    double rotation = 0.0;        ///< rad
    /// N: the chambers' force with the TCA held at its rest length, which drives a TCA
    /// modelled as a rod (large deflection). Empty: not given.
    std::optional<double> blockedForce;
  };
  std::vector<Point> points;
  /// `scale:` multiplies every force of the table, matched ones included: the one number a
  /// tolerance study or a fit varies for a chamber's force being off by a factor.
  double scale = 1.0;
  fact::PressureCalibration::Outside outside = fact::PressureCalibration::Outside::Error;
  SceneLocation where;
};

/// The chambers of a TCA constraint and the calibration that drives them.
struct TcaSpec {
  bool hasChambers = false;
  fact::ChamberGeometry chambers;
  std::string calibration;  ///< name in Scene::calibrations (may be empty)
  /// The pressure every chamber holds at the robot's operating point (Pa): motions are
  /// changes from the pose it holds there. Empty: the robot works from rest (0 force).
  std::optional<double> operatingPressure;
  /// `chambers.force_scale`: each chamber's force as a fraction of its calibrated share,
  /// for chambers not alike (cast walls of unequal thickness); 1 each by default.
  std::array<double, 3> forceScale{1.0, 1.0, 1.0};
  /// Chamber k's force when the calibration gives the whole TCA `tcaForce`: a third of it,
  /// times the chamber's force scale.
  double chamberForce(std::size_t k, double tcaForce) const { return forceScale[k] * tcaForce / 3.0; }
};

/// Three stage points before and after a move (FEA posts, probed spheres...).
struct MeasuredMotion {
  std::string name;
  fact::StagePoints before, after;  ///< SI
  std::optional<double> pressure;   ///< the chamber pressure it was measured at (Pa), for plots
  SceneLocation where;
};

/// A mesh named by the scene: "file" or "file#node", resolved against the scene's folder,
/// with the factor that takes its coordinates to metres, and where the mesh sits in its
/// part's frame (`mesh_origin:`, as URDF's <origin>): a point p of the file is at
/// rotation * (scaleToSi * p) + offset in the frame of the stage, the ground or its leg.
struct MeshRef {
  std::string spec;
  double scaleToSi = 1.0;
  fact::Mat3 rotation = fact::Mat3::Identity();
  fact::Vec3 offset = fact::Vec3::Zero();  ///< SI
  SceneLocation where;
  bool empty() const { return spec.empty(); }
};

/// Which model computes the motions (`model:`, `large_deflection:`; `--model` overrides).
enum class MotionModel { Linear, Large };
/// How an actuated leg enters the large-deflection model: `rod` keeps it as an elastic rod
/// that its actuation lengthens or bends (a TCA's chambers); `actuator` makes it Eq. (10)'s
/// ideal actuator, whose load alone acts on the stage (a wire driven from its base); `auto`
/// picks rod for TCAs and actuator for wires.
enum class ActiveLegModel { Auto, Rod, Actuator };
bool parseActiveLegs(const std::string& text, ActiveLegModel& out);

struct ModelOptions {
  MotionModel model = MotionModel::Linear;
  ActiveLegModel activeLegs = ActiveLegModel::Auto;
  int segments = 24;  ///< RK4 steps per rod
  /// Past a limit point: stop there and report it (false), or follow the equilibrium path by
  /// arc length to the asked load on the branch the stage snaps to (true).
  bool followSnapThrough = false;
  bool forced = false;  ///< the command line chose the model: views and animations may not change it
  /// These options with a view's or animation's own model, unless the command line chose.
  ModelOptions with(const std::optional<MotionModel>& own) const {
    ModelOptions o = *this;
    if (own && !forced) o.model = *own;
    return o;
  }
};

/// A figure of the scene: camera, extent box, what to show (`views:` in the file).
struct ViewSpec {
  std::string name;
  bool hasCamera = false;
  fact::Vec3 eye = fact::Vec3::Zero(), target = fact::Vec3::Zero(), up = fact::Vec3::UnitZ();  ///< SI
  double fovDegrees = 30.0;
  double orthoHeight = 0.0;  ///< SI; > 0 for an orthographic camera
  bool hasExtent = false;
  fact::Vec3 extentMin = fact::Vec3::Zero(), extentMax = fact::Vec3::Zero();  ///< SI
  bool mechanism = true, freedomSpace = false, constraintSpace = false, afs = false;
  bool cutaway = false;  ///< cut TCAs open to show their chambers
  bool crop = false;     ///< the camera as given, even where the drawing runs off the image
  std::vector<std::string> motions;  ///< names of actuation entries or measured motions to draw
  double exaggeration = 1.0;
  std::optional<MotionModel> model;  ///< the view's own model (empty: the scene's)
  int width = 0, height = 0;  ///< 0: the command's default
  std::vector<fact::Vec3> markers;  ///< SI
  std::vector<std::pair<std::string, fact::Vec3>> labels;  ///< text and anchor (SI)
  /// `workspace:` — the view draws the robot's workspace (docs/workspace.md): what
  /// `factstudio workspace` would sample, with these options.
  struct Workspace {
    std::vector<std::string> actuate;  ///< "NAME=a:b" as --actuate takes them (empty: every chamber)
    std::size_t samples = 2000;        ///< or a grid of `grid` levels per axis
    int grid = 0;
    std::optional<fact::Vec3> point;   ///< SI; empty: the reference point
    SceneLocation where;
  };
  std::optional<Workspace> workspace;
  /// Set by a study, never read from a file: twists drawn beside `motions` (name, SI twist;
  /// no ghost stage), and a family of axes (point, direction; SI) drawn faint, as a
  /// tolerance study draws its sampled axes around the nominal one.
  std::vector<std::pair<std::string, fact::Twist>> extraTwists;
  std::vector<std::pair<fact::Vec3, fact::Vec3>> axisFamily;
  std::string axisFamilyName;
  SceneLocation where;
};

/// A command line's choice of model, over the scene's own.
struct ModelOverride {
  std::string model;       ///< "", "linear" or "large"
  std::string activeLegs;  ///< "", "auto", "rod" or "actuator"
  int segments = 0;        ///< 0: the scene's
  std::string pastLimitPoints;  ///< "", "stop" or "follow"
  /// Throws UnitError for a value that is not one of those.
  void applyTo(ModelOptions& options) const;
};

struct Scene {
  std::string path;
  std::string name;
  std::string description;
  UnitSystem units;
  fact::Mechanism mechanism;  ///< SI
  std::vector<ActuationSpec> actuation;
  std::vector<MeasuredMotion> measured;
  /// Report axis points where the axis crosses this plane (e.g. y = 0, as Table 2 does).
  std::optional<fact::Plane> axisPlane;
  std::vector<SceneLocation> constraintLocations;  ///< one per constraint, for error messages
  std::vector<ViewSpec> views;
  /// Pressure sweeps that `factstudio figures` animates (`animations:`).
  struct AnimationSpec {
    std::string name, actuation, sweep, view, format = "gif";
    int frames = 24;
    double exaggeration = 0.0;  ///< 0: the view's
    std::optional<MotionModel> model;  ///< the animation's own model (empty: the scene's)
    SceneLocation where;
  };
  std::vector<AnimationSpec> animations;
  /// `turntables:` the camera orbiting a view, rendered by `figures` and `watch`.
  struct TurntableSpec {
    std::string name, view, format = "gif";
    int frames = 36;
    SceneLocation where;
  };
  std::vector<TurntableSpec> turntables;
  /// `panels:` views set in a grid as one figure, drawn with one camera (so one framing
  /// and scale) and captioned (a), (b)...: the paper's multi-panel figures.
  struct PanelSpec {
    std::string name;
    std::vector<std::string> views;
    std::vector<std::string> captions;  ///< one per view; empty: the views' names
    int columns = 0;                    ///< 0: one row of up to 3, then rows of 3
    SceneLocation where;
  };
  std::vector<PanelSpec> panels;
  MeshRef stageMesh, groundMesh;
  std::vector<MeshRef> constraintMeshes;  ///< one per constraint; empty: drawn from the constraint
  std::vector<CalibrationSpec> calibrations;
  std::vector<TcaSpec> tcas;  ///< one per constraint
  ModelOptions model;         ///< the scene's own choice of model
  std::vector<std::string> includes;  ///< the files its `include:`s read (docs/scene-files.md)
};

/// A scene value given on the command line, `--set constraints[0].diameter=0.6`: the value
/// (YAML: `0.6 in`, `[0, 0, 1]`) replaces the one at the path, or adds the path's last key.
struct SceneOverride {
  std::string path;   ///< keys and indices, e.g. "materials.silicone.E", "constraints[2].from"
  std::string value;  ///< YAML text
};
/// Parses "PATH=VALUE". Throws UnitError.
SceneOverride parseSceneOverride(const std::string& text);

/// Reads and validates a scene; "-" reads it from standard input (meshes are then found from
/// the current folder). The overrides are applied in order before anything is read. Throws
/// SceneError (file, line, field) for any problem, including mechanisms the analysis cannot
/// accept (zero-length legs, bad stiffness), and for a folder given as a scene.
Scene loadScene(const std::string& path, const std::vector<SceneOverride>& overrides = {});
/// Whether the file is meant as a scene: a YAML mapping with `constraints` (or with a `name`
/// and an `include:` that may give them). A motions file
/// is not; a file that is not YAML at all is taken as a broken scene (true), so that its
/// error is reported.
bool looksLikeScene(const std::string& path);
/// The same from text; `path` only labels errors and places relative mesh paths.
Scene parseScene(const std::string& text, const std::string& path, const std::vector<SceneOverride>& overrides = {});

/// Parses "y=0", "x = 1.5", "z=-2 in" into a plane (offset in SI). Throws UnitError.
fact::Plane parsePlane(const std::string& text, const UnitSystem& units);

}  // namespace app
