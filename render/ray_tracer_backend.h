#pragma once
// What the Embree module (libfactstudio_embree.so, opened at the first RayTracer) provides:
// the tracer behind render::RayTracer. Internal to render/.

#include "render/ray_tracer.h"

namespace render {

class RayTracerBackend {
 public:
  virtual ~RayTracerBackend() = default;
  /// Settings already validated.
  virtual Image render(const Camera& camera, const RenderSettings& settings, const Progress& progress, RenderStats* stats, RayLog* log) const = 0;
  virtual std::uint64_t traverse(const RayLog& log, int threads) const = 0;
};

/// The module's one entry point: a tracer for `figure` (throws RenderError).
using MakeRayTracer = RayTracerBackend* (*)(const geometry::Figure& figure);
inline constexpr const char* kMakeRayTracerSymbol = "factstudio_make_embree_tracer";

}  // namespace render
