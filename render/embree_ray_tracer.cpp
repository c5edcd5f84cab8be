#include <embree3/rtcore.h>

#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>

#include "render/ray_tracer_backend.h"
#include "render/sample_sequence.h"

namespace render {

namespace {

using V3 = Eigen::Vector3f;
constexpr int kPacket = 16;      // rays per Embree packet (rtcIntersect16)
constexpr int kTile = 16;        // tiles of 16 x 16 pixels, handed to threads
constexpr int kPassSamples = 4;  // samples a pixel takes per pass

// Sample k's points in pair `dimension` for a packet's lanes (a loop that vectorises).
inline void packetPoints(const std::uint32_t* key, const std::uint32_t* k, std::uint32_t dimension, float* u, float* v) {
  for (int i = 0; i < kPacket; ++i) {
    const sampling::UnitPair p = sampling::sequencePoint(key[i], k[i], dimension);
    u[i] = p.u, v[i] = p.v;
  }
}

// A unit vector's orthonormal complement without a square root or a branch on its size
// (Duff et al., "Building an orthonormal basis, revisited", JCGT 2017).
// Scalar in and out, so that the shading loop over a packet still vectorises.
inline void basisAround(float nx, float ny, float nz, float a[3], float b[3]) {
  const float sign = nz >= 0.0f ? 1.0f : -1.0f, p = -1.0f / (sign + nz), q = nx * ny * p;
  a[0] = 1.0f + sign * nx * nx * p, a[1] = sign * q, a[2] = -sign * nx;
  b[0] = q, b[1] = sign + ny * ny * p, b[2] = -ny;
}

// Runs job(tile) for every tile on `threads` threads (as many as can be had). An exception
// in any of them is carried out, and every thread is joined whatever happens.
void forEachTile(int tiles, int threads, std::atomic<bool>& cancelled, const std::function<void(int)>& job) {
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex failureMutex;
  const auto work = [&] {
    try {
      for (int tile = next++; tile < tiles && !cancelled; tile = next++) job(tile);
    } catch (...) {
      std::lock_guard<std::mutex> lock(failureMutex);
      if (!failure) failure = std::current_exception();
      cancelled = true;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) {
    try {
      pool.emplace_back(work);
    } catch (const std::system_error&) {
      break;  // no more threads to be had (a busy machine): render with those there are
    }
  }
  work();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

// A pixel's running sums: colour composited over white, and the brightness and coverage
// moments its error is estimated from.
struct PixelSums {
  float r = 0, g = 0, b = 0, a = 0;
  float y = 0, yy = 0, aa = 0;
  int n = 0;
  // The standard error of the mean of brightness or coverage, whichever is larger.
  float error() const {
    if (n < 2) return std::numeric_limits<float>::infinity();
    const float vy = std::max(0.0f, yy - y * y / float(n)) / float(n - 1), va = std::max(0.0f, aa - a * a / float(n)) / float(n - 1);
    return std::sqrt(std::max(vy, va) / float(n));
  }
};

struct Sample {
  int pixel;  // in the image, row-major
  int index;  // of the sample in the pixel's sequence
  int slot;   // of the pixel in its tile's sums
};

void record(RayLog* log, bool occlusion, bool coherent, const int* valid, const float* ox, const float* oy, const float* oz, const float* dx,
            const float* dy, const float* dz, const float* tfar) {
  RayLog::Packet p;
  p.occlusion = occlusion, p.coherent = coherent;
  for (int i = 0; i < kPacket; ++i) {
    p.valid[i] = valid[i];
    p.org[0][i] = ox[i], p.org[1][i] = oy[i], p.org[2][i] = oz[i];
    p.dir[0][i] = dx[i], p.dir[1][i] = dy[i], p.dir[2][i] = dz[i];
    p.tfar[i] = tfar[i];
  }
  log->packets.push_back(p);
}

}  // namespace

// The tracer itself, built in its own module (libfactstudio_embree.so) so that only the
// commands that ray-trace load Embree.
class EmbreeTracer final : public RayTracerBackend {
 public:
  explicit EmbreeTracer(const geometry::Figure& figure);
  ~EmbreeTracer() override;
  Image render(const Camera& camera, const RenderSettings& settings, const Progress& progress, RenderStats* stats, RayLog* log) const override;
  std::uint64_t traverse(const RayLog& log, int threads) const override;

 private:
  RTCDevice device = nullptr;
  RTCScene all = nullptr;     // camera rays see everything
  RTCScene opaque = nullptr;  // shadow and occlusion rays see only opaque parts
  std::vector<float> lookR, lookG, lookB, lookOpacity;  // by geometry id in `all`
  float size = 1.0f;                        // scene size, for ray offsets and AO distance
  std::string error;

  static void onError(void* self, RTCError, const char* message) { static_cast<EmbreeTracer*>(self)->error = message ? message : "unknown Embree error"; }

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

  // The camera's rays in single precision, from the generator's affine form.
  struct CameraRays {
    V3 origin0, originX, originY, direction0, directionX, directionY;
    explicit CameraRays(const RayGenerator& g) {
      const RayGenerator::Affine a = g.affine();
      origin0 = a.origin0.cast<float>(), originX = a.originX.cast<float>(), originY = a.originY.cast<float>();
      direction0 = a.direction0.cast<float>(), directionX = a.directionX.cast<float>(), directionY = a.directionY.cast<float>();
    }
  };

  // The lights stand where the camera puts them: the same for every sample of a render.
  struct Lights {
    V3 key, fill, keyAcross1, keyAcross2;
    explicit Lights(const Camera& cam) {
      const fact::Vec3 forward = (cam.target - cam.eye).normalized();
      const fact::Vec3 right = forward.cross(cam.up).normalized(), up = right.cross(forward);
      key = (-forward + 0.9 * up - 0.7 * right).normalized().cast<float>();  // upper left, behind the viewer
      fill = (-forward + 0.2 * up + 0.9 * right).normalized().cast<float>();
      float a[3], b[3];
      basisAround(key.x(), key.y(), key.z(), a, b);
      keyAcross1 = V3(a[0], a[1], a[2]), keyAcross2 = V3(b[0], b[1], b[2]);
    }
  };

  std::uint64_t shade(const Sample* samples, int count, const CameraRays& camera, const Lights& lights, std::uint32_t seed, PixelSums* sums, int width,
                      RayLog* log) const;
};

namespace {

// sin(2 pi u) and cos(2 pi u) for u in [0, 1), by the half angle in [-pi/2, pi/2) and
// Taylor polynomials (error below 1e-7): branch-free, so a loop over a packet vectorises.
inline void sinCosTurn(float u, float& s, float& c) {
  const float h = float(M_PI) * (u - 0.5f), h2 = h * h;
  const float sh = h * (1.0f + h2 * (-1.0f / 6 + h2 * (1.0f / 120 + h2 * (-1.0f / 5040 + h2 * (1.0f / 362880 + h2 * (-1.0f / 39916800))))));
  const float ch = 1.0f + h2 * (-0.5f + h2 * (1.0f / 24 + h2 * (-1.0f / 720 + h2 * (1.0f / 40320 + h2 * (-1.0f / 3628800 + h2 * (1.0f / 479001600))))));
  s = -2.0f * sh * ch;        // sin(2 pi u) = -sin(2 h)
  c = 2.0f * sh * sh - 1.0f;  // cos(2 pi u) = -cos(2 h)
}

}  // namespace

// Up to sixteen camera samples, traced together: front-to-back compositing through
// translucent layers, with a soft key shadow and one ambient-occlusion ray per layer. Adds
// each sample's colour to its pixel's sums; returns the rays cast. Every lane's arithmetic is
// written as a loop over the packet without branches, so that it vectorises (and is compiled
// for the wider vector units where the processor has them).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
std::uint64_t EmbreeTracer::shade(const Sample* samples, int count, const CameraRays& camera, const Lights& lights, std::uint32_t seed, PixelSums* sums,
                                     int width, RayLog* log) const {
  alignas(64) RTCRayHit16 rh;
  alignas(64) RTCRay16 shadow, occlusion;
  alignas(64) int alive[kPacket];  // Embree wants 16-wide valid masks on 64 bytes
  alignas(64) int hit[kPacket];
  alignas(64) int lit[kPacket];  // hit, and facing the key light: a shadow ray can change the pixel
  alignas(64) float ox[kPacket], oy[kPacket], oz[kPacket], dx[kPacket], dy[kPacket], dz[kPacket];
  alignas(64) float nx[kPacket], ny[kPacket], nz[kPacket], px[kPacket], py[kPacket], pz[kPacket];
  alignas(64) float r[kPacket] = {}, g[kPacket] = {}, b[kPacket] = {}, transmit[kPacket];
  alignas(64) float u[kPacket], v[kPacket], cu[kPacket], cv[kPacket];
  alignas(64) std::uint32_t key[kPacket], index[kPacket];
  const float inf = std::numeric_limits<float>::infinity();
  for (int i = 0; i < kPacket; ++i) {
    const Sample& sample = samples[i < count ? i : 0];  // spare lanes repeat the first, masked off
    key[i] = sampling::pixelKey(static_cast<std::uint32_t>(sample.pixel), seed);
    index[i] = static_cast<std::uint32_t>(sample.index);
    alive[i] = i < count ? -1 : 0;
    transmit[i] = 1.0f;
    px[i] = float(sample.pixel % width), py[i] = float(sample.pixel / width);
  }
  packetPoints(key, index, 0, u, v);
  for (int i = 0; i < kPacket; ++i) {
    const float x = px[i] + u[i], y = py[i] + v[i];
    ox[i] = camera.origin0.x() + x * camera.originX.x() + y * camera.originY.x();
    oy[i] = camera.origin0.y() + x * camera.originX.y() + y * camera.originY.y();
    oz[i] = camera.origin0.z() + x * camera.originX.z() + y * camera.originY.z();
    const float ex = camera.direction0.x() + x * camera.directionX.x() + y * camera.directionY.x();
    const float ey = camera.direction0.y() + x * camera.directionX.y() + y * camera.directionY.y();
    const float ez = camera.direction0.z() + x * camera.directionX.z() + y * camera.directionY.z();
    const float inv = 1.0f / std::sqrt(ex * ex + ey * ey + ez * ez);
    dx[i] = ex * inv, dy[i] = ey * inv, dz[i] = ez * inv;
  }
  const float eps = 1e-4f * size, reach = 0.12f * size;
  const V3 keyDir = lights.key, across1 = lights.keyAcross1, across2 = lights.keyAcross2, fill = lights.fill;
  std::uint64_t rays = 0;
  for (int layer = 0; layer < 8; ++layer) {
    int active = 0;
    for (int i = 0; i < kPacket; ++i) active += alive[i] != 0;
    if (active == 0) break;
    for (int i = 0; i < kPacket; ++i) {
      rh.ray.org_x[i] = ox[i], rh.ray.org_y[i] = oy[i], rh.ray.org_z[i] = oz[i];
      rh.ray.dir_x[i] = dx[i], rh.ray.dir_y[i] = dy[i], rh.ray.dir_z[i] = dz[i];
      rh.ray.tnear[i] = 0.0f, rh.ray.tfar[i] = inf, rh.ray.time[i] = 0.0f;
      rh.ray.mask[i] = ~0u, rh.ray.id[i] = 0, rh.ray.flags[i] = 0;
      rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID, rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    // Camera rays of neighbouring samples leave side by side; behind a translucent sheet
    // they are fewer, and Embree is told so.
    ctx.flags = layer == 0 ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    if (log) record(log, false, layer == 0, alive, rh.ray.org_x, rh.ray.org_y, rh.ray.org_z, rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z, rh.ray.tfar);
    rtcIntersect16(alive, all, &ctx, &rh);
    rays += static_cast<std::uint64_t>(active);

    int hits = 0;
    for (int i = 0; i < kPacket; ++i) {
      hit[i] = alive[i] && rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID ? -1 : 0;
      hits += hit[i] != 0;
    }
    if (hits == 0) break;
    // The surface each lane hit, its normal facing the ray, and the shadow and occlusion
    // rays from just above it (lanes that missed get a harmless ray, masked off).
    packetPoints(key, index, 1 + 2 * static_cast<std::uint32_t>(layer), cu, cv);
    packetPoints(key, index, 2 + 2 * static_cast<std::uint32_t>(layer), u, v);
    for (int i = 0; i < kPacket; ++i) {
      // Selects, not branches: a lane that missed computes with a stand-in normal.
      const bool h = hit[i] != 0;
      const float t = h ? rh.ray.tfar[i] : 0.0f;
      px[i] = ox[i] + dx[i] * t, py[i] = oy[i] + dy[i] * t, pz[i] = oz[i] + dz[i] * t;
      const float gx = rh.hit.Ng_x[i], gy = rh.hit.Ng_y[i], gz = rh.hit.Ng_z[i], len2 = gx * gx + gy * gy + gz * gz;
      const bool usable = h & (len2 > 0.0f);
      const float facing = gx * dx[i] + gy * dy[i] + gz * dz[i] > 0.0f ? -1.0f : 1.0f;  // shade the side the ray sees
      const float inv = usable ? facing / std::sqrt(usable ? len2 : 1.0f) : 0.0f;
      const float mx = gx * inv, my = gy * inv, mz = usable ? gz * inv : 1.0f;
      nx[i] = mx, ny[i] = my, nz[i] = mz;
      const float qx = px[i] + mx * eps, qy = py[i] + my * eps, qz = pz[i] + mz * eps;
      // Soft key shadow: a direction inside a 4-degree cone around the key light.
      float s1, c1;
      sinCosTurn(cu[i], s1, c1);
      const float rad = 0.07f * std::sqrt(cv[i]);
      float kx = keyDir.x() + rad * (c1 * across1.x() + s1 * across2.x());
      float ky = keyDir.y() + rad * (c1 * across1.y() + s1 * across2.y());
      float kz = keyDir.z() + rad * (c1 * across1.z() + s1 * across2.z());
      const float kinv = 1.0f / std::sqrt(kx * kx + ky * ky + kz * kz);
      kx *= kinv, ky *= kinv, kz *= kinv;
      // Ambient occlusion: one cosine-weighted ray of limited reach, in a basis around the
      // normal (Duff et al. 2017); unit length by construction.
      float across[3], along[3];
      basisAround(mx, my, mz, across, along);
      const float ax = across[0], ay = across[1], az = across[2], bx = along[0], by = along[1], bz = along[2];
      float s2, c2;
      sinCosTurn(u[i], s2, c2);
      const float radial = std::sqrt(v[i]), up = std::sqrt(1.0f - v[i]);
      shadow.org_x[i] = occlusion.org_x[i] = qx, shadow.org_y[i] = occlusion.org_y[i] = qy, shadow.org_z[i] = occlusion.org_z[i] = qz;
      shadow.dir_x[i] = kx, shadow.dir_y[i] = ky, shadow.dir_z[i] = kz;
      occlusion.dir_x[i] = radial * (c2 * ax + s2 * bx) + up * mx;
      occlusion.dir_y[i] = radial * (c2 * ay + s2 * by) + up * my;
      occlusion.dir_z[i] = radial * (c2 * az + s2 * bz) + up * mz;
      shadow.tnear[i] = occlusion.tnear[i] = 0.0f, shadow.time[i] = occlusion.time[i] = 0.0f;
      shadow.mask[i] = occlusion.mask[i] = ~0u, shadow.id[i] = occlusion.id[i] = 0, shadow.flags[i] = occlusion.flags[i] = 0;
      shadow.tfar[i] = 1e30f, occlusion.tfar[i] = reach;
      lit[i] = (h & (mx * kx + my * ky + mz * kz > 0.0f)) ? -1 : 0;
    }
    int lits = 0;
    for (int i = 0; i < kPacket; ++i) lits += lit[i] != 0;
    RTCIntersectContext coherent, incoherent;
    rtcInitIntersectContext(&coherent);
    rtcInitIntersectContext(&incoherent);
    coherent.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // all toward the key light
    incoherent.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    if (log) {
      if (lits > 0) record(log, true, true, lit, shadow.org_x, shadow.org_y, shadow.org_z, shadow.dir_x, shadow.dir_y, shadow.dir_z, shadow.tfar);
      record(log, true, false, hit, occlusion.org_x, occlusion.org_y, occlusion.org_z, occlusion.dir_x, occlusion.dir_y, occlusion.dir_z, occlusion.tfar);
    }
    // A surface turned from the key light is unlit whatever stands between: no shadow ray.
    if (lits > 0) rtcOccluded16(lit, opaque, &coherent, &shadow);
    rtcOccluded16(hit, opaque, &incoherent, &occlusion);
    rays += static_cast<std::uint64_t>(lits + hits);
    for (int i = 0; i < kPacket; ++i) {
      const bool h = hit[i] != 0;
      const unsigned id = h ? rh.hit.geomID[i] : 0u;
      const float lr = lookR[id], lg = lookG[id], lb = lookB[id], opacity = h ? lookOpacity[id] : 0.0f;  // loads stay in range
      const float keyTerm = shadow.tfar[i] < 0.0f ? 0.0f : std::max(0.0f, nx[i] * shadow.dir_x[i] + ny[i] * shadow.dir_y[i] + nz[i] * shadow.dir_z[i]);
      const float fillTerm = std::max(0.0f, nx[i] * fill.x() + ny[i] * fill.y() + nz[i] * fill.z());
      const float ao = occlusion.tfar[i] < 0.0f ? 0.0f : 1.0f;  // Embree sets tfar to -inf on a hit
      const float light = 0.30f * (0.35f + 0.65f * ao) + 0.62f * keyTerm + 0.22f * fillTerm;
      const float w = transmit[i] * opacity;
      r[i] += w * lr * light, g[i] += w * lg * light, b[i] += w * lb * light;
      transmit[i] *= 1.0f - opacity;
      ox[i] = px[i] + dx[i] * eps, oy[i] = py[i] + dy[i] * eps, oz[i] = pz[i] + dz[i] * eps;
      alive[i] = (h & (transmit[i] > 1e-3f)) ? -1 : 0;
    }
  }
  for (int i = 0; i < count; ++i) {
    PixelSums& sum = sums[samples[i].slot];
    const float cr = r[i] + transmit[i], cg = g[i] + transmit[i], cb = b[i] + transmit[i], ca = 1.0f - transmit[i];
    const float y = 0.2126f * cr + 0.7152f * cg + 0.0722f * cb;
    sum.r += cr, sum.g += cg, sum.b += cb, sum.a += ca;
    sum.y += y, sum.yy += y * y, sum.aa += ca * ca;
    ++sum.n;
  }
  return rays;
}

EmbreeTracer::EmbreeTracer(const geometry::Figure& figure) {
  EmbreeTracer& m = *this;
  m.device = rtcNewDevice(nullptr);
  if (!m.device) throw RenderError("cannot create an Embree device");
  rtcSetDeviceErrorFunction(m.device, &EmbreeTracer::onError, &m);
  m.all = rtcNewScene(m.device);
  m.opaque = rtcNewScene(m.device);
  rtcSetSceneBuildQuality(m.all, RTC_BUILD_QUALITY_HIGH);
  rtcSetSceneBuildQuality(m.opaque, RTC_BUILD_QUALITY_HIGH);
  m.size = float(std::max(1e-9, figure.extent.size().norm()));
  for (const geometry::Part& part : figure.parts) {
    if (part.mesh.empty()) continue;
    const unsigned id = m.attach(m.all, part.mesh);
    if (m.lookR.size() <= id) m.lookR.resize(id + 1), m.lookG.resize(id + 1), m.lookB.resize(id + 1), m.lookOpacity.resize(id + 1);
    m.lookR[id] = part.look.r, m.lookG[id] = part.look.g, m.lookB[id] = part.look.b, m.lookOpacity[id] = part.look.opacity;
    if (part.look.opacity >= 0.999f) m.attach(m.opaque, part.mesh);
  }
  if (m.lookR.empty()) m.lookR.resize(1), m.lookG.resize(1), m.lookB.resize(1), m.lookOpacity.resize(1);  // read (masked) by lanes that miss
  rtcCommitScene(m.all);
  rtcCommitScene(m.opaque);
  m.check("building the scene");
}

EmbreeTracer::~EmbreeTracer() {
  if (all) rtcReleaseScene(all);
  if (opaque) rtcReleaseScene(opaque);
  if (device) rtcReleaseDevice(device);
}

Image EmbreeTracer::render(const Camera& camera, const RenderSettings& s, const Progress& progress, RenderStats* stats, RayLog* log) const {
  const int tilesX = (s.width + kTile - 1) / kTile, tilesY = (s.height + kTile - 1) / kTile, tiles = tilesX * tilesY;
  const int passes = (s.samplesPerPixel + kPassSamples - 1) / kPassSamples;
  const int threads = log ? 1 : s.threads > 0 ? s.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  Image image(s.width, s.height);
  std::atomic<bool> cancelled{false};
  std::atomic<std::uint64_t> totalRays{0}, totalSamples{0};
  std::mutex progressMutex;
  int done = 0;

  const CameraRays primary(RayGenerator(camera, s.width, s.height));  // per render, not per ray
  const Lights lights(camera);
  // A tile takes all its passes at once, its sums in the cache; which of its pixels go on
  // after a pass depends only on the tile itself, so tiles are independent of threads.
  forEachTile(tiles, threads, cancelled, [&](int tile) {
    const int x0 = (tile % tilesX) * kTile, y0 = (tile / tilesX) * kTile;
    const int w = std::min(kTile, s.width - x0), h = std::min(kTile, s.height - y0);
    PixelSums sums[kTile * kTile];
    bool going[kTile * kTile], noisy[kTile * kTile];
    std::fill(going, going + kTile * kTile, true);
    std::vector<Sample> work;
    work.reserve(kTile * kTile * kPassSamples);
    std::uint64_t rays = 0, samples = 0;
    for (int pass = 0; pass < passes; ++pass) {
      // This pass's samples, a 4 x 4 block of pixels at a time so that a packet's rays
      // leave the camera side by side.
      const int first = pass * kPassSamples, last = std::min(s.samplesPerPixel, first + kPassSamples);
      work.clear();
      for (int by = 0; by < h; by += 4)
        for (int bx = 0; bx < w; bx += 4)
          for (int k = first; k < last; ++k)
            for (int y = by; y < std::min(by + 4, h); ++y)
              for (int x = bx; x < std::min(bx + 4, w); ++x)
                if (going[y * kTile + x]) work.push_back({(y0 + y) * s.width + x0 + x, k, y * kTile + x});
      if (work.empty()) break;
      for (std::size_t i = 0; i < work.size(); i += kPacket)
        rays += shade(work.data() + i, static_cast<int>(std::min<std::size_t>(kPacket, work.size() - i)), primary, lights, s.seed, sums, s.width, log);
      samples += work.size();
      if (s.noiseThreshold <= 0.0) continue;
      // Which pixels go on: those whose own estimate, or a neighbour's in the tile, is still
      // noisy (a neighbour's noise is an edge this pixel's samples may have missed). Four
      // samples that saw something are too few to trust their own spread (four unshadowed
      // occlusion rays say nothing of the fifth): only empty background stops after one pass.
      for (int i = 0; i < kTile * kTile; ++i)
        noisy[i] = going[i] && (sums[i].error() >= float(s.noiseThreshold) || (sums[i].n < 2 * kPassSamples && sums[i].a > 0.0f));
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          bool& g = going[y * kTile + x];
          bool any = false;
          for (int v = std::max(0, y - 1); v <= std::min(h - 1, y + 1); ++v)
            for (int u = std::max(0, x - 1); u <= std::min(w - 1, x + 1); ++u) any = any || noisy[v * kTile + u];
          g = g && any;
        }
    }
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const PixelSums& sum = sums[y * kTile + x];
        const float inv = 1.0f / float(sum.n);
        Rgba& px = image.at(x0 + x, y0 + y);
        px = Rgba{sum.r * inv, sum.g * inv, sum.b * inv, sum.a * inv};
        if (s.transparentBackground && px.a > 0) {  // un-premultiply the white background away
          const float bg = 1.0f - px.a;
          px.r = (px.r - bg) / px.a, px.g = (px.g - bg) / px.a, px.b = (px.b - bg) / px.a;
        } else if (!s.transparentBackground) {
          px.a = 1.0f;
        }
      }
    totalRays += rays;
    totalSamples += samples;
    if (progress || s.cancelled) {
      std::lock_guard<std::mutex> lock(progressMutex);
      ++done;
      if (progress) progress(double(done) / tiles);
      if (s.cancelled && s.cancelled()) cancelled = true;
    }
  });
  if (cancelled) throw RenderCancelled();
  check("rendering");
  if (stats) {
    stats->cameraSamples = totalSamples;
    stats->rays = totalRays;
  }
  return image;
}

std::uint64_t EmbreeTracer::traverse(const RayLog& log, int threads) const {
  constexpr int kChunk = 256;
  const int chunks = static_cast<int>((log.packets.size() + kChunk - 1) / kChunk);
  std::atomic<std::uint64_t> hits{0};
  std::atomic<bool> stop{false};
  forEachTile(chunks, std::max(1, threads), stop, [&](int chunk) {
    std::uint64_t h = 0;
    const std::size_t end = std::min(log.packets.size(), std::size_t(chunk + 1) * kChunk);
    for (std::size_t p = std::size_t(chunk) * kChunk; p < end; ++p) {
      const RayLog::Packet& in = log.packets[p];
      RTCIntersectContext ctx;
      rtcInitIntersectContext(&ctx);
      ctx.flags = in.coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
      alignas(64) RTCRayHit16 rh;
      RTCRay16& ray = rh.ray;
      for (int i = 0; i < kPacket; ++i) {
        ray.org_x[i] = in.org[0][i], ray.org_y[i] = in.org[1][i], ray.org_z[i] = in.org[2][i];
        ray.dir_x[i] = in.dir[0][i], ray.dir_y[i] = in.dir[1][i], ray.dir_z[i] = in.dir[2][i];
        ray.tnear[i] = 0.0f, ray.tfar[i] = in.tfar[i], ray.time[i] = 0.0f, ray.mask[i] = ~0u, ray.id[i] = 0, ray.flags[i] = 0;
        rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID, rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
      }
      if (in.occlusion) {
        rtcOccluded16(in.valid, opaque, &ctx, &ray);
        for (int i = 0; i < kPacket; ++i) h += in.valid[i] && ray.tfar[i] < 0.0f;
      } else {
        rtcIntersect16(in.valid, all, &ctx, &rh);
        for (int i = 0; i < kPacket; ++i) h += in.valid[i] && rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
      }
    }
    hits += h;
  });
  return hits;
}

}  // namespace render

// The module's entry point (the only symbol it exports).
extern "C" __attribute__((visibility("default"))) render::RayTracerBackend* factstudio_make_embree_tracer(const geometry::Figure& figure) {
  return new render::EmbreeTracer(figure);
}
