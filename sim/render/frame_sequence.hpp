#pragma once
// Frame sequences of a simulated run: numbered PNGs at a fixed rate of simulated time, and an
// mp4 made from them by ffmpeg (scripts/setup.sh installs it; without it the PNGs stay).

#include <optional>
#include <string>
#include <vector>

#include "sim/render/offscreen_renderer.hpp"

namespace octamp::sim {

/// What a frame sequence records and where. `frames_per_second` counts simulated seconds.
struct FrameSequenceOptions {
  std::string directory{};             ///< created if missing
  double frames_per_second = 30.0;
  CameraChoice camera = NamedCamera{"front"};
  FrameSettings settings{};
  std::string file_prefix = "frame_";  ///< files are <prefix>000000.png, <prefix>000001.png, ...
  bool overlay_time = false;           ///< print "t = 1.234 s" in the top-left corner
  PngCompression compression = PngCompression::fast;  ///< frames are many and mostly feed a video
};

/// Writes frames of a running simulation as numbered PNGs. Call observe() after each physics
/// step; it renders only when simulated time has reached the next frame time, so the physics
/// loop pays nothing between frames. If a step is longer than the frame period, frames that fell
/// inside it are skipped rather than duplicated. Keeps a reference to the renderer.
class FrameSequenceRecorder {
 public:
  /// @throws RenderError for a rate that is not positive or a folder that cannot be made.
  FrameSequenceRecorder(OffscreenRenderer& renderer, FrameSequenceOptions options);

  /// Writes a frame when one is due. @return whether a frame was written.
  bool observe(const mjData& data);

  [[nodiscard]] int frames_written() const { return static_cast<int>(files_.size()); }
  [[nodiscard]] const std::vector<std::string>& files() const { return files_; }
  /// printf-style pattern of the file names, as ffmpeg's image2 demuxer reads it.
  [[nodiscard]] std::string frame_pattern() const;
  [[nodiscard]] const FrameSequenceOptions& options() const { return options_; }

 private:
  OffscreenRenderer* renderer_ = nullptr;
  FrameSequenceOptions options_;
  std::optional<double> start_time_;
  long next_index_ = 0;  ///< index k of the next due frame, due at start + k / rate
  std::vector<std::string> files_;
};

/// Outcome of encode_mp4; `message` says what happened in words fit for a log.
struct VideoResult {
  enum class Status { written, ffmpeg_missing, ffmpeg_failed };
  Status status = Status::ffmpeg_missing;
  std::string message{};
};

/// Encodes numbered PNGs (`frame_pattern` as from FrameSequenceRecorder) into an H.264 mp4 at
/// `frames_per_second`. `ffmpeg` is a name searched on PATH or a path. Never throws for a missing
/// or failing ffmpeg: that is a status, since the PNGs stay either way.
[[nodiscard]] VideoResult encode_mp4(const std::string& frame_pattern, double frames_per_second,
                                     const std::string& output, const std::string& ffmpeg = "ffmpeg");

/// Full path of an executable: `name` itself when it contains '/', else the first match on PATH.
[[nodiscard]] std::optional<std::string> find_executable(const std::string& name);

}  // namespace octamp::sim
