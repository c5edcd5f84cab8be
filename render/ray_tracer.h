#pragma once
// The Embree 3 ray tracer: paper-style figures (white background, key and fill lights with
// soft shadows, ambient occlusion, translucent sheets), tiles over all cores.
//
// Samples come in passes of four. Each sample's pixel position, shadow cone and occlusion
// direction are drawn from scrambled (0,2)-sequences, so any four, eight or sixteen of a
// pixel's samples are stratified over each pair of dimensions. After each pass a pixel stops
// once its estimated error is below RenderSettings::noiseThreshold and its neighbours' in its
// tile are too: the white background after four samples, surfaces once they are smooth
// enough (ambient-occlusion noise keeps most of them to samplesPerPixel). Rays are traced
// sixteen at a time (Embree packets) by a module opened at the first RayTracer, so that
// programs that never ray-trace never load Embree (docs/rendering.md).
//
// render/ draws shapes into images and files (ray tracer, rasterizer, plots, PNG, glTF).
// May include: fact, geometry
//
// The same scene and settings give the same image, whatever the number of threads: every
// sample's random numbers depend only on its pixel, its index and the seed, and which pixels
// go on is decided by each tile from its own sums, after whole passes.

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <vector>

#include "geometry/figure.h"
#include "render/camera.h"
#include "render/image.h"

namespace render {

struct RenderSettings {
  int width = 800;
  int height = 600;
  int samplesPerPixel = 16;  ///< the most samples a pixel takes
  /// Adaptive sampling: a pixel stops once the standard error of its mean brightness (linear,
  /// 0..1) is below this, and its neighbours' in its tile too; a pixel that saw anything takes
  /// at least eight. 0 gives every pixel samplesPerPixel.
  double noiseThreshold = kDefaultNoiseThreshold;
  static constexpr double kDefaultNoiseThreshold = 0.004;
  int threads = 0;  ///< 0: every core
  std::uint32_t seed = 1;
  bool transparentBackground = false;
  /// Polled between tiles; once it returns true the render stops and throws
  /// RenderCancelled (watch mode abandons a figure whose scene has just changed).
  std::function<bool()> cancelled;

  /// Throws std::invalid_argument for sizes or sample counts out of range.
  void validate() const;
};

/// What a render did, for benchmarks.
struct RenderStats {
  std::uint64_t cameraSamples = 0;
  std::uint64_t rays = 0;  ///< every ray traced: camera rays through each layer, shadow and occlusion rays
};

/// Every packet of rays a render traced, for a benchmark that traverses the same rays with
/// no shading (RayTracer::traverse). Kept in the order traced by each tile.
struct RayLog {
  struct Packet {
    bool occlusion = false;  ///< an occlusion query on the opaque parts, else the nearest hit on all
    bool coherent = false;
    alignas(64) int valid[16] = {};  // as Embree wants a 16-wide mask
    float org[3][16] = {}, dir[3][16] = {}, tfar[16] = {};
  };
  std::vector<Packet> packets;
  std::uint64_t rays() const;
};

/// Called with the fraction done (0..1) from the rendering threads, serialised.
using Progress = std::function<void(double)>;

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A render stopped by RenderSettings::cancelled.
class RenderCancelled : public RenderError {
 public:
  RenderCancelled() : RenderError("rendering cancelled") {}
};

/// How far from the origin, in metres, a traced figure's vertices may lie (and its camera a
/// hundred times that): far beyond any robot, well inside the float range Embree traces in.
inline constexpr double kMaxCoordinate = 1e6;

class RayTracer {
 public:
  /// Builds the acceleration structure once; render() may then be called for many cameras.
  explicit RayTracer(const geometry::Figure& figure);
  ~RayTracer();
  RayTracer(const RayTracer&) = delete;
  RayTracer& operator=(const RayTracer&) = delete;

  /// With `log`, every packet traced is also recorded there (slow: for benchmarks).
  Image render(const Camera& camera, const RenderSettings& settings, const Progress& progress = {}, RenderStats* stats = nullptr,
               RayLog* log = nullptr) const;

  /// Traverses the logged packets again with the same Embree calls and no shading, on
  /// `threads` threads: the raw traversal a benchmark compares the tracer with. Returns the
  /// number of hits.
  std::uint64_t traverse(const RayLog& log, int threads) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace render
