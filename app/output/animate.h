#pragma once
// Pressure sweeps of a TCA: the small-motion prediction at each pressure, for animations
// and plots (Sec. 6).

#include <array>
#include <string>
#include <vector>

#include "app/model/motions.h"
#include "app/output/figures.h"
#include "app/scene/scene.h"
#include "render/plot.h"

namespace app {

struct AnimationFrame {
  double pressure = 0.0;                      ///< the sweep's pressure (Pa)
  std::array<double, 3> chamberPressures{};   ///< Pa
  fact::Twist twist;                          ///< predicted stage twist (SI), linear model
  std::optional<LargeMotion> large;           ///< the large-deflection solution, with --model large
};

struct PressureSweep {
  std::string name;             ///< the actuation entry or TCA swept
  std::size_t constraint = 0;
  double maxPressure = 0.0;     ///< top of the sweep (Pa), for shading
  std::vector<AnimationFrame> frames;
  /// Large deflection: why the sweep stopped before its end (empty: it did not). The
  /// frames hold what was solved below that pressure.
  std::string stopped;
};

/// `target` names an actuation entry with pressures (its pattern is scaled so the highest
/// chamber follows the sweep) or a TCA (all chambers alike). Pressures from `p0` to `p1`
/// (Pa) over `frames` frames. With the scene's model large, each frame is also solved by
/// the large-deflection model, warm-started from the one before. Throws SceneError /
/// UnitError with a clear reason.
PressureSweep sweepPressures(const Scene& scene, const fact::Analysis& a, const std::string& target, double p0, double p1, int frames);

/// Frame k of a sweep as a figure draws it: the stage moved by the frame's twist (times
/// `exaggeration`), or by its solved pose and with its solved legs at large deflection
/// (never exaggerated), and the swept TCA and its chambers tinted by pressure.
FrameState sweepFrame(const Scene& scene, const PressureSweep& sweep, std::size_t k, double exaggeration);

/// "0:10psi", "2 psi:9.3 psi", "0:70 kPa": a pressure range; bare numbers take the unit
/// given on the other side, else the scene's pressure unit.
std::pair<double, double> parseSweep(const std::string& text, const UnitSystem& units);

/// The sweep's plot: the predicted dθ (both models' curves when the sweep has both) and the
/// reference point's displacement against pressure, with the scene's measured motions that
/// carry a pressure overlaid.
render::Plot sweepPlot(const Scene& scene, const PressureSweep& sweep);
/// The plot's data, one row per point: source (linear, large, measured), pressure,
/// rotation (rad), and the reference point's X' and Z' translation, in the scene's units.
std::string sweepCsv(const Scene& scene, const PressureSweep& sweep);

}  // namespace app
