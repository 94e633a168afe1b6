// OffscreenRenderer: what lands in the image (colours where objects project, orientation, where
// cameras look), error paths, determinism, and that rendering never changes the physics.

#include "sim/render/offscreen_renderer.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <set>

#include "render_test_util.hpp"

namespace octamp::sim {
namespace {

using namespace octamp::sim::testing;

class RenderTest : public RenderSceneFixture {
 protected:
  int camera_id(const char* name) const { return mj_name2id(model.get(), mjOBJ_CAMERA, name); }

  // Colour at the pixel where a body's centre projects, from a fixed camera.
  Rgb colour_at_body(const Image& image, const char* camera, const char* body) const {
    const Pixel p = project(*model, *data, camera_id(camera), body_position(*model, *data, body), image.width(),
                            image.height());
    EXPECT_TRUE(p.in_front) << body << " behind camera " << camera;
    return image.at(static_cast<int>(p.x), static_cast<int>(p.y));
  }
};

TEST_F(RenderTest, EachBoxHasItsColourWhereItsCentreProjectsInEveryNamedCamera) {
  const std::pair<const char*, Hue> boxes[] = {{"red", Hue::red}, {"green", Hue::green}, {"blue", Hue::blue}};
  for (const char* camera : {"front", "side"}) {
    const Image image = renderer->render(*data, NamedCamera{camera});
    ASSERT_EQ(image.width(), 640);
    ASSERT_EQ(image.height(), 480);
    for (const auto& [body, hue] : boxes) {
      const Rgb c = colour_at_body(image, camera, body);
      EXPECT_EQ(hue_of(c), hue) << body << " from " << camera << " shows rgb " << int(c.r) << "," << int(c.g) << ","
                                << int(c.b);
    }
  }
  // from above, yellow sits on blue and hides it
  const Image top = renderer->render(*data, NamedCamera{"top"});
  EXPECT_EQ(hue_of(colour_at_body(top, "top", "yellow")), Hue::yellow);
  EXPECT_EQ(hue_of(colour_at_body(top, "top", "red")), Hue::red);
}

TEST_F(RenderTest, TopOfTheImageIsUpAndRightIsRight) {
  // front camera: world +z is image up, world +x is image right
  const Image front = renderer->render(*data, NamedCamera{"front"});
  const HueBlob yellow = find_hue(front, Hue::yellow);
  const HueBlob blue = find_hue(front, Hue::blue);
  const HueBlob red = find_hue(front, Hue::red);
  ASSERT_GT(yellow.count, 200);
  ASSERT_GT(blue.count, 200);
  ASSERT_GT(red.count, 200);
  EXPECT_LT(yellow.mean_y, blue.mean_y - 20) << "yellow stands on blue, so it must be higher in the image";
  EXPECT_GT(red.mean_x, blue.mean_x + 100) << "red (+x) must be right of blue (-x)";

  // the floor fills the bottom rows of the front view, nothing (sky) fills the top rows
  const Rgb bottom = front.at(320, 475);
  EXPECT_NEAR(bottom.r, bottom.g, 12);
  EXPECT_NEAR(bottom.g, bottom.b, 12);
}

TEST_F(RenderTest, TopCameraKeepsWorldAxesOfItsXyaxes) {
  // top camera xyaxes "1 0 0  0 1 0": +x right, +y up. Move green to +y and check it is higher.
  const int green_qpos = model->jnt_qposadr[model->body_jntadr[mj_name2id(model.get(), mjOBJ_BODY, "green")]];
  data->qpos[green_qpos + 1] = 0.2;
  mj_forward(model.get(), data.get());
  const Image top = renderer->render(*data, NamedCamera{"top"});
  const HueBlob green = find_hue(top, Hue::green);
  const HueBlob red = find_hue(top, Hue::red);
  const HueBlob yellow = find_hue(top, Hue::yellow);
  ASSERT_GT(green.count, 100);
  EXPECT_LT(green.mean_y, red.mean_y - 30) << "+y must be up in the top view";
  EXPECT_GT(red.mean_x, yellow.mean_x + 100) << "+x must be right in the top view";
}

TEST_F(RenderTest, FreeCameraLooksAtItsLookatPoint) {
  for (const auto& [body, hue] : {std::pair{"red", Hue::red}, std::pair{"green", Hue::green}}) {
    const auto p = body_position(*model, *data, body);
    const FreeCamera camera{{p[0], p[1], p[2]}, 0.8, 90.0, -25.0};
    const Image image = renderer->render(*data, camera);
    EXPECT_EQ(hue_of(image.at(320, 240)), hue) << "free camera aimed at " << body;
  }
}

TEST_F(RenderTest, FreeCameraAzimuthTurnsTheView) {
  // azimuth 90 looks along +y, so +x is on the right; azimuth 270 looks along -y: +x on the left
  const FreeCamera along_plus_y{{0.0, 0.0, 0.45}, 1.6, 90.0, -20.0};
  const FreeCamera along_minus_y{{0.0, 0.0, 0.45}, 1.6, 270.0, -20.0};
  const Image a = renderer->render(*data, along_plus_y);
  const Image b = renderer->render(*data, along_minus_y);
  EXPECT_GT(find_hue(a, Hue::red).mean_x, find_hue(a, Hue::blue).mean_x + 100);
  EXPECT_LT(find_hue(b, Hue::red).mean_x, find_hue(b, Hue::blue).mean_x - 100);
  // elevation: looking down steeply (-80) the table fills the centre
  const Image down = renderer->render(*data, FreeCamera{{0.0, 0.15, 0.4}, 1.0, 90.0, -80.0});
  const Rgb c = down.at(320, 240);
  EXPECT_GT(c.r, c.b + 20) << "table (brown) expected at the centre";
}

TEST_F(RenderTest, DefaultFreeCameraFramesTheWholeModel) {
  const FreeCamera camera = default_free_camera(*model);
  EXPECT_GT(camera.distance, 0.5);
  const GeomIdImage ids = renderer->render_geom_ids(*data, camera, 320, 240);
  std::set<int> seen(ids.ids.begin(), ids.ids.end());
  for (const char* geom : {"table", "red", "green", "yellow"}) {
    EXPECT_TRUE(seen.count(mj_name2id(model.get(), mjOBJ_GEOM, geom)) == 1) << geom << " not in view";
  }
}

TEST_F(RenderTest, GeomIdsAgreeWithProjection) {
  const GeomIdImage ids = renderer->render_geom_ids(*data, NamedCamera{"front"}, 640, 480);
  for (const char* body : {"red", "green", "blue", "yellow"}) {
    const Pixel p =
        project(*model, *data, camera_id("front"), body_position(*model, *data, body), ids.width, ids.height);
    EXPECT_EQ(ids.at(static_cast<int>(p.x), static_cast<int>(p.y)), mj_name2id(model.get(), mjOBJ_GEOM, body))
        << body;
  }
  EXPECT_EQ(ids.at(320, 2), -1) << "sky above the scene is background";
}

TEST_F(RenderTest, SizeAndSettingsAreHonoured) {
  const Image small = renderer->render(*data, NamedCamera{"front"}, {.width = 320, .height = 200});
  EXPECT_EQ(small.width(), 320);
  EXPECT_EQ(small.height(), 200);
  const Image shadowed = renderer->render(*data, NamedCamera{"front"}, {.shadows = true});
  const Image plain = renderer->render(*data, NamedCamera{"front"}, {.shadows = false});
  EXPECT_NE(shadowed, plain) << "shadows must change some pixels";
  const Image overlay = renderer->render(*data, NamedCamera{"front"}, {.overlay_text = "t = 1.000 s"});
  int changed_top_left = 0;
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 150; ++x) changed_top_left += overlay.at(x, y) == shadowed.at(x, y) ? 0 : 1;
  }
  EXPECT_GT(changed_top_left, 30) << "overlay text must appear in the top-left corner";
}

TEST_F(RenderTest, SameStateRendersTheSameImage) {
  const Image a = renderer->render(*data, NamedCamera{"side"});
  const Image b = renderer->render(*data, NamedCamera{"side"});
  EXPECT_EQ(a, b);
}

TEST_F(RenderTest, TwoRenderersOnOneThreadDoNotDisturbEachOther) {
  const Image alone = renderer->render(*data, NamedCamera{"front"});
  OffscreenRenderer second(*model, RendererOptions{.max_width = 800, .max_height = 600});
  const Image other = second.render(*data, NamedCamera{"top"}, {.width = 800, .height = 600});
  EXPECT_EQ(other.width(), 800);
  EXPECT_EQ(renderer->render(*data, NamedCamera{"front"}), alone);
  OffscreenRenderer moved = std::move(second);
  EXPECT_EQ(moved.render(*data, NamedCamera{"top"}, {.width = 800, .height = 600}), other);
}

TEST_F(RenderTest, UnknownCameraNamesTheCamerasThereAre) {
  try {
    (void)renderer->render(*data, NamedCamera{"overhead"});
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("no camera named 'overhead'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("front, side, top"), std::string::npos) << e.what();
  }
  EXPECT_EQ(camera_names(*model), (std::vector<std::string>{"front", "side", "top"}));
}

TEST_F(RenderTest, FrameLargerThanTheBufferIsRefused) {
  try {
    (void)renderer->render(*data, NamedCamera{"front"}, {.width = 2000, .height = 480});
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("2000x480 is outside"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)renderer->render(*data, FreeCamera{.distance = 0.0}), RenderError);
}

TEST_F(RenderTest, RenderingDoesNotChangeThePhysics) {
  // Boxes fall and settle; one run renders every 10 steps, the other never renders.
  data->qpos[model->jnt_qposadr[0] + 2] += 0.2;  // drop red from higher so contacts change
  DataPtr with_rendering(mj_makeData(model.get()));
  DataPtr without_rendering(mj_makeData(model.get()));
  mj_copyData(with_rendering.get(), model.get(), data.get());
  mj_copyData(without_rendering.get(), model.get(), data.get());
  for (int step = 0; step < 400; ++step) {
    mj_step(model.get(), with_rendering.get());
    mj_step(model.get(), without_rendering.get());
    if (step % 10 == 0) {
      (void)renderer->render(*with_rendering, NamedCamera{"front"}, {.show_contacts = true});
      (void)renderer->render_geom_ids(*with_rendering, FreeCamera{}, 64, 48);
    }
  }
  ASSERT_GT(with_rendering->ncon, 0) << "the test needs contacts to be meaningful";
  EXPECT_EQ(with_rendering->time, without_rendering->time);
  EXPECT_EQ(with_rendering->ncon, without_rendering->ncon);
  EXPECT_EQ(std::memcmp(with_rendering->qpos, without_rendering->qpos, sizeof(mjtNum) * model->nq), 0);
  EXPECT_EQ(std::memcmp(with_rendering->qvel, without_rendering->qvel, sizeof(mjtNum) * model->nv), 0);
  // the whole state buffer, every derived quantity included, bit for bit
  EXPECT_EQ(std::memcmp(with_rendering->buffer, without_rendering->buffer, with_rendering->nbuffer), 0);
  EXPECT_EQ(std::memcmp(with_rendering->warning, without_rendering->warning, sizeof(with_rendering->warning)), 0);
}

}  // namespace
}  // namespace octamp::sim
