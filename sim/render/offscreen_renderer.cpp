#include "sim/render/offscreen_renderer.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "sim/render/osmesa_loader.hpp"
#include "sim/world/mujoco_errors.hpp"

namespace octamp::sim {
namespace {

constexpr int kMinimumGlMajor = 1;  // MuJoCo 2.2 needs GL 1.5 with framebuffer objects
constexpr int kMinimumGlMinor = 5;
constexpr int kWindowEdge = 16;     // OSMesa's own buffer: never drawn into, only needed to bind

struct DataDeleter {
  void operator()(mjData* data) const { mj_deleteData(data); }
};

std::string size_text(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

void check_option(bool ok, const std::string& what) {
  if (!ok) throw RenderError("invalid renderer option: " + what);
}

}  // namespace

struct OffscreenRenderer::Impl {
  const mjModel* model = nullptr;
  RendererOptions options;
  const detail::OsmesaApi* osmesa = nullptr;
  OSMesaContext gl_context = nullptr;
  std::vector<unsigned char> window_buffer;
  bool mjr_made = false;
  mjrContext mjr{};
  bool scene_made = false;
  mjvScene scene{};
  mjvOption visual_options{};
  std::unique_ptr<mjData, DataDeleter> scratch;
  std::vector<unsigned char> readback;

  Impl(const mjModel& m, RendererOptions opts) : model(&m), options(std::move(opts)) {}

  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  // Frees in the reverse order of creation; MuJoCo's GL objects need their context current.
  ~Impl() {
    if (scene_made) mjv_freeScene(&scene);
    if (gl_context != nullptr) {
      if (mjr_made && make_current_noexcept()) mjr_freeContext(&mjr);
      osmesa->destroy_context(gl_context);
    }
  }

  bool make_current_noexcept() {
    if (osmesa->get_current_context() == gl_context) return true;
    return osmesa->make_current(gl_context, window_buffer.data(), GL_UNSIGNED_BYTE, kWindowEdge, kWindowEdge) ==
           GL_TRUE;
  }

  void make_current() {
    if (!make_current_noexcept()) {
      throw RenderError("OSMesaMakeCurrent failed: cannot bind the renderer's GL context to this thread");
    }
  }

  void create() {
    if (options.max_width == 0) options.max_width = model->vis.global.offwidth;
    if (options.max_height == 0) options.max_height = model->vis.global.offheight;
    if (options.samples < 0) options.samples = model->vis.quality.offsamples;
    if (options.shadow_map_size == 0) options.shadow_map_size = model->vis.quality.shadowsize;
    check_option(options.max_width > 0 && options.max_height > 0,
                 "max_width and max_height must be positive, got " + size_text(options.max_width, options.max_height));
    check_option(options.shadow_map_size > 0, "shadow_map_size must be positive");
    check_option(options.font_scale >= mjFONTSCALE_50 && options.font_scale <= mjFONTSCALE_300 &&
                     options.font_scale % 50 == 0,
                 "font_scale must be one of 50, 100, ..., 300, got " + std::to_string(options.font_scale));
    check_option(options.max_geoms > 0, "max_geoms must be positive");

    osmesa = &detail::load_osmesa(options.osmesa_library);

    // Compatibility profile: MuJoCo 2.2 draws with fixed-function GL and display lists.
    const int attributes[] = {OSMESA_FORMAT,  OSMESA_RGBA,           OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                              OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
    gl_context = osmesa->create_context_attribs(attributes, nullptr);
    if (gl_context == nullptr) {
      throw RenderError("OSMesa (" + osmesa->library +
                        ") could not create a GL context (RGBA, 24-bit depth, 8-bit stencil, compatibility profile)");
    }
    window_buffer.assign(kWindowEdge * kWindowEdge * 4, 0);
    make_current();
    check_gl_limits();

    // mjr_makeContext sizes its buffers from the model's <visual> settings; the caller's model is
    // const and shared, so mjr_makeContext gets a shallow copy carrying the options' sizes. Only the struct is copied:
    // its arrays stay the caller's and mjr_makeContext only reads them.
    mjModel sized = *model;
    sized.vis.global.offwidth = options.max_width;
    sized.vis.global.offheight = options.max_height;
    sized.vis.quality.offsamples = options.samples;
    sized.vis.quality.shadowsize = options.shadow_map_size;
    mjr_defaultContext(&mjr);
    mjr_makeContext(&sized, &mjr, options.font_scale);
    mjr_made = true;
    if (mjr.offWidth != options.max_width || mjr.offHeight != options.max_height) {
      throw RenderError("MuJoCo allocated a " + size_text(mjr.offWidth, mjr.offHeight) +
                        " offscreen buffer instead of " + size_text(options.max_width, options.max_height));
    }

    mjv_defaultScene(&scene);
    mjv_makeScene(model, &scene, options.max_geoms);
    scene_made = true;
    mjv_defaultOption(&visual_options);
    scratch.reset(mj_makeData(model));
    if (!scratch) throw RenderError("cannot allocate the renderer's scratch mjData");
    readback.resize(static_cast<std::size_t>(options.max_width) * options.max_height * 3);
  }

  // mjr_makeContext ends the process through mju_error when a buffer is larger than GL allows,
  // so the limits are checked here first and reported as an exception.
  void check_gl_limits() const {
    const auto* version = reinterpret_cast<const char*>(osmesa->get_string(GL_VERSION));
    int major = 0;
    int minor = 0;
    if (version == nullptr || std::sscanf(version, "%d.%d", &major, &minor) != 2 ||
        major * 100 + minor < kMinimumGlMajor * 100 + kMinimumGlMinor) {
      throw RenderError(std::string("MuJoCo needs OpenGL 1.5 or later; OSMesa offers ") +
                        (version != nullptr ? version : "no version string"));
    }
    GLint max_renderbuffer = 0;
    GLint max_texture = 0;
    GLint max_samples = 0;
    osmesa->get_integerv(0x84E8 /* GL_MAX_RENDERBUFFER_SIZE */, &max_renderbuffer);
    osmesa->get_integerv(GL_MAX_TEXTURE_SIZE, &max_texture);
    osmesa->get_integerv(0x8D57 /* GL_MAX_SAMPLES */, &max_samples);
    if (options.max_width > max_renderbuffer || options.max_height > max_renderbuffer) {
      throw RenderError("offscreen buffer " + size_text(options.max_width, options.max_height) +
                        " exceeds GL_MAX_RENDERBUFFER_SIZE " + std::to_string(max_renderbuffer));
    }
    if (options.shadow_map_size > max_texture) {
      throw RenderError("shadow_map_size " + std::to_string(options.shadow_map_size) + " exceeds GL_MAX_TEXTURE_SIZE " +
                        std::to_string(max_texture));
    }
    if (options.samples > max_samples) {
      throw RenderError("samples " + std::to_string(options.samples) + " exceeds GL_MAX_SAMPLES " +
                        std::to_string(max_samples));
    }
  }

  void check_size(int width, int height, const char* what) const {
    if (width < 1 || height < 1 || width > options.max_width || height > options.max_height) {
      throw RenderError(std::string(what) + " size " + size_text(width, height) + " is outside 1x1 … " +
                        size_text(options.max_width, options.max_height) +
                        " (raise RendererOptions::max_width/max_height)");
    }
  }

  mjvCamera camera_for(const CameraChoice& choice) const {
    mjvCamera camera;
    mjv_defaultCamera(&camera);
    if (const auto* named = std::get_if<NamedCamera>(&choice)) {
      const int id = mj_name2id(model, mjOBJ_CAMERA, named->name.c_str());
      if (id < 0) {
        std::string known;
        for (const std::string& name : camera_names(*model)) known += (known.empty() ? "" : ", ") + name;
        throw RenderError("the scene has no camera named '" + named->name + "'; it has: " +
                          (known.empty() ? "no named cameras" : known));
      }
      camera.type = mjCAMERA_FIXED;
      camera.fixedcamid = id;
    } else {
      const auto& free = std::get<FreeCamera>(choice);
      if (!(free.distance > 0.0)) {
        throw RenderError("free camera distance must be positive, got " + std::to_string(free.distance));
      }
      camera.type = mjCAMERA_FREE;
      std::copy(free.lookat.begin(), free.lookat.end(), camera.lookat);
      camera.distance = free.distance;
      camera.azimuth = free.azimuth;
      camera.elevation = free.elevation;
    }
    return camera;
  }

  // The caller's mjData is only read (mj_copyData takes it const); mjv_updateScene wants a
  // mutable mjData because it borrows its stack, so it gets the scratch copy.
  void update_scene(const mjData& data, const CameraChoice& choice, const mjvOption& vopt) {
    mjvCamera camera = camera_for(choice);
    mjData* d = scratch.get();
    const mjModel* m = model;
    mjvScene* s = &scene;
    const mjvOption* o = &vopt;
    mjvCamera* c = &camera;
    if (const auto error = catchMuJoCoError(d, [m, d, &data, o, c, s] {
          mj_copyData(d, m, &data);
          mjv_updateScene(m, d, o, nullptr, c, mjCAT_ALL, s);
        }))
      throw RenderError("MuJoCo error in mjv_updateScene: " + *error);
  }

  // GL rows run bottom-up; images run top-down.
  Image read_rgb(const mjrRect& viewport) {
    mjr_readPixels(readback.data(), nullptr, viewport, &mjr);
    Image image(viewport.width, viewport.height);
    const std::size_t row_bytes = static_cast<std::size_t>(viewport.width) * 3;
    for (int row = 0; row < viewport.height; ++row) {
      std::copy_n(&readback[static_cast<std::size_t>(viewport.height - 1 - row) * row_bytes], row_bytes,
                  &image.bytes()[static_cast<std::size_t>(row) * row_bytes]);
    }
    return image;
  }

  // mjv_updateScene adds the headlight to the scene lights when the model enables it; it is
  // rebuilt from the model on every update, so scaling it here never accumulates.
  void scale_headlight(float scale) {
    int kept = 0;
    for (int i = 0; i < scene.nlight; ++i) {
      mjvLight& light = scene.lights[i];
      if (light.headlight != 0) {
        if (scale == 0.0F) continue;
        for (int c = 0; c < 3; ++c) {
          light.ambient[c] *= scale;
          light.diffuse[c] *= scale;
          light.specular[c] *= scale;
        }
      }
      scene.lights[kept++] = light;
    }
    scene.nlight = kept;
  }

  void set_rendering_flags(bool shadows, bool reflections, bool skybox, bool segmentation) {
    scene.flags[mjRND_SHADOW] = shadows ? 1 : 0;
    scene.flags[mjRND_REFLECTION] = reflections ? 1 : 0;
    scene.flags[mjRND_SKYBOX] = skybox ? 1 : 0;
    scene.flags[mjRND_SEGMENT] = segmentation ? 1 : 0;
    scene.flags[mjRND_IDCOLOR] = segmentation ? 1 : 0;
  }
};

std::string default_osmesa_library() {
  const char* named = std::getenv("OCTAMP_OSMESA_LIBRARY");
  return named != nullptr && *named != '\0' ? named : "libOSMesa.so.8";
}

OffscreenRenderer::OffscreenRenderer(const mjModel& model, RendererOptions options)
    : impl_(std::make_unique<Impl>(model, std::move(options))) {
  impl_->create();
}

OffscreenRenderer::~OffscreenRenderer() = default;
OffscreenRenderer::OffscreenRenderer(OffscreenRenderer&&) noexcept = default;
OffscreenRenderer& OffscreenRenderer::operator=(OffscreenRenderer&&) noexcept = default;

Image OffscreenRenderer::render(const mjData& data, const CameraChoice& camera, const FrameSettings& settings) {
  Impl& r = *impl_;
  r.check_size(settings.width, settings.height, "frame");
  r.make_current();
  mjvOption vopt = r.visual_options;
  vopt.flags[mjVIS_CONTACTPOINT] = settings.show_contacts ? 1 : 0;
  vopt.flags[mjVIS_CONTACTFORCE] = settings.show_contacts ? 1 : 0;
  for (int group = 0; group < mjNGROUP; ++group) vopt.geomgroup[group] = settings.geom_groups[group] ? 1 : 0;
  r.update_scene(data, camera, vopt);
  if (settings.headlight_scale != 1.0F) r.scale_headlight(std::max(0.0F, settings.headlight_scale));
  r.set_rendering_flags(settings.shadows, settings.reflections, settings.skybox, false);

  const mjrRect viewport{0, 0, settings.width, settings.height};
  mjr_setBuffer(mjFB_OFFSCREEN, &r.mjr);
  mjr_render(viewport, &r.scene, &r.mjr);
  if (!settings.overlay_text.empty()) {
    mjr_overlay(mjFONT_SHADOW, mjGRID_TOPLEFT, viewport, settings.overlay_text.c_str(), nullptr, &r.mjr);
  }
  Image frame = r.read_rgb(viewport);
  // a frame of one colour is a camera that sees nothing of the scene or a GL context that drew
  // nothing (a broken driver gives black): either way a figure made from it would be a lie
  if (const auto c = uniform_colour(frame)) {
    char colour[8];
    std::snprintf(colour, sizeof colour, "#%02x%02x%02x", c->r, c->g, c->b);
    throw RenderError(std::string("the rendered frame is uniform (every pixel ") + colour +
                      "): the camera sees nothing of the scene, or the GL implementation (" + gl_description() +
                      ") drew nothing");
  }
  return frame;
}

GeomIdImage OffscreenRenderer::render_geom_ids(const mjData& data, const CameraChoice& camera, int width,
                                               int height) {
  Impl& r = *impl_;
  r.check_size(width, height, "segmentation");
  r.make_current();
  mjvOption vopt = r.visual_options;
  for (int group = 0; group < mjNGROUP; ++group) vopt.geomgroup[group] = FrameSettings{}.geom_groups[group] ? 1 : 0;
  r.update_scene(data, camera, vopt);
  r.set_rendering_flags(false, false, false, true);
  const mjrRect viewport{0, 0, width, height};
  mjr_setBuffer(mjFB_OFFSCREEN, &r.mjr);
  mjr_render(viewport, &r.scene, &r.mjr);
  const Image colours = r.read_rgb(viewport);

  // With mjRND_IDCOLOR MuJoCo paints scene geom i in the colour i+1 (r + 256 g + 65536 b).
  GeomIdImage out{width, height, std::vector<int>(static_cast<std::size_t>(width) * height, -1)};
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const Rgb c = colours.at(x, y);
      const int segment = c.r + (c.g << 8) + (c.b << 16) - 1;
      if (segment < 0 || segment >= r.scene.ngeom) continue;
      const mjvGeom& geom = r.scene.geoms[segment];
      if (geom.objtype == mjOBJ_GEOM) out.ids[static_cast<std::size_t>(y) * width + x] = geom.objid;
    }
  }
  return out;
}

Image OffscreenRenderer::render_caption(const std::string& text, int width, int height, const CaptionStyle& style) {
  Impl& r = *impl_;
  r.check_size(width, height, "caption");
  r.make_current();

  // Cut the text to the band, measured with MuJoCo's own glyph widths; keep a margin each side.
  const int* glyph_width = style.big_font ? r.mjr.charWidthBig : r.mjr.charWidth;
  const auto measure = [&](std::string_view s) {
    int total = 0;
    for (const char ch : s) {
      const auto code = static_cast<unsigned char>(ch);
      total += code < 127 ? glyph_width[code] : glyph_width[static_cast<int>('?')];
    }
    return total;
  };
  const int margin = text_height(style.big_font) / 2;
  std::string shown = text;
  if (measure(shown) > width - 2 * margin) {
    while (!shown.empty() && measure(shown) + measure("...") > width - 2 * margin) shown.pop_back();
    shown += "...";
  }

  const mjrRect viewport{0, 0, width, height};
  mjr_setBuffer(mjFB_OFFSCREEN, &r.mjr);
  const auto unit = [](std::uint8_t v) { return static_cast<float>(v) / 255.0F; };
  mjr_label(viewport, style.big_font ? mjFONT_BIG : mjFONT_NORMAL, shown.c_str(), unit(style.background.r),
            unit(style.background.g), unit(style.background.b), 1.0F, unit(style.text.r), unit(style.text.g),
            unit(style.text.b), &r.mjr);
  return r.read_rgb(viewport);
}

int OffscreenRenderer::text_height(bool big_font) const {
  return big_font ? impl_->mjr.charHeightBig : impl_->mjr.charHeight;
}

const mjModel& OffscreenRenderer::model() const { return *impl_->model; }
int OffscreenRenderer::max_width() const { return impl_->options.max_width; }
int OffscreenRenderer::max_height() const { return impl_->options.max_height; }

std::string OffscreenRenderer::gl_description() const {
  impl_->make_current();
  const auto text = [&](GLenum name) {
    const auto* s = reinterpret_cast<const char*>(impl_->osmesa->get_string(name));
    return std::string(s != nullptr ? s : "?");
  };
  return text(GL_VENDOR) + " / " + text(GL_RENDERER) + " / " + text(GL_VERSION);
}

std::vector<std::string> camera_names(const mjModel& model) {
  std::vector<std::string> names;
  for (int i = 0; i < model.ncam; ++i) {
    const char* name = mj_id2name(&model, mjOBJ_CAMERA, i);
    if (name != nullptr && name[0] != '\0') names.emplace_back(name);
  }
  return names;
}

FreeCamera default_free_camera(const mjModel& model) {
  mjvCamera camera;
  mjv_defaultFreeCamera(&model, &camera);
  return FreeCamera{{camera.lookat[0], camera.lookat[1], camera.lookat[2]},
                    camera.distance,
                    camera.azimuth,
                    camera.elevation};
}

}  // namespace octamp::sim
