#pragma once
// The Embree 3 ray tracer: paper-style figures (white background, key and fill lights with
// soft shadows, ambient occlusion, translucent sheets), stratified anti-aliasing with fixed
// seeds, tiles over all cores. The same scene and settings give the same image, whatever
// the number of threads: every sample's random numbers depend only on its pixel, its index
// and the seed.

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>

#include "geometry/figure.h"
#include "render/camera.h"
#include "render/image.h"

namespace render {

struct RenderSettings {
  int width = 800;
  int height = 600;
  int samplesPerPixel = 16;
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

class RayTracer {
 public:
  /// Builds the acceleration structure once; render() may then be called for many cameras.
  explicit RayTracer(const geometry::Figure& figure);
  ~RayTracer();
  RayTracer(const RayTracer&) = delete;
  RayTracer& operator=(const RayTracer&) = delete;

  Image render(const Camera& camera, const RenderSettings& settings, const Progress& progress = {}, RenderStats* stats = nullptr) const;

  /// Casts one primary ray with no shading: the raw traversal, for benchmarks. Returns
  /// whether it hit.
  bool traceOnly(const Ray& ray) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace render
