#include "render/turntable.h"

#include "render/output_file.h"

#include <Eigen/Geometry>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

#include "render/png.h"
#include "render/video.h"

namespace render {

namespace fs = std::filesystem;

Camera orbitCamera(const Camera& base, int k, int frames) {
  const double angle = 2.0 * M_PI * k / frames;
  const Eigen::AngleAxisd turn(angle, base.up.normalized());
  Camera c = base;
  c.eye = base.target + turn * (base.eye - base.target);
  return c;
}

std::string writeFrames(int frames, const std::function<Image(int)>& frame, const std::string& output, bool alpha, const Progress& progress,
                        const std::function<void(const std::string&)>& note) {
  if (frames < 1 || frames > 100000) throw std::invalid_argument("the frame count must be between 1 and 100000, got " + std::to_string(frames));
  const std::string ext = fs::path(output).extension().string();
  const bool video = ext == ".mp4" || ext == ".gif";
  if (!video && !ext.empty()) throw ImageError(output + ": unknown output (use .mp4, .gif, or a folder for PNG frames)");
  const bool encode = video && ffmpegAvailable();
  const fs::path folder = video ? fs::path(output).replace_extension("") : fs::path(output);
  if (video && !encode && note) note("ffmpeg is not installed: writing PNG frames to " + folder.string() + " instead of " + output);
  if (encode) {
    // Frames go straight to ffmpeg as they are rendered; the encoder is made with the first
    // (its size). Any failure leaves no video: the encoder's temporary goes with it.
    checkReplaceable(output);
    std::unique_ptr<VideoEncoder> encoder;
    for (int k = 0; k < frames; ++k) {
      const Image image = frame(k);
      if (!encoder) encoder = std::make_unique<VideoEncoder>(output, image.width(), image.height(), 24.0);
      encoder->add(image);
      if (progress) progress(double(k + 1) / frames);
    }
    encoder->finish();
    return output;
  }
  makeOutputFolder(folder.string());
  for (int k = 0; k < frames; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame-%04d.png", k);
    writePng(frame(k), (folder / name).string(), alpha);
    if (progress) progress(double(k + 1) / frames);
  }
  // Frames of a longer earlier run would read as part of this one: they go.
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    int k = -1;
    char tail = 0;
    if (name.size() == 14 && std::sscanf(name.c_str(), "frame-%4d.png%c", &k, &tail) == 1 && k >= frames && it->is_regular_file(ec) && !it->is_symlink(ec))
      fs::remove(it->path(), ec);
  }
  return folder.string();
}

std::string renderTurntable(const RayTracer& tracer, const Camera& base, const RenderSettings& settings, int frames, const std::string& output,
                            const Progress& progress, const std::function<void(const std::string&)>& note,
                            const std::function<void(Image&, const Camera&)>& overlay) {
  settings.validate();
  const auto frame = [&](int k) {
    const Camera camera = orbitCamera(base, k, frames);
    Image image = tracer.render(camera, settings);
    if (overlay) overlay(image, camera);
    return image;
  };
  return writeFrames(frames, frame, output, settings.transparentBackground, progress, note);
}

}  // namespace render
