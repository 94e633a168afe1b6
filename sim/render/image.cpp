#include "sim/render/image.hpp"

#include <png.h>

#include <algorithm>
#include <filesystem>

#include "sim/render/render_error.hpp"

namespace octamp::sim {

Image::Image(int width, int height, Rgb fill) : width_(width), height_(height) {
  if (width < 0 || height < 0) {
    throw RenderError("image size must not be negative, got " + std::to_string(width) + "x" +
                      std::to_string(height));
  }
  bytes_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
  for (std::size_t i = 0; i < bytes_.size(); i += 3) {
    bytes_[i] = fill.r;
    bytes_[i + 1] = fill.g;
    bytes_[i + 2] = fill.b;
  }
}

Rgb Image::at(int x, int y) const {
  const std::size_t i = (static_cast<std::size_t>(y) * width_ + x) * 3;
  return {bytes_[i], bytes_[i + 1], bytes_[i + 2]};
}

void Image::set(int x, int y, Rgb colour) {
  const std::size_t i = (static_cast<std::size_t>(y) * width_ + x) * 3;
  bytes_[i] = colour.r;
  bytes_[i + 1] = colour.g;
  bytes_[i + 2] = colour.b;
}

void Image::paste(const Image& source, int x, int y) {
  const int x0 = std::max(0, x);
  const int x1 = std::min(width_, x + source.width());
  if (x0 >= x1) return;
  const std::size_t run = static_cast<std::size_t>(x1 - x0) * 3;
  for (int row = std::max(0, y); row < std::min(height_, y + source.height()); ++row) {
    const std::uint8_t* from = &source.bytes_[(static_cast<std::size_t>(row - y) * source.width_ + (x0 - x)) * 3];
    std::copy_n(from, run, &bytes_[(static_cast<std::size_t>(row) * width_ + x0) * 3]);
  }
}

void Image::fill(int x, int y, int w, int h, Rgb colour) {
  for (int row = std::max(0, y); row < std::min(height_, y + h); ++row) {
    for (int col = std::max(0, x); col < std::min(width_, x + w); ++col) set(col, row, colour);
  }
}

Image Image::crop(int x, int y, int w, int h) const {
  if (x < 0 || y < 0 || w < 0 || h < 0 || x + w > width_ || y + h > height_) {
    throw RenderError("crop " + std::to_string(w) + "x" + std::to_string(h) + "+" + std::to_string(x) + "+" +
                      std::to_string(y) + " leaves the " + std::to_string(width_) + "x" +
                      std::to_string(height_) + " image");
  }
  Image out(w, h);
  out.paste(*this, -x, -y);
  return out;
}

// libpng's simplified API is used on purpose: it reports errors through png_image::message
// instead of longjmp, which would skip C++ destructors.
void write_png(const Image& image, const std::string& path, PngCompression compression) {
  if (image.empty()) throw RenderError("cannot write an empty image to " + path);
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  if (ec) throw RenderError("cannot create folder " + parent.string() + " for " + path + ": " + ec.message());

  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width());
  png.height = static_cast<png_uint_32>(image.height());
  png.format = PNG_FORMAT_RGB;  // 8-bit non-linear data: libpng writes the sRGB chunk for it
  if (compression == PngCompression::fast) png.flags |= PNG_IMAGE_FLAG_FAST;
  if (png_image_write_to_file(&png, path.c_str(), 0, image.bytes().data(), image.width() * 3, nullptr) == 0) {
    const std::string why = png.message;
    png_image_free(&png);
    throw RenderError("cannot write PNG " + path + ": " + why);
  }
}

Image read_png(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, path.c_str()) == 0) {
    const std::string why = png.message;
    png_image_free(&png);
    throw RenderError("cannot read PNG " + path + ": " + why);
  }
  png.format = PNG_FORMAT_RGB;
  Image image(static_cast<int>(png.width), static_cast<int>(png.height));
  const png_color white{255, 255, 255};  // background for images with alpha
  if (png_image_finish_read(&png, &white, image.bytes().data(), image.width() * 3, nullptr) == 0) {
    const std::string why = png.message;
    png_image_free(&png);
    throw RenderError("cannot decode PNG " + path + ": " + why);
  }
  return image;
}

std::optional<Rgb> uniform_colour(const Image& image) {
  if (image.empty()) return std::nullopt;
  const auto& b = image.bytes();
  for (std::size_t i = 3; i < b.size(); i += 3)
    if (b[i] != b[0] || b[i + 1] != b[1] || b[i + 2] != b[2]) return std::nullopt;
  return Rgb{b[0], b[1], b[2]};
}

}  // namespace octamp::sim
