// libOSMesa is loaded only when a renderer is made, and every way of failing to get a GL context
// is an exception that says what to do. The first test must run first in its process (ctest runs
// each test in its own process; so does this file's order when run directly).

#include <gtest/gtest.h>

#include <cstdlib>

#include "render_test_util.hpp"
#include "sim/render/image.hpp"
#include "sim/render/offscreen_renderer.hpp"
#include "sim/render/osmesa_loader.hpp"

namespace octamp::sim {
namespace {

using namespace octamp::sim::testing;

std::string error_of(const mjModel& model, const RendererOptions& options) {
  try {
    OffscreenRenderer renderer(model, options);
  } catch (const RenderError& e) {
    return e.what();
  }
  return "";
}

TEST(RenderLoading, OsmesaIsNotLoadedUntilARendererIsMade) {
  // linked libraries are mapped before main, so this fails if octamp::sim ever links libOSMesa
  ASSERT_FALSE(detail::shared_object_loaded("libOSMesa")) << "libOSMesa must not be linked into octamp::sim";
  ASSERT_FALSE(detail::shared_object_loaded("libLLVM"));
  const ModelPtr model = load_model_text(kSceneXml);
  { OffscreenRenderer renderer(*model); }
  EXPECT_TRUE(detail::shared_object_loaded("libOSMesa")) << "stays loaded after the renderer is gone";
  OffscreenRenderer again(*model);
  EXPECT_EQ(again.max_width(), 640) << "buffer size defaults to the model's <visual> offwidth";
}

TEST(RenderLoading, MissingLibraryIsAClearError) {
  const ModelPtr model = load_model_text(kSceneXml);
  const std::string message = error_of(*model, {.osmesa_library = "libOSMesa-not-here.so.99"});
  EXPECT_NE(message.find("cannot load libOSMesa-not-here.so.99"), std::string::npos) << message;
  EXPECT_NE(message.find("apt-get install libosmesa6"), std::string::npos) << message;
}

TEST(RenderLoading, LibraryThatIsNotOsmesaIsAClearError) {
  const ModelPtr model = load_model_text(kSceneXml);
  const std::string message = error_of(*model, {.osmesa_library = "libz.so.1"});
  EXPECT_NE(message.find("libz.so.1 was loaded but does not export OSMesaCreateContextAttribs"), std::string::npos)
      << message;
}

TEST(RenderLoading, BuffersBeyondGlLimitsAreRefusedBeforeMuJoCoSeesThem) {
  // mjr_makeContext would end the process; the renderer must throw first
  const ModelPtr model = load_model_text(kSceneXml);
  std::string message = error_of(*model, {.max_width = 100000, .max_height = 480});
  EXPECT_NE(message.find("exceeds GL_MAX_RENDERBUFFER_SIZE"), std::string::npos) << message;
  message = error_of(*model, {.shadow_map_size = 1 << 20});
  EXPECT_NE(message.find("exceeds GL_MAX_TEXTURE_SIZE"), std::string::npos) << message;
  message = error_of(*model, {.samples = 4096});
  EXPECT_NE(message.find("exceeds GL_MAX_SAMPLES"), std::string::npos) << message;
}

TEST(RenderLoading, InvalidOptionsAreRefused) {
  const ModelPtr model = load_model_text(kSceneXml);
  EXPECT_NE(error_of(*model, {.font_scale = 120}).find("font_scale must be one of"), std::string::npos);
  EXPECT_NE(error_of(*model, {.max_width = -4}).find("must be positive"), std::string::npos);
}

TEST(RenderLoading, AFrameOfOneColourIsAnErrorNotAPicture) {
  const ModelPtr model = load_model_text(kSceneXml);
  const DataPtr data = make_forward_data(*model);
  OffscreenRenderer renderer(*model);
  FrameSettings settings;
  settings.width = 64;
  settings.height = 48;
  // looking straight up from high above the floor: no geom in view, no skybox in this model
  FreeCamera up;
  up.lookat = {0.0, 0.0, 20.0};
  up.distance = 1.0;
  up.elevation = 89.0;
  try {
    (void)renderer.render(*data, up, settings);
    FAIL() << "a frame with nothing in it was returned as a picture";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("the rendered frame is uniform (every pixel #"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Mesa"), std::string::npos) << "names the GL implementation: " << e.what();
  }
  // the same renderer still draws a frame that shows the scene
  const Image frame = renderer.render(*data, NamedCamera{"front"}, settings);
  EXPECT_FALSE(uniform_colour(frame).has_value());
  EXPECT_EQ(uniform_colour(Image(3, 2, Rgb{7, 8, 9})), (Rgb{7, 8, 9}));
  EXPECT_FALSE(uniform_colour(Image()).has_value());
}

TEST(RenderLoading, TheLibraryCanBeNamedByTheEnvironment) {
  ::setenv("OCTAMP_OSMESA_LIBRARY", "libOSMesa-from-env.so.1", 1);
  const RendererOptions options;
  ::unsetenv("OCTAMP_OSMESA_LIBRARY");
  EXPECT_EQ(options.osmesa_library, "libOSMesa-from-env.so.1");
  EXPECT_EQ(RendererOptions{}.osmesa_library, "libOSMesa.so.8");
  const ModelPtr model = load_model_text(kSceneXml);
  EXPECT_NE(error_of(*model, options).find("cannot load libOSMesa-from-env.so.1"), std::string::npos);
}

}  // namespace
}  // namespace octamp::sim
