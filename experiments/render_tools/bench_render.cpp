// bench_render: cost of headless frames in software GL (OSMesa llvmpipe) on this machine.
// Each frame benchmark runs one frame per repetition, so the reported median is the median
// frame time. Scenes: a bare table with boxes written inline, and models/scenes/stacking.xml
// (robot arm, three-part table, boxes) when present.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>

#include "core/installation/data_location.hpp"
#include "sim/render/contact_sheet.hpp"
#include "sim/render/offscreen_renderer.hpp"

namespace {

using namespace octamp::sim;

constexpr const char* kBareScene = R"(
<mujoco model="bare">
  <worldbody>
    <light pos="0 -0.5 2.5" dir="0 0.2 -1" castshadow="true"/>
    <geom type="plane" size="3 3 0.1" rgba="0.5 0.5 0.5 1"/>
    <geom type="box" pos="0 0 0.38" size="0.6 0.3 0.02" rgba="0.75 0.62 0.45 1"/>
    <body pos="0.3 0 0.45"><freejoint/><geom type="box" size="0.05 0.05 0.05" rgba="1 0 0 1"/></body>
    <body pos="0 0 0.45"><freejoint/><geom type="box" size="0.05 0.05 0.05" rgba="0 0.8 0 1"/></body>
    <body pos="-0.3 0 0.45"><freejoint/><geom type="box" size="0.05 0.05 0.05" rgba="0 0 1 1"/></body>
    <camera name="front" pos="0 -1.3 0.9" xyaxes="1 0 0 0 0.4 1" fovy="45"/>
  </worldbody>
</mujoco>)";

struct Scene {
  std::unique_ptr<mjModel, void (*)(mjModel*)> model{nullptr, mj_deleteModel};
  std::unique_ptr<mjData, void (*)(mjData*)> data{nullptr, mj_deleteData};
  std::unique_ptr<OffscreenRenderer> renderer;
};

std::unique_ptr<mjModel, void (*)(mjModel*)> load(const std::string& which) {
  char error[1000] = "";
  if (which == "bare") {
    mjVFS vfs;
    mj_defaultVFS(&vfs);
    const std::string xml = kBareScene;
    mj_makeEmptyFileVFS(&vfs, "bare.xml", static_cast<int>(xml.size()));
    std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs.filedata[mj_findFileVFS(&vfs, "bare.xml")]));
    mjModel* m = mj_loadXML("bare.xml", &vfs, error, sizeof error);
    mj_deleteVFS(&vfs);
    return {m, mj_deleteModel};
  }
  const std::string path = octamp::installation::data_dir().string() + "/models/scenes/" + which + ".xml";
  return {std::filesystem::exists(path) ? mj_loadXML(path.c_str(), nullptr, error, sizeof error) : nullptr,
          mj_deleteModel};
}

// One renderer per scene for the whole run, made outside the timed loops; its first frame is
// drawn here too because llvmpipe compiles shaders and allocates the shadow map on first use.
Scene* scene(const std::string& which) {
  static std::map<std::string, Scene> scenes;
  auto [it, fresh] = scenes.try_emplace(which);
  Scene& s = it->second;
  if (fresh) {
    s.model = load(which);
    if (!s.model) return nullptr;
    s.data.reset(mj_makeData(s.model.get()));
    mj_forward(s.model.get(), s.data.get());
    s.renderer = std::make_unique<OffscreenRenderer>(*s.model);
    (void)s.renderer->render(*s.data, NamedCamera{"front"}, {});
    (void)s.renderer->render(*s.data, NamedCamera{"front"}, {.shadows = false});
  }
  return s.model ? &s : nullptr;
}

void frame(benchmark::State& state, const std::string& which, bool shadows, int width, int height) {
  Scene* s = scene(which);
  if (s == nullptr) {
    state.SkipWithError(("scene " + which + " not found").c_str());
    return;
  }
  const FrameSettings settings{.width = width, .height = height, .shadows = shadows};
  for (auto _ : state) {
    Image image = s->renderer->render(*s->data, NamedCamera{"front"}, settings);
    benchmark::DoNotOptimize(image.bytes().data());
  }
  state.SetLabel(s->renderer->gl_description());
}

void BM_Frame640x480_Bare_Shadows(benchmark::State& st) { frame(st, "bare", true, 640, 480); }
void BM_Frame640x480_Bare_NoShadows(benchmark::State& st) { frame(st, "bare", false, 640, 480); }
void BM_Frame640x480_Stacking_Shadows(benchmark::State& st) { frame(st, "stacking", true, 640, 480); }
void BM_Frame640x480_Stacking_NoShadows(benchmark::State& st) { frame(st, "stacking", false, 640, 480); }
void BM_Frame1280x960_Stacking_Shadows(benchmark::State& st) { frame(st, "stacking", true, 1280, 960); }
void BM_Frame320x240_Stacking_NoShadows(benchmark::State& st) { frame(st, "stacking", false, 320, 240); }

// dlopen (first time only), GL context, mjr_makeContext uploads, first frame.
void BM_RendererSetupAndFirstFrame(benchmark::State& state) {
  Scene* s = scene("stacking");
  if (s == nullptr) s = scene("bare");
  for (auto _ : state) {
    OffscreenRenderer renderer(*s->model);
    Image image = renderer.render(*s->data, NamedCamera{"front"}, {});
    benchmark::DoNotOptimize(image.bytes().data());
  }
}

void BM_ContactSheet6x320x240(benchmark::State& state) {
  Scene* s = scene("bare");
  std::vector<SheetFrame> frames;
  for (int i = 0; i < 6; ++i) {
    frames.push_back({s->renderer->render(*s->data, NamedCamera{"front"}, {.width = 320, .height = 240}),
                      "pick-top whiteB blueB"});
  }
  for (auto _ : state) {
    Image sheet = compose_contact_sheet(frames, {.columns = 3}, *s->renderer);
    benchmark::DoNotOptimize(sheet.bytes().data());
  }
}

void write_png_of_stacking(benchmark::State& state, PngCompression compression) {
  Scene* s = scene("stacking");
  if (s == nullptr) s = scene("bare");
  const Image image = s->renderer->render(*s->data, NamedCamera{"front"}, {});
  const std::string path = (std::filesystem::temp_directory_path() / "octamp_bench_render.png").string();
  for (auto _ : state) write_png(image, path, compression);
  state.counters["KiB"] = static_cast<double>(std::filesystem::file_size(path)) / 1024.0;
  std::filesystem::remove(path);
}
void BM_WritePng640x480_Small(benchmark::State& st) { write_png_of_stacking(st, PngCompression::small); }
void BM_WritePng640x480_Fast(benchmark::State& st) { write_png_of_stacking(st, PngCompression::fast); }

constexpr int kFrames = 30;  // repetitions of one iteration each: the median is a median frame

BENCHMARK(BM_Frame640x480_Bare_Shadows)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(kFrames)->ReportAggregatesOnly(true);
BENCHMARK(BM_Frame640x480_Bare_NoShadows)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(kFrames)->ReportAggregatesOnly(true);
BENCHMARK(BM_Frame640x480_Stacking_Shadows)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(kFrames)->ReportAggregatesOnly(true);
BENCHMARK(BM_Frame640x480_Stacking_NoShadows)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(kFrames)->ReportAggregatesOnly(true);
BENCHMARK(BM_Frame1280x960_Stacking_Shadows)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(10)->ReportAggregatesOnly(true);
BENCHMARK(BM_Frame320x240_Stacking_NoShadows)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(kFrames)->ReportAggregatesOnly(true);
BENCHMARK(BM_RendererSetupAndFirstFrame)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_ContactSheet6x320x240)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WritePng640x480_Small)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WritePng640x480_Fast)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
