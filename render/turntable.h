#pragma once
// Turntables: the camera orbits the figure about a vertical axis through its target while
// the acceleration structure, built once, is reused for every frame.

#include <string>

#include "render/ray_tracer.h"

namespace render {

/// Camera k of `frames` around the orbit: `base` turned by 360 k / frames degrees about
/// base.up through base.target.
Camera orbitCamera(const Camera& base, int k, int frames);

/// Writes frames 0..frames-1 made by `frame` to `output`: a folder of PNG frames, or an
/// .mp4/.gif encoded with ffmpeg (a folder beside it when ffmpeg is missing, said through
/// `note`). Returns the path written.
std::string writeFrames(int frames, const std::function<Image(int)>& frame, const std::string& output, bool alpha, const Progress& progress,
                        const std::function<void(const std::string&)>& note);

/// Renders `frames` frames to `output`: a folder of PNG frames (frame-0000.png...), or an
/// .mp4/.gif encoded with ffmpeg. Without ffmpeg a video request falls back to a folder of
/// frames beside it (OUTPUT without its extension), and says so through `note`.
/// Returns the path written. `overlay`, when given, draws on each frame (its key and labels).
std::string renderTurntable(const RayTracer& tracer, const Camera& base, const RenderSettings& settings, int frames,
                            const std::string& output, const Progress& progress, const std::function<void(const std::string&)>& note,
                            const std::function<void(Image&, const Camera&)>& overlay = {});

}  // namespace render
