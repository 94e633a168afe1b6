// Frame sequences at a chosen rate of simulated time, and the optional mp4 through ffmpeg.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "render_test_util.hpp"
#include "sim/render/frame_sequence.hpp"
#include "sim/render/snapshot_recorder.hpp"

namespace octamp::sim {
namespace {

using namespace octamp::sim::testing;

class RenderSequenceTest : public RenderSceneFixture {
 protected:
  void SetUp() override {
    RenderSceneFixture::SetUp();
    dir = temp_dir("sequence");
    std::filesystem::remove_all(dir);
  }
  FrameSequenceOptions options(double rate) const {
    return {.directory = dir, .frames_per_second = rate, .settings = {.width = 160, .height = 120, .shadows = false}};
  }
  std::string dir;
};

TEST_F(RenderSequenceTest, WritesNumberedFramesAtTheRequestedRate) {
  FrameSequenceRecorder recorder(*renderer, options(10.0));
  int written = 0;
  for (int step = 0; step < 500; ++step) {  // 1.0 s at 2 ms
    mj_step(model.get(), data.get());
    written += recorder.observe(*data) ? 1 : 0;
  }
  // first frame at the first step (t = 0.002), then every 0.1 s up to t = 1.0
  EXPECT_EQ(written, 10);
  ASSERT_EQ(recorder.frames_written(), 10);
  for (int i = 0; i < 10; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%06d.png", i);
    EXPECT_EQ(recorder.files()[i], dir + name);
    EXPECT_EQ(read_png(dir + name).width(), 160);
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/frame_000010.png"));
  EXPECT_EQ(recorder.frame_pattern(), dir + "/frame_%06d.png");
}

TEST_F(RenderSequenceTest, RateAboveTheStepRateGivesOneFramePerStepWithoutDuplicates) {
  FrameSequenceRecorder recorder(*renderer, options(2000.0));  // period 0.5 ms < 2 ms step
  for (int step = 0; step < 20; ++step) {
    mj_step(model.get(), data.get());
    EXPECT_TRUE(recorder.observe(*data));
    EXPECT_FALSE(recorder.observe(*data)) << "no second frame for the same time";
  }
  EXPECT_EQ(recorder.frames_written(), 20);
}

TEST_F(RenderSequenceTest, TimeOverlayAndBadRates) {
  auto with_time = options(10.0);
  with_time.overlay_time = true;
  with_time.file_prefix = "t_";
  FrameSequenceRecorder recorder(*renderer, with_time);
  mj_step(model.get(), data.get());
  ASSERT_TRUE(recorder.observe(*data));
  const Image plain = renderer->render(*data, with_time.camera, with_time.settings);
  EXPECT_NE(read_png(dir + "/t_000000.png"), plain) << "the time must be printed on the frame";
  EXPECT_THROW(FrameSequenceRecorder(*renderer, options(0.0)), RenderError);
  EXPECT_THROW(FrameSequenceRecorder(*renderer, options(-5.0)), RenderError);
}

TEST_F(RenderSequenceTest, SnapshotRecorderFeedsItsSequenceFromSteps) {
  SnapshotRecorder recorder(*renderer);
  recorder.record_sequence(options(50.0));
  for (int step = 0; step < 50; ++step) {
    mj_step(model.get(), data.get());
    recorder.after_step(*data);
  }
  ASSERT_NE(recorder.sequence(), nullptr);
  EXPECT_EQ(recorder.sequence()->frames_written(), 5);  // 0.1 s at 50 fps
}

// A stand-in ffmpeg: a shell script that records its arguments and makes the output file.
std::string write_fake_ffmpeg(const std::string& dir, const std::string& body) {
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/ffmpeg";
  std::ofstream(path) << "#!/bin/sh\n" << body;
  ::chmod(path.c_str(), 0755);
  return path;
}

TEST_F(RenderSequenceTest, Mp4WithoutFfmpegSaysSoAndKeepsTheFrames) {
  const VideoResult result = encode_mp4(dir + "/frame_%06d.png", 10.0, dir + "/run.mp4", "ffmpeg-not-installed-here");
  EXPECT_EQ(result.status, VideoResult::Status::ffmpeg_missing);
  EXPECT_NE(result.message.find("ffmpeg not found"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("frames"), std::string::npos) << result.message;
  EXPECT_EQ(find_executable("ffmpeg-not-installed-here"), std::nullopt);
  EXPECT_EQ(find_executable("sh").value_or("").ends_with("/sh"), true);
}

// scripts/setup.sh installs every package the list names: ffmpeg among them, so `--frames` writes
// its mp4 on every machine set up that way
TEST(FfmpegSetUp, TheSetUpInstallsFfmpeg) {
  std::ifstream list(std::string(OCTAMP_SOURCE_DIR) + "/scripts/debian-packages.txt");
  ASSERT_TRUE(list.good());
  bool listed = false;
  for (std::string line; std::getline(list, line);) listed = listed || line == "ffmpeg";
  EXPECT_TRUE(listed) << "scripts/debian-packages.txt has no line 'ffmpeg'";
}

TEST_F(RenderSequenceTest, Mp4CallsFfmpegWithRatePatternAndH264) {
  const std::string fake = write_fake_ffmpeg(dir + "/bin", "echo \"$@\" > \"$(dirname \"$0\")/args\"\n"
                                                           "for last; do :; done\ntouch \"$last\"\n");
  const VideoResult result = encode_mp4(dir + "/frame_%06d.png", 12.5, dir + "/out/run.mp4", fake);
  EXPECT_EQ(result.status, VideoResult::Status::written) << result.message;
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/run.mp4"));
  std::ifstream args_file(dir + "/bin/args");
  const std::string args((std::istreambuf_iterator<char>(args_file)), std::istreambuf_iterator<char>());
  EXPECT_NE(args.find("-framerate 12.5 -i " + dir + "/frame_%06d.png"), std::string::npos) << args;
  EXPECT_NE(args.find("-c:v libx264 -pix_fmt yuv420p"), std::string::npos) << args;
}

TEST_F(RenderSequenceTest, FailingFfmpegReportsItsExitAndMessage) {
  const std::string fake = write_fake_ffmpeg(dir + "/bin", "echo 'Unknown encoder libx264' >&2\nexit 3\n");
  const VideoResult result = encode_mp4(dir + "/frame_%06d.png", 10.0, dir + "/run.mp4", fake);
  EXPECT_EQ(result.status, VideoResult::Status::ffmpeg_failed);
  EXPECT_NE(result.message.find("exit 3"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("Unknown encoder libx264"), std::string::npos) << result.message;
}

}  // namespace
}  // namespace octamp::sim
