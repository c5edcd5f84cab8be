#include "render/png.h"

#include "render/output_file.h"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>
#include <unistd.h>

namespace render {
namespace {

void writeRgba(const std::uint8_t* rgba, int width, int height, int channels, const std::string& path, PngEffort effort = PngEffort::kSmall, double dpi = 0) {
  OutputFile out(path);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    // libpng's writer stops at a short fwrite: say why, as the system says it.
    const int err = errno;
    const bool writeFailed = std::ferror(out.stream());
    png_destroy_write_struct(&png, &info);
    if (writeFailed) throw ImageError(path + ": write failed (" + std::strerror(err) + "); nothing was written there");
    throw ImageError(path + ": PNG encoding failed");
  }
  png_init_io(png, out.stream());
  if (effort == PngEffort::kFast) png_set_compression_level(png, 1);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, channels == 4 ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  if (dpi > 0) {
    const auto perMetre = static_cast<png_uint_32>(std::lround(dpi / 0.0254));
    png_set_pHYs(png, info, perMetre, perMetre, PNG_RESOLUTION_METER);
  }
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) png_write_row(png, const_cast<png_bytep>(rgba + static_cast<std::size_t>(y) * width * channels));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  out.commit();  // checks the writes reached the file (a full disk), then renames
}

}  // namespace

std::vector<std::uint8_t> srgbOverWhite(const Image& image) {
  const std::vector<std::uint8_t> rgba = image.toSrgb8();
  std::vector<std::uint8_t> rgb;
  rgb.reserve(rgba.size() / 4 * 3);
  for (std::size_t i = 0; i < rgba.size(); i += 4) {
    const int a = rgba[i + 3];
    for (int c = 0; c < 3; ++c) rgb.push_back(static_cast<std::uint8_t>((rgba[i + c] * a + 255 * (255 - a) + 127) / 255));
  }
  return rgb;
}

void writePng(const Image& image, const std::string& path, bool withAlpha, PngEffort effort, double dpi) {
  if (withAlpha) return writeRgba(image.toSrgb8().data(), image.width(), image.height(), 4, path, effort, dpi);
  writeRgba(srgbOverWhite(image).data(), image.width(), image.height(), 3, path, effort, dpi);
}

std::string encodePng(const Image& image, bool withAlpha) {
  const std::vector<std::uint8_t> bytes = withAlpha ? image.toSrgb8() : srgbOverWhite(image);
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  img.width = static_cast<png_uint_32>(image.width());
  img.height = static_cast<png_uint_32>(image.height());
  img.format = withAlpha ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB;
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&img, nullptr, &size, 0, bytes.data(), 0, nullptr)) throw ImageError("PNG encoding failed");
  std::string out(size, '\0');
  if (!png_image_write_to_memory(&img, out.data(), &size, 0, bytes.data(), 0, nullptr)) throw ImageError("PNG encoding failed");
  out.resize(size);
  return out;
}

void writePng(const Png& png, const std::string& path) { writeRgba(png.rgba.data(), png.width, png.height, 4, path); }

Png readPng(const std::string& path) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str())) {
    const std::string why = img.message[0] ? img.message : "unreadable";
    png_image_free(&img);
    if (!std::filesystem::exists(path)) throw ImageError(path + ": no such file");
    throw ImageError(path + ": not a readable PNG (" + why + ")");
  }
  // The header's size, before a byte is decoded: a 69-byte file can claim 60000 x 60000
  // pixels, 14 GB to decode. Images FACT Studio reads are ones it renders (16384 a side).
  if (img.width > kMaxPngSide || img.height > kMaxPngSide || std::uint64_t(img.width) * img.height > kMaxPngPixels) {
    const std::string size = std::to_string(img.width) + "x" + std::to_string(img.height);
    png_image_free(&img);
    throw ImageError(path + ": the PNG says it is " + size + " pixels, over the limit of " + std::to_string(kMaxPngSide) + " a side and " +
                     std::to_string(kMaxPngPixels / 1000000) + " million pixels");
  }
  img.format = PNG_FORMAT_RGBA;
  Png out;
  out.width = static_cast<int>(img.width);
  out.height = static_cast<int>(img.height);
  out.rgba.resize(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, out.rgba.data(), 0, nullptr)) {
    const std::string why = img.message;
    png_image_free(&img);
    throw ImageError(path + ": corrupt PNG (" + why + ")");
  }
  return out;
}

}  // namespace render
