#pragma once
// Headless rendering of a MuJoCo scene with MuJoCo's own renderer into an OSMesa context:
// no X server, no GPU, no window. libOSMesa is loaded with dlopen when the first renderer is
// made, so processes that never render never load it (see docs/rendering.md).

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "sim/render/image.hpp"
#include "sim/render/render_error.hpp"

namespace octamp::sim {

/// A camera declared in the scene's MJCF (`<camera name="front" .../>`), looked up by name.
struct NamedCamera {
  std::string name{};
};

/// MuJoCo's orbiting free camera: it looks at `lookat` from `distance` metres away. Angles in
/// degrees, MuJoCo's convention: azimuth turns about world +z (0 looks along +x, 90 along +y);
/// negative elevation looks down.
struct FreeCamera {
  std::array<double, 3> lookat{0.0, 0.0, 0.0};
  double distance = 2.0;
  double azimuth = 90.0;
  double elevation = -30.0;
};

/// Which camera a frame is seen from.
using CameraChoice = std::variant<NamedCamera, FreeCamera>;

/// How one frame is drawn. Sizes in pixels, at most the renderer's buffer (RendererOptions).
struct FrameSettings {
  int width = 640;
  int height = 480;
  bool shadows = true;          ///< the dominant cost in software GL; see docs/rendering.md
  bool reflections = true;      ///< only where the MJCF gives a material reflectance
  bool skybox = true;
  bool show_contacts = false;   ///< contact points and forces, for looking at failures
  /// Multiplies the model's camera-mounted headlight (0 switches it off). Views looking down on
  /// surfaces that the scene lights already light fully wash out at 1; about 0.5 keeps them.
  float headlight_scale = 1.0F;
  /// Geom groups drawn. MuJoCo's own default is 0-2; octamp scenes put the arm and gripper in
  /// group 3 (collision classes), so 0-3 are drawn. Invisible helpers use rgba alpha 0 instead.
  std::array<bool, mjNGROUP> geom_groups{true, true, true, true, false, false};
  std::string overlay_text{};   ///< drawn in the top-left corner when not empty (MuJoCo font)
};

/// Look of a caption strip (text centred on a plain band); colours in sRGB.
struct CaptionStyle {
  Rgb background{255, 255, 255};
  Rgb text{20, 20, 20};
  bool big_font = false;
};

/// $OCTAMP_OSMESA_LIBRARY when set and not empty, else "libOSMesa.so.8".
[[nodiscard]] std::string default_osmesa_library();

/// Fixed when a renderer is made: the GL buffers it allocates and where OSMesa comes from.
/// Sizes left at 0 take the model's own <visual> settings (offwidth, offheight, offsamples,
/// shadowsize), so a scene author's choices hold unless a caller overrides them.
struct RendererOptions {
  int max_width = 0;            ///< offscreen buffer size: the largest frame it can render
  int max_height = 0;
  int samples = -1;             ///< multisample antialiasing (0 = off); -1: the model's offsamples
  int shadow_map_size = 0;      ///< shadow map texture edge
  int font_scale = 150;         ///< mjtFontScale of captions and overlays (50 … 300)
  int max_geoms = 10000;        ///< capacity of the abstract scene (mjvScene)
  /// The OSMesa library dlopen'd: $OCTAMP_OSMESA_LIBRARY when set (a Mesa build of one's own,
  /// or a name that does not exist to check how a machine without OSMesa behaves), else
  /// Debian's libOSMesa.so.8.
  std::string osmesa_library = default_osmesa_library();
};

/// Per-pixel geom ids of a segmentation render: id of the model geom seen there, or -1 for
/// background and non-geom decor. Row 0 is the top. Silhouette pixels may carry a neighbour's id
/// because the offscreen buffer is multisampled.
struct GeomIdImage {
  int width = 0;
  int height = 0;
  std::vector<int> ids{};

  [[nodiscard]] int at(int x, int y) const { return ids[static_cast<std::size_t>(y) * width + x]; }
};

/// Owns one OSMesa GL context and MuJoCo's GPU-side resources (mjrContext) for one model, and
/// renders that model's states into images. One renderer renders any number of frames from any
/// cameras; the model must outlive it. Rendering reads the given mjData and never writes it: the
/// state is copied into the renderer's own scratch mjData first, so a run with snapshots is
/// bit-identical to one without.
///
/// Move-only; a moved-from renderer may only be assigned to or destroyed. Use it from one thread
/// at a time (GL contexts are current per thread); each call makes its context current, so
/// several renderers may be used in turn on one thread.
class OffscreenRenderer {
 public:
  /// Loads libOSMesa if needed, creates the GL context and uploads the model's meshes/textures.
  /// @throws RenderError when the library is missing, the context cannot be created, or the
  /// options exceed what the GL implementation supports.
  explicit OffscreenRenderer(const mjModel& model, RendererOptions options = {});
  ~OffscreenRenderer();
  OffscreenRenderer(OffscreenRenderer&&) noexcept;
  OffscreenRenderer& operator=(OffscreenRenderer&&) noexcept;
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Draws `data`'s state from `camera`. @pre data was made for this renderer's model.
  /// @throws RenderError for an unknown camera name or a size outside 1 … max.
  [[nodiscard]] Image render(const mjData& data, const CameraChoice& camera, const FrameSettings& settings = {});

  /// Like render, but returns which geom each pixel shows instead of colours.
  [[nodiscard]] GeomIdImage render_geom_ids(const mjData& data, const CameraChoice& camera, int width, int height);

  /// A band of `width` x `height` pixels with `text` centred in MuJoCo's font; text too long for
  /// the band is cut and ends in "...". @throws RenderError for a size outside 1 … max.
  [[nodiscard]] Image render_caption(const std::string& text, int width, int height, const CaptionStyle& style = {});

  /// Height in pixels of one line of caption text, to size caption bands.
  [[nodiscard]] int text_height(bool big_font = false) const;

  [[nodiscard]] const mjModel& model() const;
  [[nodiscard]] int max_width() const;
  [[nodiscard]] int max_height() const;
  /// "vendor / renderer / version" of the GL implementation, for logs and benchmark reports.
  [[nodiscard]] std::string gl_description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Names of the cameras declared in the model, in model order (unnamed cameras skipped).
[[nodiscard]] std::vector<std::string> camera_names(const mjModel& model);

/// MuJoCo's default free camera for the model: looks at the centre of the model's extent.
[[nodiscard]] FreeCamera default_free_camera(const mjModel& model);

}  // namespace octamp::sim
