#include "render/ray_tracer.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "geometry/module.h"
#include "render/ray_tracer_backend.h"

namespace render {

void RenderSettings::validate() const {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw std::invalid_argument("image size " + std::to_string(width) + "x" + std::to_string(height) + " is out of range (1..16384 on each side)");
  if (samplesPerPixel < 1 || samplesPerPixel > 4096)
    throw std::invalid_argument("samples per pixel must be between 1 and 4096, got " + std::to_string(samplesPerPixel));
  if (threads < 0) throw std::invalid_argument("the thread count cannot be negative");
  if (!(noiseThreshold >= 0.0 && noiseThreshold <= 1.0))
    throw std::invalid_argument("the noise threshold must be between 0 and 1 (0: every pixel takes every sample), got " + std::to_string(noiseThreshold));
}

std::uint64_t RayLog::rays() const {
  std::uint64_t n = 0;
  for (const Packet& p : packets)
    for (int v : p.valid) n += v != 0;
  return n;
}

struct RayTracer::Impl {
  std::unique_ptr<RayTracerBackend> backend;
};

namespace {

// Embree asserts (and aborts the process) on rays whose origin or length leave the float
// range it traces in, and a figure's far vertex puts the camera there. Everything it sees
// is checked first, in the figure's units (metres), against a bound that no robot reaches.
std::string where(const fact::Vec3& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.3g, %.3g, %.3g) m", p.x(), p.y(), p.z());
  return buf;
}

void checkInRange(const geometry::Figure& figure) {
  for (const geometry::Part& part : figure.parts)
    for (const geometry::Point3& v : part.mesh.positions)
      if (!(std::abs(v.x()) <= kMaxCoordinate && std::abs(v.y()) <= kMaxCoordinate && std::abs(v.z()) <= kMaxCoordinate))
        throw RenderError("'" + part.name + "' has a vertex at " + where(v.cast<double>()) + ", beyond the " + std::to_string(int(kMaxCoordinate)) +
                          " m from the origin that a figure may span (a mesh in other units than its mesh_units, or a damaged file?)");
}

}  // namespace

RayTracer::RayTracer(const geometry::Figure& figure) : impl_(std::make_unique<Impl>()) {
  MakeRayTracer make = nullptr;
  try {
    make = reinterpret_cast<MakeRayTracer>(geometry::moduleSymbol("factstudio_embree", kMakeRayTracerSymbol));
  } catch (const geometry::ModuleError& e) {
    throw RenderError(e.what());
  }
  checkInRange(figure);
  impl_->backend.reset(make(figure));
}

RayTracer::~RayTracer() = default;

Image RayTracer::render(const Camera& camera, const RenderSettings& settings, const Progress& progress, RenderStats* stats, RayLog* log) const {
  settings.validate();
  for (const fact::Vec3& p : {camera.eye, camera.target})
    if (!(p.allFinite() && p.cwiseAbs().maxCoeff() <= 100 * kMaxCoordinate)) throw RenderError("the camera stands at " + where(p) + ", out of the range a figure is traced in");
  if (!(std::isfinite(camera.fovDegrees) && std::isfinite(camera.orthoHeight) && camera.orthoHeight <= 100 * kMaxCoordinate))
    throw RenderError("the camera's field of view is out of range");
  return impl_->backend->render(camera, settings, progress, stats, log);
}

std::uint64_t RayTracer::traverse(const RayLog& log, int threads) const { return impl_->backend->traverse(log, threads); }

}  // namespace render
