#include "render/turntable.h"

#include "render/output_file.h"

#include <Eigen/Geometry>
#include <cstdio>
#include <filesystem>
#include <cstdlib>
#include <vector>
#include <cstring>
#include <cerrno>
#include <unistd.h>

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
  fs::path folder = video ? fs::path(output).replace_extension("") : fs::path(output);
  if (video && !encode && note) note("ffmpeg is not installed: writing PNG frames to " + folder.string() + " instead of " + output);
  if (encode) {
    // The frames go to a fresh private folder beside the video (mkdtemp: a name no one
    // can plant a link at), encoded, then removed.
    checkReplaceable(output);
    std::string pattern = (fs::path(output).parent_path() / ("." + fs::path(output).filename().string() + ".frames.XXXXXX")).string();
    std::vector<char> buf(pattern.begin(), pattern.end());
    buf.push_back('\0');
    if (!::mkdtemp(buf.data())) throw ImageError(output + ": cannot write here (" + std::string(std::strerror(errno)) + ")");
    folder = buf.data();
  } else {
    fs::create_directories(folder);
  }
  try {
    for (int k = 0; k < frames; ++k) {
      char name[32];
      std::snprintf(name, sizeof name, "frame-%04d.png", k);
      // Frames bound for the encoder are read once and deleted: fast zlib, not small files.
      writePng(frame(k), (folder / name).string(), alpha, encode ? PngEffort::kFast : PngEffort::kSmall);
      if (progress) progress(double(k + 1) / frames);
    }
    if (!encode) return folder.string();
    encodeVideo((folder / "frame-%04d.png").string(), 24.0, output);
  } catch (...) {
    if (encode) fs::remove_all(folder);
    throw;
  }
  fs::remove_all(folder);
  return output;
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
