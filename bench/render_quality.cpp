// Render quality against time: each paper view at 1280x720 rendered once at a 256-sample
// reference (every pixel, every sample), then at each setting; prints the RMSE against the
// reference (8-bit sRGB levels, over every channel of every pixel), the mean samples a pixel
// took, the best wall time of a few renders on two threads, and the speed-up over the
// 16-sample render of every pixel, all from the same run.
//
//   render_quality [--quick] [--runs N]     --quick: 640x360, for a fast look

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "app/figures.h"
#include "render/ray_tracer.h"

namespace {

struct Setting {
  const char* name;
  int spp;
  double threshold;
};

double rmse(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (i % 4 == 3) continue;  // alpha is 255 everywhere on a white background
    const double d = double(a[i]) - double(b[i]);
    sum += d * d, ++n;
  }
  return std::sqrt(sum / double(n));
}

}  // namespace

int main(int argc, char** argv) {
  int width = 1280, height = 720, runs = 3;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick")) width = 640, height = 360, runs = 1;
    else if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
  }
  const std::vector<std::pair<std::string, std::string>> views = {{"fig10-tca-robot.yaml", "fig10-robot"}, {"fig3-three-wires.yaml", "fig5b-afs"}};
  const double defaultThreshold = render::RenderSettings::kDefaultNoiseThreshold;
  const std::vector<Setting> settings = {
      {"16 spp, every pixel", 16, 0.0},
      {"default (16 spp max, adaptive)", 16, defaultThreshold},
      {"32 spp max, adaptive", 32, defaultThreshold},
      {"16 spp max, threshold x2", 16, 2 * defaultThreshold},
      {"16 spp max, threshold x0.5", 16, 0.5 * defaultThreshold},
      {"8 spp, every pixel", 8, 0.0},
  };
  std::printf("# %dx%d, 2 threads, best of %d runs; RMSE in 8-bit sRGB levels against 256 spp on every pixel\n", width, height, runs);
  std::printf("%-16s %-32s %8s %10s %9s %8s\n", "view", "setting", "RMSE", "samples/px", "time_s", "speed-up");
  for (const auto& [file, viewName] : views) {
    const app::Scene scene = app::loadScene(std::string(FACT_SOURCE_DIR "/scenes/") + file);
    const fact::Analysis analysis = fact::analyze(scene.mechanism);
    const app::ViewSpec view = app::findView(scene, viewName);
    const geometry::Figure figure = app::figureFor(scene, analysis, view);
    const render::Camera camera = app::framedCamera(scene, view, figure, width, height);
    const render::RayTracer tracer(figure);
    render::RenderSettings s;
    s.width = width, s.height = height, s.threads = 2;
    s.samplesPerPixel = 256, s.noiseThreshold = 0.0;
    const std::vector<std::uint8_t> reference = tracer.render(camera, s).toSrgb8();
    double baseline = 0;
    for (const Setting& setting : settings) {
      s.samplesPerPixel = setting.spp, s.noiseThreshold = setting.threshold;
      double best = 1e30;
      render::RenderStats stats;
      std::vector<std::uint8_t> pixels;
      for (int r = 0; r < runs; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        pixels = tracer.render(camera, s, {}, &stats).toSrgb8();
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      }
      if (baseline == 0) baseline = best;
      std::printf("%-16s %-32s %8.3f %10.2f %9.3f %7.2fx\n", viewName.c_str(), setting.name, rmse(pixels, reference),
                  double(stats.cameraSamples) / (double(width) * height), best, baseline / best);
    }
  }
}
