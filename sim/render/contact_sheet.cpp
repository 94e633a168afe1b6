#include "sim/render/contact_sheet.hpp"

#include <algorithm>

#include "sim/render/render_error.hpp"

namespace octamp::sim {

ContactSheetGeometry layout_contact_sheet(int count, int tile_width, int tile_height,
                                          const ContactSheetLayout& layout, int text_height) {
  if (count < 1) throw RenderError("a contact sheet needs at least one frame");
  if (tile_width < 1 || tile_height < 1) throw RenderError("contact sheet tiles must be at least 1x1 pixels");
  if (layout.columns < 1) throw RenderError("contact sheet columns must be >= 1, got " + std::to_string(layout.columns));
  if (layout.spacing < 0 || layout.caption_height < 0) {
    throw RenderError("contact sheet spacing and caption height must not be negative");
  }
  const int line = text_height + std::max(4, text_height / 2);  // one line plus breathing room
  const int caption = layout.caption_height > 0 ? layout.caption_height : line;

  ContactSheetGeometry g;
  g.columns = std::min(layout.columns, count);
  g.rows = (count + g.columns - 1) / g.columns;
  g.title_height = layout.title.empty() ? 0 : line + layout.spacing;
  g.width = g.columns * tile_width + (g.columns + 1) * layout.spacing;
  g.height = g.title_height + g.rows * (tile_height + caption) + (g.rows + 1) * layout.spacing;
  for (int i = 0; i < count; ++i) {
    const int x = layout.spacing + (i % g.columns) * (tile_width + layout.spacing);
    const int y = g.title_height + layout.spacing + (i / g.columns) * (tile_height + caption + layout.spacing);
    g.tiles.push_back({x, y, tile_width, tile_height});
    g.captions.push_back({x, y + tile_height, tile_width, caption});
  }
  return g;
}

Image compose_contact_sheet(const std::vector<SheetFrame>& frames, const ContactSheetLayout& layout,
                            OffscreenRenderer& renderer) {
  if (frames.empty()) throw RenderError("a contact sheet needs at least one frame");
  const int tile_width = frames.front().image.width();
  const int tile_height = frames.front().image.height();
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].image.width() != tile_width || frames[i].image.height() != tile_height) {
      throw RenderError("contact sheet frames must share one size: frame 1 is " + std::to_string(tile_width) + "x" +
                        std::to_string(tile_height) + ", frame " + std::to_string(i + 1) + " is " +
                        std::to_string(frames[i].image.width()) + "x" + std::to_string(frames[i].image.height()));
    }
  }
  const ContactSheetGeometry g = layout_contact_sheet(static_cast<int>(frames.size()), tile_width, tile_height, layout,
                                                      renderer.text_height(layout.caption_style.big_font));
  Image sheet(g.width, g.height, layout.background);

  if (!layout.title.empty()) {
    // The title band may be wider than the GL buffer; it is centred and clipped to fit.
    const int band_width = std::min(g.width, renderer.max_width());
    CaptionStyle title_style = layout.caption_style;
    title_style.background = layout.background;
    const int band_height = std::min(g.title_height, renderer.max_height());
    sheet.paste(renderer.render_caption(layout.title, band_width, band_height, title_style), (g.width - band_width) / 2,
                0);
  }
  for (std::size_t i = 0; i < frames.size(); ++i) {
    sheet.paste(frames[i].image, g.tiles[i].x, g.tiles[i].y);
    const std::string text =
        layout.number_captions ? std::to_string(i + 1) + "  " + frames[i].caption : frames[i].caption;
    const PixelRect& band = g.captions[i];
    sheet.paste(renderer.render_caption(text, band.width, std::min(band.height, renderer.max_height()),
                                        layout.caption_style),
                band.x, band.y);
  }
  return sheet;
}

}  // namespace octamp::sim
