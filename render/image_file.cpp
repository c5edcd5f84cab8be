#include "render/image_file.h"

#include <jpeglib.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <vector>

#include "render/output_file.h"
#include "render/png.h"

namespace render {

std::optional<ImageFormat> imageFormatOf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".png") return ImageFormat::kPng;
  if (ext == ".jpg" || ext == ".jpeg") return ImageFormat::kJpeg;
  if (ext == ".pfm") return ImageFormat::kPfm;
  if (ext == ".svg") return ImageFormat::kSvg;
  if (ext == ".pdf") return ImageFormat::kPdf;
  return std::nullopt;
}

std::string imageFormatList() { return "png, jpg (or jpeg), pfm, svg, pdf"; }

namespace {

// libjpeg reports errors through a callback that must not return: it throws.
[[noreturn]] void jpegError(j_common_ptr info) {
  char message[JMSG_LENGTH_MAX];
  (*info->err->format_message)(info, message);
  throw ImageError(std::string("JPEG encoding failed: ") + message);
}

}  // namespace

void writeJpeg(const Image& image, const std::string& path, int quality) {
  const std::vector<std::uint8_t> rgba = image.toSrgb8();
  std::vector<JSAMPLE> rgb;
  rgb.reserve(rgba.size() / 4 * 3);
  for (std::size_t i = 0; i < rgba.size(); i += 4) {
    const int a = rgba[i + 3];
    for (int c = 0; c < 3; ++c) rgb.push_back(static_cast<JSAMPLE>((rgba[i + c] * a + 255 * (255 - a) + 127) / 255));
  }
  OutputFile out(path);
  jpeg_compress_struct cinfo{};
  jpeg_error_mgr jerr{};
  cinfo.err = jpeg_std_error(&jerr);
  jerr.error_exit = jpegError;
  try {
    jpeg_create_compress(&cinfo);
    jpeg_stdio_dest(&cinfo, out.stream());
    cinfo.image_width = static_cast<JDIMENSION>(image.width());
    cinfo.image_height = static_cast<JDIMENSION>(image.height());
    cinfo.input_components = 3;
    cinfo.in_color_space = JCS_RGB;
    jpeg_set_defaults(&cinfo);
    jpeg_set_quality(&cinfo, quality, TRUE);
    // No chroma subsampling: the paper's thin coloured lines keep their colour.
    for (int c = 0; c < 3; ++c) cinfo.comp_info[c].h_samp_factor = cinfo.comp_info[c].v_samp_factor = 1;
    jpeg_start_compress(&cinfo, TRUE);
    while (cinfo.next_scanline < cinfo.image_height) {
      JSAMPROW row = &rgb[static_cast<std::size_t>(cinfo.next_scanline) * static_cast<std::size_t>(image.width()) * 3];
      jpeg_write_scanlines(&cinfo, &row, 1);
    }
    jpeg_finish_compress(&cinfo);
    jpeg_destroy_compress(&cinfo);
  } catch (const ImageError& e) {
    jpeg_destroy_compress(&cinfo);
    throw ImageError(path + ": " + e.what());
  }
  out.commit();
}

void writePfm(const Image& image, const std::string& path) {
  OutputFile out(path);
  const int W = image.width(), H = image.height();
  const std::string header = "PF\n" + std::to_string(W) + " " + std::to_string(H) + "\n-1.0\n";  // negative scale: little-endian
  std::fwrite(header.data(), 1, header.size(), out.stream());
  std::vector<float> row(static_cast<std::size_t>(W) * 3);
  for (int y = H - 1; y >= 0; --y) {
    for (int x = 0; x < W; ++x) {
      const Rgba& p = image.at(x, y);
      const float a = std::clamp(p.a, 0.0f, 1.0f);
      // The colour over a white page, in linear light.
      row[3 * x + 0] = p.r * a + (1.0f - a);
      row[3 * x + 1] = p.g * a + (1.0f - a);
      row[3 * x + 2] = p.b * a + (1.0f - a);
    }
    static_assert(sizeof(float) == 4, "PFM holds IEEE single floats");
    static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the scale -1.0 above says the floats are little-endian");
    std::fwrite(row.data(), sizeof(float), row.size(), out.stream());
  }
  out.commit();
}

}  // namespace render
