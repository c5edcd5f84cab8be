#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>
#include <thread>
#include <system_error>
#include <exception>

#include "render/ray_tracer.h"

namespace render {

void RenderSettings::validate() const {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw std::invalid_argument("image size " + std::to_string(width) + "x" + std::to_string(height) + " is out of range (1..16384 on each side)");
  if (samplesPerPixel < 1 || samplesPerPixel > 4096)
    throw std::invalid_argument("samples per pixel must be between 1 and 4096, got " + std::to_string(samplesPerPixel));
  if (threads < 0) throw std::invalid_argument("the thread count cannot be negative");
}

namespace {

using fact::Vec3;

// Counter-based random numbers: a sample's stream depends only on (pixel, sample, seed),
// never on which thread draws it.
std::uint32_t hash(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}
struct Sampler {
  std::uint32_t state;
  Sampler(std::uint32_t pixel, std::uint32_t sample, std::uint32_t seed) : state(hash(pixel * 9781u + hash(sample * 6271u + hash(seed)))) {}
  double next() {
    state = hash(state + 0x9e3779b9u);
    return (state >> 8) * (1.0 / 16777216.0);
  }
};

Vec3 orthogonal(const Vec3& n) { return std::abs(n.x()) < 0.9 ? n.cross(Vec3::UnitX()).normalized() : n.cross(Vec3::UnitY()).normalized(); }

}  // namespace

struct RayTracer::Impl {
  RTCDevice device = nullptr;
  RTCScene all = nullptr;     // camera rays see everything
  RTCScene opaque = nullptr;  // shadow and occlusion rays see only opaque parts
  std::vector<geometry::Appearance> looks;  // by geometry id in `all`
  double size = 1.0;                        // scene size, for ray offsets and AO distance
  std::string error;

  static void onError(void* self, RTCError, const char* message) { static_cast<Impl*>(self)->error = message ? message : "unknown Embree error"; }

  void check(const char* what) const {
    if (!error.empty()) throw RenderError(std::string("Embree failed while ") + what + ": " + error);
  }

  unsigned attach(RTCScene scene, const geometry::TriangleMesh& mesh) {
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.positions.size()));
    auto* ix = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh.triangles.size()));
    check("allocating geometry");
    for (std::size_t i = 0; i < mesh.positions.size(); ++i)
      for (int k = 0; k < 3; ++k) v[3 * i + k] = mesh.positions[i][k];
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
      for (int k = 0; k < 3; ++k) ix[3 * i + k] = mesh.triangles[i][k];
    rtcCommitGeometry(g);
    const unsigned id = rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    return id;
  }

  bool occluded(const Vec3& from, const Vec3& dir, double far) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRay r{};
    r.org_x = float(from.x()), r.org_y = float(from.y()), r.org_z = float(from.z());
    r.dir_x = float(dir.x()), r.dir_y = float(dir.y()), r.dir_z = float(dir.z());
    r.tnear = 0.0f;
    r.tfar = float(far);
    r.mask = ~0u;
    rtcOccluded1(opaque, &ctx, &r);
    return r.tfar < 0.0f;  // Embree sets tfar to -inf on a hit
  }

  bool intersect(const Vec3& from, const Vec3& dir, RTCRayHit& rh) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    rh = RTCRayHit{};
    rh.ray.org_x = float(from.x()), rh.ray.org_y = float(from.y()), rh.ray.org_z = float(from.z());
    rh.ray.dir_x = float(dir.x()), rh.ray.dir_y = float(dir.y()), rh.ray.dir_z = float(dir.z());
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = std::numeric_limits<float>::infinity();
    rh.ray.mask = ~0u;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(all, &ctx, &rh);
    return rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
  }

  // The lights stand where the camera puts them: the same for every sample of a render.
  struct Lights {
    Vec3 key, fill, keyAcross1, keyAcross2;
    explicit Lights(const Camera& cam) {
      const Vec3 forward = (cam.target - cam.eye).normalized();
      const Vec3 right = forward.cross(cam.up).normalized(), up = right.cross(forward);
      key = (-forward + 0.9 * up - 0.7 * right).normalized();  // upper left, behind the viewer
      fill = (-forward + 0.2 * up + 0.9 * right).normalized();
      keyAcross1 = orthogonal(key), keyAcross2 = key.cross(keyAcross1);
    }
  };

  // One camera sample: front-to-back compositing through translucent layers.
  Rgba shade(const Ray& ray, const Lights& lights, Sampler& rng, std::uint64_t& rays) const {
    const Vec3& key = lights.key;
    const Vec3& fill = lights.fill;
    const double eps = 1e-4 * size;

    double r = 0, g = 0, b = 0, transmit = 1.0;
    Vec3 origin = ray.origin;
    for (int layer = 0; layer < 8 && transmit > 1e-3; ++layer) {
      RTCRayHit rh;
      ++rays;
      if (!intersect(origin, ray.direction, rh)) break;
      rays += 2;  // the shadow and occlusion rays below
      const geometry::Appearance& look = looks[rh.hit.geomID];
      const Vec3 p = origin + ray.direction * double(rh.ray.tfar);
      Vec3 n(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
      n.normalize();
      if (n.dot(ray.direction) > 0) n = -n;  // shade the side the ray sees
      const Vec3 q = p + n * eps;

      // Soft key shadow: a jittered direction inside a 4-degree cone around the key light.
      const double a1 = 2 * M_PI * rng.next(), rad = 0.07 * std::sqrt(rng.next());
      const Vec3 k = (key + rad * (std::cos(a1) * lights.keyAcross1 + std::sin(a1) * lights.keyAcross2)).normalized();
      const double keyTerm = std::max(0.0, n.dot(k)) * (occluded(q, k, 1e30) ? 0.0 : 1.0);
      const double fillTerm = std::max(0.0, n.dot(fill));
      // Ambient occlusion: one cosine-weighted ray of limited reach.
      const double a2 = 2 * M_PI * rng.next(), s2 = rng.next();
      const Vec3 u1 = orthogonal(n), u2 = n.cross(u1);
      const Vec3 h = (std::sqrt(s2) * (std::cos(a2) * u1 + std::sin(a2) * u2) + std::sqrt(1 - s2) * n).normalized();
      const double ao = occluded(q, h, 0.12 * size) ? 0.0 : 1.0;
      const double light = 0.30 * (0.35 + 0.65 * ao) + 0.62 * keyTerm + 0.22 * fillTerm;

      const double w = transmit * look.opacity;
      r += w * look.r * light;
      g += w * look.g * light;
      b += w * look.b * light;
      transmit *= 1.0 - look.opacity;
      origin = p + ray.direction * eps;
    }
    return Rgba{float(r + transmit), float(g + transmit), float(b + transmit), float(1.0 - transmit)};
  }
};

RayTracer::RayTracer(const geometry::Figure& figure) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.device = rtcNewDevice(nullptr);
  if (!m.device) throw RenderError("cannot create an Embree device");
  rtcSetDeviceErrorFunction(m.device, &Impl::onError, &m);
  m.all = rtcNewScene(m.device);
  m.opaque = rtcNewScene(m.device);
  rtcSetSceneBuildQuality(m.all, RTC_BUILD_QUALITY_HIGH);
  m.size = std::max(1e-9, figure.extent.size().norm());
  for (const geometry::Part& part : figure.parts) {
    if (part.mesh.empty()) continue;
    const unsigned id = m.attach(m.all, part.mesh);
    if (m.looks.size() <= id) m.looks.resize(id + 1);
    m.looks[id] = part.look;
    if (part.look.opacity >= 0.999f) m.attach(m.opaque, part.mesh);
  }
  rtcCommitScene(m.all);
  rtcCommitScene(m.opaque);
  m.check("building the scene");
}

RayTracer::~RayTracer() {
  if (impl_->all) rtcReleaseScene(impl_->all);
  if (impl_->opaque) rtcReleaseScene(impl_->opaque);
  if (impl_->device) rtcReleaseDevice(impl_->device);
}

bool RayTracer::traceOnly(const Ray& ray) const {
  RTCRayHit rh;
  return impl_->intersect(ray.origin, ray.direction, rh);
}

Image RayTracer::render(const Camera& camera, const RenderSettings& s, const Progress& progress, RenderStats* stats) const {
  s.validate();
  Image image(s.width, s.height);
  constexpr int kTile = 16;
  const int tilesX = (s.width + kTile - 1) / kTile, tilesY = (s.height + kTile - 1) / kTile;
  const int tiles = tilesX * tilesY;
  const int strata = static_cast<int>(std::ceil(std::sqrt(double(s.samplesPerPixel))));
  std::atomic<int> next{0}, done{0};
  std::atomic<std::uint64_t> totalRays{0};
  std::mutex progressMutex;
  std::atomic<bool> cancelled{false};

  const RayGenerator primary(camera, s.width, s.height);  // per render, not per ray
  const Impl::Lights lights(camera);
  const auto work = [&] {
    std::uint64_t rays = 0;
    for (int tile = next++; tile < tiles && !cancelled; tile = next++) {
      const int x0 = (tile % tilesX) * kTile, y0 = (tile / tilesX) * kTile;
      for (int y = y0; y < std::min(y0 + kTile, s.height); ++y)
        for (int x = x0; x < std::min(x0 + kTile, s.width); ++x) {
          double r = 0, g = 0, b = 0, a = 0;
          for (int k = 0; k < s.samplesPerPixel; ++k) {
            Sampler rng(static_cast<std::uint32_t>(y * s.width + x), static_cast<std::uint32_t>(k), s.seed);
            // Stratified: sample k jitters inside cell (k mod n, k div n) of an n x n grid.
            const double jx = ((k % strata) + rng.next()) / strata, jy = ((k / strata % strata) + rng.next()) / strata;
            const Rgba c = impl_->shade(primary.through(x + jx, y + jy), lights, rng, rays);
            r += c.r, g += c.g, b += c.b, a += c.a;
          }
          const double inv = 1.0 / s.samplesPerPixel;
          Rgba& px = image.at(x, y);
          px = Rgba{float(r * inv), float(g * inv), float(b * inv), float(a * inv)};
          if (s.transparentBackground && px.a > 0) {  // un-premultiply the white background away
            const float bg = 1.0f - px.a;
            px.r = (px.r - bg) / px.a, px.g = (px.g - bg) / px.a, px.b = (px.b - bg) / px.a;
          } else if (!s.transparentBackground) {
            px.a = 1.0f;
          }
        }
      const int d = ++done;
      if (progress || s.cancelled) {
        std::lock_guard<std::mutex> lock(progressMutex);
        if (progress) progress(double(d) / tiles);
        if (s.cancelled && s.cancelled()) cancelled = true;
      }
    }
    totalRays += rays;
  };
  const int threads = s.threads > 0 ? s.threads : std::max(1u, std::thread::hardware_concurrency());
  // Workers share the tiles; an exception in any of them (a progress callback's, say) is
  // carried out of the render, and every thread is joined whatever happens.
  std::exception_ptr failure;
  std::mutex failureMutex;
  const auto guarded = [&] {
    try {
      work();
    } catch (...) {
      std::lock_guard<std::mutex> lock(failureMutex);
      if (!failure) failure = std::current_exception();
      cancelled = true;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) {
    try {
      pool.emplace_back(guarded);
    } catch (const std::system_error&) {
      break;  // no more threads to be had (a busy machine): render with those there are
    }
  }
  guarded();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  if (cancelled) throw RenderCancelled();
  impl_->check("rendering");
  if (stats) {
    stats->cameraSamples = static_cast<std::uint64_t>(s.width) * s.height * s.samplesPerPixel;
    stats->rays = totalRays;
  }
  return image;
}

}  // namespace render
