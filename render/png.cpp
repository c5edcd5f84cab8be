#include "render/png.h"

#include "render/output_file.h"

#include <png.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <unistd.h>

namespace render {
namespace {

void writeRgba(const std::uint8_t* rgba, int width, int height, int channels, const std::string& path, PngEffort effort = PngEffort::kSmall) {
  OutputFile out(path);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw ImageError(path + ": PNG encoding failed");
  }
  png_init_io(png, out.stream());
  if (effort == PngEffort::kFast) png_set_compression_level(png, 1);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, channels == 4 ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) png_write_row(png, const_cast<png_bytep>(rgba + static_cast<std::size_t>(y) * width * channels));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  out.commit();  // checks the writes reached the file (a full disk), then renames
}

}  // namespace

void writePng(const Image& image, const std::string& path, bool withAlpha, PngEffort effort) {
  std::vector<std::uint8_t> rgba = image.toSrgb8();
  if (withAlpha) return writeRgba(rgba.data(), image.width(), image.height(), 4, path, effort);
  // Composite over white: the paper's background.
  std::vector<std::uint8_t> rgb;
  rgb.reserve(rgba.size() / 4 * 3);
  for (std::size_t i = 0; i < rgba.size(); i += 4) {
    const int a = rgba[i + 3];
    for (int c = 0; c < 3; ++c) rgb.push_back(static_cast<std::uint8_t>((rgba[i + c] * a + 255 * (255 - a) + 127) / 255));
  }
  writeRgba(rgb.data(), image.width(), image.height(), 3, path, effort);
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
