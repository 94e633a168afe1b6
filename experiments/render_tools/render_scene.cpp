// render_scene: loads an MJCF scene, lets it settle for N steps and writes PNGs from its named
// cameras or a free camera, or one contact sheet of several cameras. For looking at scenes
// headless and for making figures.
//
//   render_scene models/scenes/stacking.xml --steps 250 --camera front -o front.png
//   render_scene models/scenes/pouring.xml --sheet all.png          (every named camera)
//   render_scene scene.xml --free 0.55,0,0.7,1.2,150,-30 -o free.png

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <memory>
#include <sstream>

#include "sim/render/contact_sheet.hpp"
#include "sim/render/offscreen_renderer.hpp"

namespace {

using octamp::sim::CameraChoice;

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// "x,y,z,distance,azimuth,elevation"
octamp::sim::FreeCamera parse_free_camera(const std::string& text) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) v.push_back(std::stod(item));
  if (v.size() != 6) throw CLI::ValidationError("--free", "expects x,y,z,distance,azimuth,elevation");
  return {{v[0], v[1], v[2]}, v[3], v[4], v[5]};
}

std::string describe(const CameraChoice& camera) {
  if (const auto* named = std::get_if<octamp::sim::NamedCamera>(&camera)) return named->name;
  const auto& f = std::get<octamp::sim::FreeCamera>(camera);
  char text[128];
  std::snprintf(text, sizeof text, "free az %.0f el %.0f d %.2f", f.azimuth, f.elevation, f.distance);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Render an MJCF scene headless (OSMesa) to PNG"};
  std::string model_path;
  int steps = 0;
  std::vector<std::string> cameras;
  std::string free_camera;
  int width = 640;
  int height = 480;
  bool no_shadows = false;
  float headlight = 1.0F;
  std::string output = "scene.png";
  std::string sheet;
  int columns = 3;
  app.add_option("model", model_path, "MJCF file")->required()->check(CLI::ExistingFile);
  app.add_option("--steps", steps, "physics steps to settle before rendering")->check(CLI::NonNegativeNumber);
  app.add_option("--camera", cameras, "named camera (repeatable); default: all named cameras for --sheet, else the first");
  app.add_option("--free", free_camera, "free camera x,y,z,distance,azimuth,elevation (degrees)");
  app.add_option("--width", width, "pixels")->check(CLI::PositiveNumber);
  app.add_option("--height", height, "pixels")->check(CLI::PositiveNumber);
  app.add_flag("--no-shadows", no_shadows, "skip shadow maps (about 3x faster in software GL)");
  app.add_option("--headlight", headlight, "scale of the model's camera-mounted light (0 = off)");
  app.add_option("-o,--output", output, "PNG for a single camera (with several: NAME inserted before .png)");
  app.add_option("--sheet", sheet, "write one contact sheet of all chosen cameras instead");
  app.add_option("--columns", columns, "contact sheet columns")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  try {
    char error[1000] = "";
    std::unique_ptr<mjModel, ModelDeleter> model(mj_loadXML(model_path.c_str(), nullptr, error, sizeof error));
    if (!model) {
      std::fprintf(stderr, "render_scene: cannot load %s: %s\n", model_path.c_str(), error);
      return 2;
    }
    std::unique_ptr<mjData, DataDeleter> data(mj_makeData(model.get()));
    mj_forward(model.get(), data.get());
    for (int i = 0; i < steps; ++i) mj_step(model.get(), data.get());

    std::vector<CameraChoice> views;
    if (!free_camera.empty()) views.emplace_back(parse_free_camera(free_camera));
    for (const std::string& name : cameras) views.emplace_back(octamp::sim::NamedCamera{name});
    if (views.empty()) {
      const auto names = octamp::sim::camera_names(*model);
      if (names.empty()) views.emplace_back(octamp::sim::default_free_camera(*model));
      for (const std::string& name : names) {
        views.emplace_back(octamp::sim::NamedCamera{name});
        if (sheet.empty()) break;
      }
    }

    const auto start = std::chrono::steady_clock::now();
    octamp::sim::OffscreenRenderer renderer(
        *model, {.max_width = std::max(width, model->vis.global.offwidth),
                 .max_height = std::max(height, model->vis.global.offheight)});
    const auto ready = std::chrono::steady_clock::now();
    const octamp::sim::FrameSettings settings{.width = width, .height = height, .shadows = !no_shadows, .headlight_scale = headlight};
    std::vector<octamp::sim::SheetFrame> frames;
    for (const CameraChoice& view : views) {
      frames.push_back({renderer.render(*data, view, settings), describe(view)});
    }
    const auto rendered = std::chrono::steady_clock::now();
    const auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };

    if (!sheet.empty()) {
      octamp::sim::write_png(
          octamp::sim::compose_contact_sheet(frames, {.columns = columns, .number_captions = false}, renderer), sheet);
      std::printf("wrote %s (%zu views)\n", sheet.c_str(), frames.size());
    } else if (frames.size() == 1) {
      octamp::sim::write_png(frames.front().image, output);
      std::printf("wrote %s\n", output.c_str());
    } else {
      const std::string stem = output.size() > 4 && output.ends_with(".png") ? output.substr(0, output.size() - 4) : output;
      for (const auto& frame : frames) {
        std::string name = frame.caption;
        for (char& c : name) c = (c == ' ' ? '_' : c);
        octamp::sim::write_png(frame.image, stem + "_" + name + ".png");
        std::printf("wrote %s_%s.png\n", stem.c_str(), name.c_str());
      }
    }
    std::printf("%s\nrenderer setup %.0f ms, %zu frame(s) %dx%d in %.0f ms\n", renderer.gl_description().c_str(),
                ms(start, ready), frames.size(), width, height, ms(ready, rendered));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_scene: %s\n", e.what());
    return 1;
  }
}
