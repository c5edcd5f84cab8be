#pragma once
// A workspace run as text: one row per sample (CSV with units in the headers, or JSON
// lines) in the scene's units, and the summary of the rows (ranges, the convex hull and an
// alpha shape of the reached positions with their volumes, the fraction of the box that
// converged, the worst-conditioned place). The summary is computed from the rows as written,
// so that parts of a sharded run merge into exactly the whole run's output.

#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/model/workspace.h"
#include "app/output/report.h"
#include "geometry/workspace_shape.h"
#include "render/ray_tracer.h"

namespace app {

/// The run as JSON: what decides its output (scene units, axes and their bounds, the point,
/// the model, the sampling), for the summary, a part's header and merge.
Json workspaceRun(const Scene& scene, const Workspace& w, const ModelOptions& model, const std::string& format);

/// The CSV column line ("" for JSON lines), ending in a newline.
std::string workspaceHeader(const Json& run);
/// One sample's row, ending in a newline.
std::string workspaceRow(const Json& run, const UnitSystem& units, const WorkspaceSample& s);

/// The rows' summary, built one row at a time (memory grows with the hull, not the rows).
class WorkspaceSummary {
 public:
  explicit WorkspaceSummary(Json run);
  /// Adds a row as workspaceRow wrote it. Throws std::invalid_argument for a row that is not one.
  void add(const std::string& row);
  std::size_t rows() const { return rows_; }
  /// The summary, with the hull and alpha shape (`alpha`: squared radius in the scene's
  /// length unit; empty: the smallest that makes one solid).
  Json finish(std::optional<double> alpha) const;
  /// The reached positions' hull and alpha shape (scene units), for figures.
  const geometry::WorkspaceShape& hull() const { return hull_; }
  const geometry::AlphaShape& alphaShape() const { return alpha_; }
  /// Samples to draw (at most kWorkspaceDrawnSamples, spread as the alpha shape's are):
  /// position (scene units) and condition number (0: none).
  const std::vector<std::pair<fact::Vec3, double>>& drawn() const { return drawn_; }

 private:
  void compact();
  Json run_;
  std::size_t rows_ = 0, converged_ = 0, limitPoints_ = 0, unstable_ = 0, warm_ = 0;
  std::size_t axes_ = 0;
  std::vector<fact::Vec3> points_;       ///< reached positions (hull candidates)
  std::vector<fact::Vec3> alphaPoints_;  ///< the ones the alpha shape is built from
  std::vector<std::pair<fact::Vec3, double>> drawn_;
  std::size_t drawnStride_ = 1, drawnPrefix_ = 0;
  Json lowest_, highest_, mostTilted_;
  double lowestZ_ = INFINITY, highestZ_ = -INFINITY, mostTilt_ = -1.0;
  std::size_t alphaStride_ = 1, alphaPrefix_ = 0;
  std::vector<double> lo_, hi_;          ///< per column of ranges
  int maxRank_ = 0;
  double worst_ = 0.0;
  Json worstRow_;
  std::size_t lowerRank_ = 0;
  Json lowerRankRow_;
  mutable geometry::WorkspaceShape hull_;
  mutable geometry::AlphaShape alpha_;
};

/// A view's `workspace:` (figureFor): its samples solved, and the drawing added to `o`. A
/// bad actuator or range is a SceneError at the view's `workspace:`.
void drawWorkspaceView(geometry::DrawOptions& o, const Scene& scene, const fact::Analysis& a, const ViewSpec& view);
/// The drawing of a workspace added to `o`, from a summary (and the extremes it names).
void addWorkspaceDrawing(geometry::DrawOptions& o, const Scene& scene, const Workspace& w, const WorkspaceSummary& summary, const Json& result);
/// After drawFigure: the stage at rest made a sheet, so that the workspace shows through it.
void showWorkspace(geometry::Figure& fig);

/// Blocks [first, last) of `w` solved on `threads` threads (0: every core), handed to `emit`
/// in block order, with progress on stderr unless `quiet`.
void solveWorkspaceBlocks(const Workspace& w, std::size_t first, std::size_t last, int threads, bool quiet,
                          const std::function<void(const std::vector<WorkspaceSample>&)>& emit);

/// Every block of `w` solved on this thread, its rows (as workspaceRow writes them) added to
/// a summary of `run`: what a view or a study's design needs of a workspace.
WorkspaceSummary summariseWorkspace(const Scene& scene, const Workspace& w, const Json& run);

/// The summary as text, for the terminal.
std::string workspaceSummaryText(const Json& summary);

/// The samples' file name in a workspace folder: samples.csv or samples.jsonl.
std::string workspaceSamplesFile(const Json& run);

/// The alpha shape is built from at most this many samples (a Delaunay triangulation of
/// every sample of a large run would not fit in memory): the first ones of the sequence,
/// which cover the box evenly, or every k-th of a grid.
inline constexpr std::size_t kWorkspaceAlphaSamples = 20000;
/// A figure draws at most this many samples, chosen alike.
inline constexpr std::size_t kWorkspaceDrawnSamples = 1500;

/// The workspace figure: the robot at rest, its workspace's convex hull translucent, the
/// drawn samples shaded by their condition number (five shades, log-spaced, in the key),
/// and the extreme poses of the summary (highest, most tilted) as ghost stages with
/// their legs as solved. Ray-traced to `png` and written as glTF to `glb` (either may be
/// empty).
void writeWorkspaceFigure(const Scene& scene, const fact::Analysis& a, const Workspace& w, const WorkspaceSummary& summary, const Json& result,
                          const render::RenderSettings& settings, const std::string& png, const std::string& glb);

}  // namespace app
