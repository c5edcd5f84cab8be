// Fuzz harness: a mesh file as a scene's part is drawn, from import to the ray tracer. The
// first byte picks the format, the second the scale the scene gives it (mesh_units); the
// rest is the file. What a mesh can do to the renderer (a vertex Embree cannot trace, a
// camera framed on it) must come back as the tool's own error, never an abort.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "fuzz_input.h"
#include "geometry/figure.h"
#include "geometry/mesh.h"
#include "geometry/mesh_import.h"
#include "render/camera.h"
#include "render/ray_tracer.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  ::setenv("FACTSTUDIO_MESH_TIMEOUT_S", "0", 1);  // in this process, for coverage (mesh_fuzz.cpp)
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2 || size > 64 * 1024) return 0;
  static const char* kFormats[] = {".stl", ".obj", ".ply", ".gltf", ".glb"};
  static const double kScales[] = {1.0, 1e-3, 0.0254, 1e3, 1e9, 1e-9};
  static const std::string dir = std::filesystem::temp_directory_path().string();
  const std::string path = dir + "/fact-fuzz-render-" + std::to_string(::getpid()) + kFormats[data[0] % 5];
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data + 2, 1, size - 2, f);
    std::fclose(f);
  }
  fuzzing::run<geometry::MeshImportError, render::RenderError>([&] {
    geometry::Figure figure;
    const geometry::TriangleMesh mesh = geometry::importMesh(path, kScales[data[1] % 6]);
    figure.add("stage", mesh, geometry::style::kStage);
    figure.add("leg", geometry::cylinder(fact::Vec3(0.02, 0, 0), fact::Vec3(0.02, 0, 0.1), 0.003), geometry::style::kConstraint);
    // Framed on the mesh's box, as a view's camera is on its figure.
    Eigen::Vector3f lo = mesh.positions.front(), hi = lo;
    for (const geometry::Point3& p : mesh.positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const fact::Vec3 centre = 0.5 * (lo + hi).cast<double>();
    const double extent = std::max(1e-6, (hi - lo).cast<double>().norm());
    render::Camera camera;
    camera.target = centre;
    camera.eye = centre + fact::Vec3(1.2, -2.0, 1.0) * extent;
    const render::RayTracer tracer(figure);
    render::RenderSettings settings;
    settings.width = 8;
    settings.height = 6;
    settings.samplesPerPixel = 1;
    settings.threads = 1;
    (void)tracer.render(camera, settings);
  });
  std::remove(path.c_str());
  return 0;
}
