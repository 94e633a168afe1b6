// render_pick_place: runs the scripted stacking motions (sim/control/scripted) in the stacking
// scene with the rendering hooks attached, the way a plan executor will: a SnapshotRecorder
// gets after_step from the robot's per-step observer and after_action after each motion, then
// writes the per-action contact sheet, the frame sequence and, with ffmpeg, an mp4.
//
//   render_pick_place [output_folder]        (default results/render_pick_place)

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>

#include "sim/control/scripted.hpp"
#include "sim/render/snapshot_recorder.hpp"
#include "sim/world/error.hpp"

int main(int argc, char** argv) {
  using namespace octamp::sim;
  CLI::App app{"Scripted stacking motions in the stacking scene with the rendering hooks attached: a per-action\n"
               "contact sheet, the frame sequence and, with ffmpeg, an mp4"};
  std::string folder = "results/render_pick_place";
  app.add_option("output_folder", folder, "where the sheet and frames go (default results/render_pick_place)");
  CLI11_PARSE(app, argc, argv);
  const std::filesystem::path out = folder;
  try {
    const Model model = Model::scene("stacking");
    World world(model);
    Robot robot(model);
    setArmConfiguration(world, robot.arm().layout(), robot.arm().config().posture);
    robot.wait(world, 0.3);

    OffscreenRenderer renderer(*world.rawModel());
    SnapshotOptions snapshots;
    snapshots.camera = NamedCamera{"front"};
    SnapshotRecorder recorder(renderer, snapshots);
    FrameSequenceOptions sequence;
    sequence.directory = (out / "frames").string();
    sequence.frames_per_second = 10.0;
    sequence.camera = NamedCamera{"side"};
    sequence.settings.width = 480;
    sequence.settings.height = 360;
    sequence.settings.shadows = false;
    sequence.overlay_time = true;
    recorder.record_sequence(sequence);
    // the renderer only reads the state, so the observer changes nothing in the run
    robot.setObserver([&](const World& w) { recorder.after_step(*w.raw()); });
    recorder.snapshot(*world.raw(), "initial state");

    const auto act = [&](const char* caption, const ScriptResult& result) {
      recorder.after_action(*world.raw(), result.ok ? std::string(caption) : std::string(caption) + " (failed: " +
                                                                                 result.failure + ")");
      std::printf("%-28s %s  t = %.2f s\n", caption, result.ok ? "ok" : result.failure.c_str(), world.time());
      return result.ok;
    };
    const Eigen::Vector3d blue = world.bodyPose("blueB").position;
    if (act("pick-top whiteB tablel", pickFromTop(world, robot, "whiteB")) &&
        act("place-on whiteB blueB", placeFromTop(world, robot, blue + Eigen::Vector3d(0, 0, 0.05))) &&
        act("pick-top greenB tabler", pickFromTop(world, robot, "greenB"))) {
      act("place-on greenB whiteB", placeFromTop(world, robot, blue + Eigen::Vector3d(0, 0, 0.10)));
    }

    const std::string sheet = (out / "contact_sheet.png").string();
    ContactSheetLayout layout;
    layout.columns = 3;
    layout.title = "stacking: scripted pick and place (front camera)";
    recorder.write_contact_sheet(sheet, layout);
    std::printf("wrote %s (%zu snapshots) and %d frames in %s\n", sheet.c_str(), recorder.snapshots().size(),
                recorder.sequence()->frames_written(), recorder.sequence()->options().directory.c_str());
    const VideoResult video =
        encode_mp4(recorder.sequence()->frame_pattern(), 10.0, (out / "run.mp4").string());
    std::printf("%s\n", video.message.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_pick_place: %s\n", e.what());
    return 1;
  }
}
