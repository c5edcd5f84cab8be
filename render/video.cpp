#include "render/video.h"

#include <cstdlib>
#include <filesystem>
#include <unistd.h>

#include "render/output_file.h"
#include "render/png.h"

namespace render {

namespace {
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace

bool ffmpegAvailable() { return std::system("command -v ffmpeg >/dev/null 2>&1") == 0; }

void encodeVideo(const std::string& pattern, double fps, const std::string& output) {
  const std::filesystem::path out(output);
  const std::string ext = out.extension().string();
  std::string filters;
  if (ext == ".gif")
    filters = " -vf 'split[a][b];[a]palettegen[p];[b][p]paletteuse'";
  else if (ext == ".mp4")
    filters = " -c:v libx264 -pix_fmt yuv420p -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2'";
  else
    throw ImageError(output + ": unknown video format (use .mp4 or .gif, or a folder for PNG frames)");
  // ffmpeg writes into our exclusive temporary (it picks the format by the suffix).
  OutputFile file(output, ext);
  file.closeStream();
  const std::string cmd = "ffmpeg -nostdin -y -loglevel error -framerate " + std::to_string(fps) + " -i " + quoted(pattern) + filters + " " +
                          quoted(file.temporaryPath()) + " </dev/null";
  if (std::system(cmd.c_str()) != 0) throw ImageError(output + ": ffmpeg could not encode the frames");
  file.commit();
}

}  // namespace render
