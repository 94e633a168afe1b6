#pragma once
// Shared by the test_render*.cpp suites: a small inline MJCF scene with known colours and
// cameras, model/data ownership, and the pinhole projection of MuJoCo's fixed cameras computed
// independently of the renderer.

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>

#include "sim/render/image.hpp"
#include "sim/render/offscreen_renderer.hpp"
#include "tests/scratch_path.hpp"

namespace octamp::sim::testing {

// Table top at z = 0.40. Boxes (0.1 m cubes) red at +x, green at the centre, blue at -x, and
// yellow standing on blue. Specular is low so face centres show the material colour, not a
// highlight. Cameras: front (from -y, looking +y and down), side (from +x), top (down, +x right,
// +y up in the image).
inline constexpr const char* kSceneXml = R"(
<mujoco model="render_test">
  <option timestep="0.002"/>
  <visual>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5" specular="0.05 0.05 0.05"/>
  </visual>
  <default><geom material="matte"/></default>
  <asset>
    <material name="matte" specular="0.05" shininess="0.1"/>
  </asset>
  <worldbody>
    <light pos="0.3 -0.6 2.5" dir="-0.1 0.2 -1" castshadow="true" diffuse="0.5 0.5 0.5" specular="0 0 0"/>
    <geom name="floor" type="plane" size="3 3 0.1" rgba="0.5 0.5 0.5 1"/>
    <geom name="table" type="box" pos="0 0 0.38" size="0.6 0.3 0.02" rgba="0.75 0.62 0.45 1"/>
    <body name="red" pos="0.3 0 0.45"><freejoint/><geom name="red" type="box" size="0.05 0.05 0.05" rgba="1 0 0 1"/></body>
    <body name="green" pos="0 0 0.45"><freejoint/><geom name="green" type="box" size="0.05 0.05 0.05" rgba="0 0.8 0 1"/></body>
    <body name="blue" pos="-0.3 0 0.45"><freejoint/><geom name="blue" type="box" size="0.05 0.05 0.05" rgba="0 0 1 1"/></body>
    <body name="yellow" pos="-0.3 0 0.55"><freejoint/><geom name="yellow" type="box" size="0.05 0.05 0.05" rgba="1 1 0 1"/></body>
    <camera name="front" pos="0 -1.3 0.9" xyaxes="1 0 0 0 0.4 1" fovy="45"/>
    <camera name="side" pos="1.5 0 0.9" xyaxes="0 1 0 -0.4 0 1" fovy="45"/>
    <camera name="top" pos="0 0 2.2" xyaxes="1 0 0 0 1 0" fovy="45"/>
  </worldbody>
</mujoco>)";

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// Compiles MJCF text through MuJoCo's virtual file system; fails the test on a compile error.
inline ModelPtr load_model_text(const std::string& xml) {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  EXPECT_EQ(mj_makeEmptyFileVFS(&vfs, "scene.xml", static_cast<int>(xml.size())), 0);
  const int file = mj_findFileVFS(&vfs, "scene.xml");
  std::memcpy(vfs.filedata[file], xml.data(), xml.size());
  char error[1000] = "";
  ModelPtr model(mj_loadXML("scene.xml", &vfs, error, sizeof error));
  mj_deleteVFS(&vfs);
  EXPECT_NE(model, nullptr) << error;
  return model;
}

inline ModelPtr load_model_file(const std::string& path) {
  char error[1000] = "";
  ModelPtr model(mj_loadXML(path.c_str(), nullptr, error, sizeof error));
  EXPECT_NE(model, nullptr) << path << ": " << error;
  return model;
}

inline DataPtr make_forward_data(const mjModel& model) {
  DataPtr data(mj_makeData(&model));
  mj_forward(&model, data.get());
  return data;
}

struct Pixel {
  double x = 0.0;  ///< column, 0 at the left
  double y = 0.0;  ///< row, 0 at the top
  bool in_front = false;
};

/// Where world point p lands in a width x height image of fixed camera `camera`: MuJoCo cameras
/// look along their -z axis with +y up, and fovy is the vertical field of view.
inline Pixel project(const mjModel& m, const mjData& d, int camera, std::array<double, 3> p, int width,
                     int height) {
  const double* pos = d.cam_xpos + 3 * camera;
  const double* r = d.cam_xmat + 9 * camera;  // row-major; column j is camera axis j in world
  const double rel[3] = {p[0] - pos[0], p[1] - pos[1], p[2] - pos[2]};
  const auto axis_dot = [&](int j) { return r[j] * rel[0] + r[3 + j] * rel[1] + r[6 + j] * rel[2]; };
  const double xc = axis_dot(0);
  const double yc = axis_dot(1);
  const double depth = -axis_dot(2);
  const double focal = 0.5 * height / std::tan(0.5 * m.cam_fovy[camera] * M_PI / 180.0);
  return {0.5 * width + focal * xc / depth, 0.5 * height - focal * yc / depth, depth > 0.0};
}

inline std::array<double, 3> body_position(const mjModel& m, const mjData& d, const char* body) {
  const int id = mj_name2id(&m, mjOBJ_BODY, body);
  EXPECT_GE(id, 0) << body;
  return {d.xpos[3 * id], d.xpos[3 * id + 1], d.xpos[3 * id + 2]};
}

enum class Hue { red, green, blue, yellow, other };

/// The saturated hue a lit pixel shows, or other for greys, browns and mixtures.
inline Hue hue_of(Rgb c) {
  const int r = c.r;
  const int g = c.g;
  const int b = c.b;
  constexpr int kMargin = 60;
  if (r > g + kMargin && r > b + kMargin) return Hue::red;
  if (g > r + kMargin && g > b + kMargin) return Hue::green;
  if (b > r + kMargin && b > g + kMargin) return Hue::blue;
  if (r > b + kMargin && g > b + kMargin && std::abs(r - g) < 50) return Hue::yellow;
  return Hue::other;
}

/// Mean row and column of the pixels of one hue; count 0 when none.
struct HueBlob {
  int count = 0;
  double mean_x = 0.0;
  double mean_y = 0.0;
};

inline HueBlob find_hue(const Image& image, Hue hue) {
  HueBlob blob;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      if (hue_of(image.at(x, y)) != hue) continue;
      ++blob.count;
      blob.mean_x += x;
      blob.mean_y += y;
    }
  }
  if (blob.count > 0) {
    blob.mean_x /= blob.count;
    blob.mean_y /= blob.count;
  }
  return blob;
}

/// A directory path of the running test's own (see tests/scratch_path.hpp).
inline std::string temp_dir(const std::string& name) { return octamp::test::scratch_path(name).string(); }

/// The inline scene compiled, stepped forward once and given a renderer: what every render
/// suite starts from.
class RenderSceneFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    model = load_model_text(kSceneXml);
    ASSERT_NE(model, nullptr);
    data = make_forward_data(*model);
    renderer = std::make_unique<OffscreenRenderer>(*model);
  }

  ModelPtr model;
  DataPtr data;
  std::unique_ptr<OffscreenRenderer> renderer;
};

}  // namespace octamp::sim::testing
