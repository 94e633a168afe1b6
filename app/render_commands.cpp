// render: a headless PNG of a task's settled random scenario (OSMesa, loaded at run time).
#include <iostream>
#include <memory>

#include "core/installation/data_location.hpp"
#include "app/commands.hpp"
#include "app/numeric_option.hpp"
#include "app/seed_option.hpp"
#include "core/scenario/scenario_spec.hpp"
#include "core/statespace/initial_states.hpp"
#include "sim/render/image.hpp"
#include "sim/render/offscreen_renderer.hpp"
#include "sim/render/render_error.hpp"
#include "sim/scenario/scenario_realiser.hpp"
#include "sim/scenario/task_scene.hpp"
#include "sim/world/error.hpp"

namespace octamp::app {

void add_render_commands(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("render", "Render the settled random scenario of a task to a PNG, headless (OSMesa)");
  struct Options {
    std::string task;
    std::string seed = "0";
    std::string camera = "front";
    int width = 640;
    int height = 480;
    bool no_shadows = false;
    std::vector<double> lookat;
    double distance = 1.2;
    double azimuth = 90.0;
    double elevation = -30.0;
    std::string output;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("--task", o->task, "stacking or pouring")->required()->check(CLI::IsMember({"stacking", "pouring"}));
  cmd->add_option("--seed", o->seed, "seed of the random initial state (default 0)");
  cmd->add_option("--camera", o->camera, "a camera of the scene: front, side or top (default front)");
  cmd->add_option("--width", o->width, "image width in pixels (default 640)")->check(CLI::Range(16, 4096));
  cmd->add_option("--height", o->height, "image height in pixels (default 480)")->check(CLI::Range(16, 4096));
  cmd->add_flag("--no-shadows", o->no_shadows, "skip shadows (about 3x faster in software GL)");
  auto* lookat = cmd->add_option("--lookat", o->lookat, "free camera instead of a named one: point looked at, X Y Z (m)")
                     ->expected(3)
                     ->check(finite_range(-100.0, 100.0));
  cmd->add_option("--distance", o->distance, "free camera distance from --lookat (m, default 1.2)")
      ->check(finite_range(1e-3, 100.0));
  cmd->add_option("--azimuth", o->azimuth, "free camera azimuth about +z, degrees (default 90)")
      ->check(finite_range(-360.0, 360.0));
  cmd->add_option("--elevation", o->elevation, "free camera elevation, degrees, negative looks down (default -30)")
      ->check(finite_range(-90.0, 90.0));
  cmd->add_option("-o,--output", o->output, "PNG file to write")->required();
  cmd->callback([o, lookat, &exit_code] {
    const std::optional<std::uint64_t> seed = seed_option(o->seed, "render");
    try {
      const sim::TaskScene scene(scenario::load_task_scenario(o->task, installation::data_dir()));
      sim::World world(scene.model());
      const auto r = sim::ScenarioRealiser(scene).realise(world, statespace::draw_state(scene.spec().initial_states, *seed), *seed);
      sim::CameraChoice camera = sim::NamedCamera{o->camera};
      if (lookat->count() > 0) {
        sim::FreeCamera free;
        free.lookat = {o->lookat[0], o->lookat[1], o->lookat[2]};
        free.distance = o->distance;
        free.azimuth = o->azimuth;
        free.elevation = o->elevation;
        camera = free;
      } else if (scene.model().findId(mjOBJ_CAMERA, o->camera) < 0) {
        std::cerr << "octamp render: the " << o->task << " scene has no camera '" << o->camera << "'\n";
        exit_code = kBadInput;
        return;
      }
      sim::RendererOptions ropts;
      ropts.max_width = std::max(o->width, 640);
      ropts.max_height = std::max(o->height, 480);
      sim::OffscreenRenderer renderer(*scene.model().raw(), ropts);
      sim::FrameSettings settings;
      settings.width = o->width;
      settings.height = o->height;
      settings.shadows = !o->no_shadows;
      sim::write_png(renderer.render(*world.raw(), camera, settings), o->output);
      std::cerr << "octamp render: wrote " << o->output << " (" << o->task << " seed " << *seed
                << (r.matches() ? "" : ", the settled scene differs from the intended state") << ")\n";
      exit_code = kSuccess;
    } catch (const scenario::ScenarioError& e) {
      std::cerr << e.what() << "\n";
      exit_code = kBadInput;
    } catch (const sim::RenderError& e) {
      // no PNG could be made (no OSMesa, no GL context, a uniform frame, an unwritable file)
      std::cerr << "octamp render: " << e.what() << "\n";
      exit_code = kOutputError;
    } catch (const sim::SimError& e) {
      std::cerr << "octamp render: " << e.what() << "\n";
      exit_code = kSimulationFailure;
    }
  });
}

}  // namespace octamp::app
