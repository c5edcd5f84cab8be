// Render quality against time: each paper view at 1280x720 rendered once at a 256-sample
// reference (every pixel, every sample), then at each setting; prints the RMSE against the
// reference (8-bit sRGB levels, over every channel of every pixel), the mean samples a pixel
// took, the best wall time of a few renders on two threads, and the speed-up over the
// 16-sample render of every pixel, all from the same run.
//
//   render_quality [--quick] [--runs N] [--all]
//     --quick: 640x360, one run, for a fast look; --all: every view of every scene in
//     scenes/, not only Fig. 10 and Fig. 5(b)
// The last column says whether the default is within the noise of 16 samples in every
// pixel (RMSE at most 5 % above it).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "app/output/figures.h"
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
  bool all = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick")) width = 640, height = 360, runs = 1;
    else if (!std::strcmp(argv[i], "--all")) all = true;
    else if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
  }
  std::vector<std::pair<std::string, std::string>> views = {{"fig10-tca-robot.yaml", "fig10-robot"}, {"fig3-three-wires.yaml", "fig5b-afs"}};
  if (all) {
    views.clear();
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(FACT_SOURCE_DIR "/scenes"))
      if (e.path().extension() == ".yaml") files.push_back(e.path().filename().string());
    std::sort(files.begin(), files.end());
    for (const std::string& f : files)
      for (const app::ViewSpec& v : app::viewsOf(app::loadScene(std::string(FACT_SOURCE_DIR "/scenes/") + f))) views.emplace_back(f, v.name);
  }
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
  std::printf("%-34s %-32s %8s %10s %9s %8s\n", "view", "setting", "RMSE", "samples/px", "time_s", "speed-up");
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
    double baseline = 0, baselineError = 0;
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
      const double error = rmse(pixels, reference);
      if (baseline == 0) baseline = best, baselineError = error;
      const bool isDefault = setting.threshold == defaultThreshold && setting.spp == 16;
      std::printf("%-34s %-32s %8.3f %10.2f %9.3f %7.2fx%s\n", viewName.c_str(), setting.name, error, double(stats.cameraSamples) / (double(width) * height),
                  best, baseline / best, isDefault ? (error <= 1.05 * baselineError ? "  ok" : "  NOISIER") : "");
    }
  }
}
