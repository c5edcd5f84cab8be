#pragma once
// What the commands render: one view to a PNG, a pressure sweep to an animation with its
// plot, with the render options the command line shares and progress on stderr.

#include <functional>
#include <string>
#include <utility>

#include "app/scene/scene.h"
#include "fact/analysis.h"
#include "geometry/figure.h"
#include "render/ray_tracer.h"

namespace app {

/// Render settings as the command line gives them.
struct RenderOptions {
  std::string size, renderer = "ray";  ///< size "WIDTHxHEIGHT" (empty: the view's); renderer "ray" or "raster"
  int spp = 16, threads = 0;
  double noise = render::RenderSettings::kDefaultNoiseThreshold;  ///< adaptive sampling's threshold (0: every sample everywhere)
  unsigned seed = 1;
  bool alpha = false, quiet = false;
  /// Pixels per inch of a written view: its size on paper (an SVG's width and height, a
  /// PDF's page, a PNG's pHYs chunk). 1920 pixels at 300 are 6.4 in.
  double dpi = 300.0;
  /// Polled by ray-traced renders between tiles; true abandons the render (RenderCancelled).
  std::function<bool()> cancelled;
};

/// "640x480" -> (640, 480); UnitError naming --size otherwise.
std::pair<int, int> parseSize(const std::string& text);

/// Progress on stderr: a rewritten line on a terminal, a line per 25% otherwise; nothing
/// when `quiet`.
render::Progress progressPrinter(const std::string& what, bool quiet);

/// The view's settings overridden by the options (RenderError for bad values).
render::RenderSettings settingsFor(const ViewSpec& view, const RenderOptions& o);

/// Renders one view of a loaded scene to the PNG `out` (written atomically), and returns
/// the figure it drew (for its glTF, say).
geometry::Figure renderView(const Scene& scene, const fact::Analysis& a, const ViewSpec& view, const RenderOptions& o, const std::string& out);

/// Renders the scene's panel `spec` (each cell at the options' size, or its first view's)
/// to the PNG `out`, at the options' DPI.
void renderPanelFile(const Scene& scene, const fact::Analysis& a, const Scene::PanelSpec& spec, const RenderOptions& o, const std::string& out);

struct SweepOutputs {
  std::string animation;  ///< the .gif/.mp4, or the folder of frames
  std::string plot;       ///< the SVG plot beside it
  std::string stopped;    ///< large deflection: why the sweep ended early (empty: it did not)
};
/// A pressure sweep of one TCA rendered to `outPath`, with its SVG plot beside it.
SweepOutputs animateSweep(const Scene& scene, const fact::Analysis& a, const std::string& viewName, const std::string& actuation, const std::string& sweepText,
                          int frames, double exaggeration, const RenderOptions& ro, const std::string& outPath);

/// The camera orbiting `view` in `frames` frames, one acceleration structure for all, to
/// OUT.gif, OUT.mp4 or a folder of PNG frames. Returns the path written.
std::string renderSceneTurntable(const Scene& scene, const fact::Analysis& a, const ViewSpec& view, int frames, const RenderOptions& ro,
                                 const std::string& outPath);

}  // namespace app
