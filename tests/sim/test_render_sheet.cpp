// PNG files, caption bands, contact sheets and the per-action SnapshotRecorder hook.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "render_test_util.hpp"
#include "sim/render/contact_sheet.hpp"
#include "sim/render/snapshot_recorder.hpp"

namespace octamp::sim {
namespace {

using namespace octamp::sim::testing;

int dark_pixels(const Image& image, int x, int y, int w, int h) {
  int count = 0;
  for (int row = y; row < y + h; ++row) {
    for (int col = x; col < x + w; ++col) {
      const Rgb c = image.at(col, row);
      count += (c.r + c.g + c.b < 300) ? 1 : 0;
    }
  }
  return count;
}

TEST(RenderPng, WritesTopRowFirstAndTagsSrgb) {
  Image image(7, 5, Rgb{0, 0, 255});
  image.fill(0, 0, 7, 1, Rgb{255, 0, 0});
  image.set(6, 4, Rgb{0, 255, 0});
  const std::string path = temp_dir("png") + "/sub/image.png";
  write_png(image, path);
  EXPECT_EQ(read_png(path), image);
  std::ifstream file(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  EXPECT_NE(bytes.find("sRGB"), std::string::npos) << "PNG must carry an sRGB chunk";
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
}

TEST(RenderPng, ErrorsNameTheFile) {
  try {
    (void)read_png("/nonexistent/octamp.png");
    FAIL();
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/octamp.png"), std::string::npos);
  }
  EXPECT_THROW(write_png(Image(), octamp::test::scratch_path("empty.png").string()), RenderError);
  EXPECT_THROW((void)Image(4, 4).crop(2, 2, 3, 1), RenderError);
}

class RenderSheetTest : public RenderSceneFixture {};

TEST_F(RenderSheetTest, CaptionBandShowsTextCentredAndCutsLongText) {
  const Image empty = renderer->render_caption("", 300, 30);
  EXPECT_EQ(empty, Image(300, 30, Rgb{255, 255, 255}));
  const Image text = renderer->render_caption("pick-top whiteB blueB", 300, 30);
  const int left = dark_pixels(text, 0, 0, 150, 30);
  const int right = dark_pixels(text, 150, 0, 150, 30);
  EXPECT_GT(left + right, 50) << "text must be drawn";
  EXPECT_NEAR(left, right, (left + right) / 2) << "text must be centred";
  EXPECT_NE(text, renderer->render_caption("place-on greenB tablem", 300, 30));

  const Image cut = renderer->render_caption(std::string(200, 'W'), 200, 30);
  const int margin = renderer->text_height() / 2;
  EXPECT_EQ(dark_pixels(cut, 0, 0, margin / 2, 30), 0) << "long text must keep the left margin";
  EXPECT_EQ(dark_pixels(cut, 200 - margin / 2, 0, margin / 2, 30), 0) << "long text must keep the right margin";
  EXPECT_GT(dark_pixels(cut, 0, 0, 200, 30), 100);
}

TEST_F(RenderSheetTest, SheetHasTheLaidOutSizeAndEveryFrameInItsTile) {
  std::vector<SheetFrame> frames;
  const char* cameras[] = {"front", "side", "top", "front", "side"};
  for (int i = 0; i < 5; ++i) {
    frames.push_back({renderer->render(*data, NamedCamera{cameras[i]}, {.width = 160, .height = 120}),
                      std::string("action ") + std::to_string(i)});
  }
  const ContactSheetLayout layout{.columns = 3, .spacing = 8};
  const Image sheet = compose_contact_sheet(frames, layout, *renderer);
  const ContactSheetGeometry g = layout_contact_sheet(5, 160, 120, layout, renderer->text_height());
  EXPECT_EQ(g.columns, 3);
  EXPECT_EQ(g.rows, 2);
  EXPECT_EQ(sheet.width(), 3 * 160 + 4 * 8);
  EXPECT_EQ(sheet.height(), g.height);
  EXPECT_EQ(g.height, 2 * (120 + g.captions[0].height) + 3 * 8);
  for (int i = 0; i < 5; ++i) {
    const PixelRect& t = g.tiles[i];
    EXPECT_EQ(sheet.crop(t.x, t.y, t.width, t.height), frames[i].image) << "tile " << i;
    const PixelRect& c = g.captions[i];
    EXPECT_EQ(c.y, t.y + t.height);
    EXPECT_GT(dark_pixels(sheet, c.x, c.y, c.width, c.height), 20) << "caption " << i;
  }
  // the sixth cell of the grid is empty background, as are the gutters
  EXPECT_EQ(dark_pixels(sheet, g.tiles[2].x, g.tiles[4].y, 160, 120), 0);
  EXPECT_EQ(sheet.at(g.tiles[1].x - 4, g.tiles[1].y + 60), (Rgb{255, 255, 255}));
}

TEST_F(RenderSheetTest, TitleAddsABandAndMismatchedFramesAreRefused) {
  std::vector<SheetFrame> frames{{renderer->render(*data, NamedCamera{"front"}, {.width = 200, .height = 150}), "a"},
                                 {renderer->render(*data, NamedCamera{"top"}, {.width = 200, .height = 150}), "b"}};
  const Image plain = compose_contact_sheet(frames, {}, *renderer);
  const Image titled = compose_contact_sheet(frames, {.title = "stacking, seed 7"}, *renderer);
  const ContactSheetGeometry g = layout_contact_sheet(2, 200, 150, {.title = "x"}, renderer->text_height());
  EXPECT_EQ(titled.height(), plain.height() + g.title_height);
  EXPECT_GT(dark_pixels(titled, 0, 0, titled.width(), g.title_height), 20);
  frames.push_back({Image(100, 100), "wrong size"});
  EXPECT_THROW((void)compose_contact_sheet(frames, {}, *renderer), RenderError);
  EXPECT_THROW((void)compose_contact_sheet({}, {}, *renderer), RenderError);
}

TEST_F(RenderSheetTest, SnapshotRecorderKeepsOneCaptionedFramePerAction) {
  const std::string dir = temp_dir("snapshots");
  std::filesystem::remove_all(dir);
  SnapshotOptions options;
  options.camera = NamedCamera{"side"};
  options.directory = dir;
  SnapshotRecorder recorder(*renderer, options);
  ExecutionObserver& observer = recorder;  // what an executor holds
  recorder.snapshot(*data, "initial state");
  for (const char* action : {"pick-top yellow blue", "place-on yellow red"}) {
    for (int i = 0; i < 5; ++i) {
      mj_step(model.get(), data.get());
      observer.after_step(*data);
    }
    observer.after_action(*data, action);
  }
  ASSERT_EQ(recorder.snapshots().size(), 3U);
  EXPECT_EQ(recorder.snapshots()[1].caption, "pick-top yellow blue");
  EXPECT_EQ(recorder.snapshots()[2].image.width(), 480);
  EXPECT_EQ(read_png(dir + "/snapshot_002.png"), recorder.snapshots()[2].image);
  EXPECT_EQ(recorder.sequence(), nullptr);
  const std::string sheet_path = dir + "/sheet.png";
  recorder.write_contact_sheet(sheet_path, {.columns = 3});
  const Image sheet = read_png(sheet_path);
  EXPECT_EQ(sheet.width(), 3 * 480 + 4 * 8);
}

}  // namespace
}  // namespace octamp::sim
