#include <GL/osmesa.h>

#include <GL/gl.h>
#include <dlfcn.h>

#include <cmath>
#include <mutex>
#include <string>
#include <vector>

#include "render/rasterizer.h"

namespace render {

namespace {

using fact::Vec3;

// OSMesa, and the LLVM it brings, is loaded at the first raster render rather than at
// start: most commands never rasterize, and loading it cost every one of them ~0.1 s and
// ~50 MiB. Each entry point is looked up once.
#define FACT_OSMESA_FUNCTIONS(X)                                                                                                        \
  X(OSMesaCreateContextExt) X(OSMesaMakeCurrent) X(OSMesaDestroyContext) X(OSMesaPixelStore) X(glViewport) X(glClearColor) X(glClear) \
  X(glEnable) X(glMatrixMode) X(glLoadIdentity) X(glOrtho) X(glFrustum) X(glLoadMatrixd) X(glLightModeli) X(glLightModelfv)          \
  X(glLightfv) X(glColorMaterial) X(glEnableClientState) X(glColor4f) X(glVertexPointer) X(glNormalPointer) X(glDrawArrays)          \
  X(glBlendFunc) X(glDepthMask) X(glFinish)

struct OsMesa {
#define FACT_DECLARE(name) decltype(&::name) name = nullptr;
  FACT_OSMESA_FUNCTIONS(FACT_DECLARE)
#undef FACT_DECLARE
};

const OsMesa& osmesa() {
  static const OsMesa lib = [] {
    void* handle = nullptr;
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"})
      if ((handle = ::dlopen(name, RTLD_NOW | RTLD_LOCAL))) break;
    if (!handle) throw RenderError(std::string("cannot load OSMesa for the raster preview (") + ::dlerror() + "): install libosmesa6, or use the ray tracer");
    OsMesa l;
#define FACT_LOAD(name)                                                                               \
  l.name = reinterpret_cast<decltype(&::name)>(::dlsym(handle, #name));                               \
  if (!l.name) throw RenderError("cannot load OSMesa for the raster preview: it has no " #name);
    FACT_OSMESA_FUNCTIONS(FACT_LOAD)
#undef FACT_LOAD
    return l;  // the library stays loaded for the life of the process
  }();
  return lib;
}

// Flat-shaded triangle soup of one part: positions and face normals per corner.
struct Batch {
  std::vector<float> positions, normals;
  geometry::Appearance look;
};

Batch batchOf(const geometry::Part& part) {
  Batch b;
  b.look = part.look;
  for (const auto& t : part.mesh.triangles) {
    const Eigen::Vector3f a = part.mesh.positions[t[0]], p = part.mesh.positions[t[1]], c = part.mesh.positions[t[2]];
    Eigen::Vector3f n = (p - a).cross(c - a);
    if (n.norm() > 0) n.normalize();
    for (const Eigen::Vector3f* v : {&a, &p, &c}) {
      b.positions.insert(b.positions.end(), {v->x(), v->y(), v->z()});
      b.normals.insert(b.normals.end(), {n.x(), n.y(), n.z()});
    }
  }
  return b;
}

// OSMesa keeps one current context per thread; serialise renders to be safe.
std::mutex& glMutex() {
  static std::mutex m;
  return m;
}

}  // namespace

struct Rasterizer::Impl {
  std::vector<Batch> opaque, translucent;
  geometry::ExtentBox extent;
};

Rasterizer::Rasterizer(const geometry::Figure& figure) : impl_(std::make_unique<Impl>()) {
  impl_->extent = figure.extent;
  for (const auto& part : figure.parts) {
    if (part.mesh.empty()) continue;
    (part.look.opacity >= 0.999f ? impl_->opaque : impl_->translucent).push_back(batchOf(part));
  }
}

Rasterizer::~Rasterizer() = default;

Image Rasterizer::render(const Camera& cam, const RenderSettings& s) const {
  s.validate();
  std::lock_guard<std::mutex> lock(glMutex());
  const OsMesa& gl = osmesa();
  OSMesaContext ctx = gl.OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!ctx) throw RenderError("cannot create an OSMesa context");
  std::vector<unsigned char> buffer(static_cast<std::size_t>(s.width) * s.height * 4);
  if (!gl.OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, s.width, s.height)) {
    gl.OSMesaDestroyContext(ctx);
    throw RenderError("cannot make the OSMesa context current");
  }
  gl.OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 at the top, as in Image

  gl.glViewport(0, 0, s.width, s.height);
  gl.glClearColor(1, 1, 1, s.transparentBackground ? 0 : 1);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glEnable(GL_DEPTH_TEST);

  // Projection and view from the same camera model as the ray tracer.
  const Vec3 f = (cam.target - cam.eye).normalized();
  Vec3 r = f.cross(cam.up);
  r.normalize();
  const Vec3 u = r.cross(f);
  const double dist = (cam.target - cam.eye).norm(), radius = 0.5 * impl_->extent.size().norm();
  // Depth range from the extent's bounding sphere (drawn parts stay near it).
  const double nearPlane = std::max(1e-3 * dist, dist - 2.0 * radius), zFar = dist + 4.0 * radius;
  const double aspect = double(s.width) / s.height;
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  if (cam.orthographic()) {
    const double h = 0.5 * cam.orthoHeight;
    gl.glOrtho(-h * aspect, h * aspect, -h, h, nearPlane, zFar);
  } else {
    const double t = std::tan(0.5 * cam.fovDegrees * M_PI / 180.0) * nearPlane;
    gl.glFrustum(-t * aspect, t * aspect, -t, t, nearPlane, zFar);
  }
  gl.glMatrixMode(GL_MODELVIEW);
  const double view[16] = {r.x(), u.x(), -f.x(), 0, r.y(), u.y(), -f.y(), 0, r.z(), u.z(), -f.z(), 0,
                           -r.dot(cam.eye), -u.dot(cam.eye), f.dot(cam.eye), 1};
  gl.glLoadMatrixd(view);

  // Lights fixed to the camera, as in the ray tracer: a key from the upper left, a fill.
  gl.glEnable(GL_LIGHTING);
  gl.glEnable(GL_NORMALIZE);
  gl.glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  const GLfloat ambient[] = {0.30f, 0.30f, 0.30f, 1}, keyDiffuse[] = {0.62f, 0.62f, 0.62f, 1}, fillDiffuse[] = {0.22f, 0.22f, 0.22f, 1};
  gl.glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  const Vec3 key = (-f + 0.9 * u - 0.7 * r).normalized(), fill = (-f + 0.2 * u + 0.9 * r).normalized();
  const GLfloat keyDir[] = {float(key.x()), float(key.y()), float(key.z()), 0}, fillDir[] = {float(fill.x()), float(fill.y()), float(fill.z()), 0};
  gl.glEnable(GL_LIGHT0);
  gl.glLightfv(GL_LIGHT0, GL_POSITION, keyDir);  // world-space directions: the view matrix is loaded
  gl.glLightfv(GL_LIGHT0, GL_DIFFUSE, keyDiffuse);
  gl.glEnable(GL_LIGHT1);
  gl.glLightfv(GL_LIGHT1, GL_POSITION, fillDir);
  gl.glLightfv(GL_LIGHT1, GL_DIFFUSE, fillDiffuse);
  gl.glEnable(GL_COLOR_MATERIAL);
  gl.glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  gl.glEnableClientState(GL_VERTEX_ARRAY);
  gl.glEnableClientState(GL_NORMAL_ARRAY);

  const auto draw = [&gl](const Batch& b) {
    gl.glColor4f(b.look.r, b.look.g, b.look.b, b.look.opacity);
    gl.glVertexPointer(3, GL_FLOAT, 0, b.positions.data());
    gl.glNormalPointer(GL_FLOAT, 0, b.normals.data());
    gl.glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(b.positions.size() / 3));
  };
  for (const Batch& b : impl_->opaque) draw(b);
  gl.glEnable(GL_BLEND);
  gl.glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl.glDepthMask(GL_FALSE);
  for (const Batch& b : impl_->translucent) draw(b);
  gl.glDepthMask(GL_TRUE);
  gl.glFinish();

  Image img(s.width, s.height);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const unsigned char* p = &buffer[(static_cast<std::size_t>(y) * s.width + x) * 4];
      img.at(x, y) = Rgba{p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f, s.transparentBackground ? p[3] / 255.0f : 1.0f};
    }
  gl.OSMesaDestroyContext(ctx);
  return img;
}

}  // namespace render
