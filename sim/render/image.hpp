#pragma once
// 8-bit RGB images, top row first, as written to PNG; plus PNG file I/O (libpng, sRGB tagged).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace octamp::sim {

/// One 8-bit sRGB colour.
struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;

  friend bool operator==(const Rgb&, const Rgb&) = default;
};

/// A packed RGB raster whose first row is the top of the picture (unlike GL's bottom-up rows).
/// Value type: copies and moves freely.
class Image {
 public:
  Image() = default;
  /// @throws RenderError when a dimension is negative.
  Image(int width, int height, Rgb fill = {});

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  [[nodiscard]] bool empty() const { return width_ == 0 || height_ == 0; }

  /// Pixel in column x, row y (row 0 at the top). @pre 0 <= x < width, 0 <= y < height.
  [[nodiscard]] Rgb at(int x, int y) const;
  void set(int x, int y, Rgb colour);

  /// Copies `source` with its top-left corner at (x, y), clipped to this image.
  void paste(const Image& source, int x, int y);
  /// Fills the rectangle [x, x+w) × [y, y+h), clipped to this image.
  void fill(int x, int y, int w, int h, Rgb colour);
  /// The sub-image [x, x+w) × [y, y+h). @throws RenderError when it leaves the image.
  [[nodiscard]] Image crop(int x, int y, int w, int h) const;

  /// Row-major bytes r,g,b,r,g,b,… top row first; size is width*height*3.
  [[nodiscard]] const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  [[nodiscard]] std::vector<std::uint8_t>& bytes() { return bytes_; }

  friend bool operator==(const Image&, const Image&) = default;

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> bytes_;
};

/// The colour every pixel has, or nullopt when two differ (or the image is empty). A rendered
/// scene is never one colour: a uniform frame means nothing was drawn.
[[nodiscard]] std::optional<Rgb> uniform_colour(const Image& image);

/// How hard libpng compresses: `small` for files to keep and share (figures), `fast` for many
/// intermediate frames (about 25 % larger, written several times faster).
enum class PngCompression { small, fast };

/// Writes an 8-bit RGB PNG tagged sRGB, creating parent folders. @throws RenderError naming the file.
void write_png(const Image& image, const std::string& path, PngCompression compression = PngCompression::small);

/// Reads a PNG of any bit depth/colour type as 8-bit RGB (alpha dropped, grey expanded).
/// @throws RenderError naming the file when it is missing or not a PNG.
[[nodiscard]] Image read_png(const std::string& path);

}  // namespace octamp::sim
