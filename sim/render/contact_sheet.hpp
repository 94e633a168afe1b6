#pragma once
// Contact sheets: several frames in one labelled grid image, like the execution strips of the
// paper's Fig. 5. Captions are set in MuJoCo's font by the renderer's GL context.

#include <string>
#include <vector>

#include "sim/render/image.hpp"
#include "sim/render/offscreen_renderer.hpp"

namespace octamp::sim {

/// One tile of a contact sheet: a frame and the caption printed under it.
struct SheetFrame {
  Image image{};
  std::string caption{};
};

/// How a contact sheet is laid out. Distances in pixels.
struct ContactSheetLayout {
  int columns = 4;               ///< tiles per row; fewer when there are fewer frames
  int spacing = 8;               ///< gap between tiles and around the sheet
  int caption_height = 0;        ///< band under each tile; 0 fits one line of text
  bool number_captions = true;   ///< prefix "1  ", "2  ", ... so the order reads without arrows
  std::string title{};           ///< band across the top when not empty, in the caption font
  Rgb background{255, 255, 255};
  CaptionStyle caption_style{};
};

/// A pixel rectangle, top-left origin.
struct PixelRect {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

/// Where everything of a sheet goes; lets callers (and tests) find tile i without re-deriving
/// the layout arithmetic.
struct ContactSheetGeometry {
  int columns = 0;
  int rows = 0;
  int width = 0;
  int height = 0;
  int title_height = 0;
  std::vector<PixelRect> tiles{};    ///< frame i's image
  std::vector<PixelRect> captions{};  ///< frame i's caption band, right under its tile
};

/// Lays out `count` tiles of `tile_width` x `tile_height`. `text_height` is one line of caption
/// text (OffscreenRenderer::text_height). @throws RenderError for counts or sizes below 1.
[[nodiscard]] ContactSheetGeometry layout_contact_sheet(int count, int tile_width, int tile_height,
                                                        const ContactSheetLayout& layout, int text_height);

/// Composes the sheet. All frames must have the same size, and caption bands (tile width) must
/// fit the renderer's buffer. @throws RenderError when `frames` is empty or sizes differ.
[[nodiscard]] Image compose_contact_sheet(const std::vector<SheetFrame>& frames, const ContactSheetLayout& layout,
                                          OffscreenRenderer& renderer);

}  // namespace octamp::sim
