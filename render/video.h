#pragma once
// Frame sequences to video with the ffmpeg command-line tool, when it is installed: raw
// frames go to ffmpeg through a pipe as they are rendered, never through files.

#include <memory>
#include <string>

#include "render/image.h"

namespace render {

/// True when an `ffmpeg` executable is on the PATH.
bool ffmpegAvailable();

/// One video being encoded: an ffmpeg process reading raw 8-bit sRGB RGBA frames on its
/// standard input, writing `output` (.mp4: H.264; .gif: palette-optimised GIF) to a
/// temporary beside it that finish() renames into place. Destroyed without finish(), it
/// stops ffmpeg and leaves nothing behind. Throws ImageError naming the output when ffmpeg
/// cannot start, stops early or fails.
class VideoEncoder {
 public:
  VideoEncoder(const std::string& output, int width, int height, double fps);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  /// The next frame, the size the encoder was made for.
  void add(const Image& frame);
  /// Ends the stream, waits for ffmpeg and commits the video.
  void finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace render
