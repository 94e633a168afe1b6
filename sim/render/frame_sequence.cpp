#include "sim/render/frame_sequence.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/render/render_error.hpp"

extern char** environ;

namespace octamp::sim {
namespace {

// Tolerance on "time has reached the frame time": steps accumulate rounding, and a frame due at
// exactly 0.1 s must not slip to the next step because time reads 0.09999999999.
constexpr double kTimeSlack = 1e-9;

std::string numbered(const std::string& prefix, long index) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%06ld", index);
  return prefix + digits + ".png";
}

}  // namespace

FrameSequenceRecorder::FrameSequenceRecorder(OffscreenRenderer& renderer, FrameSequenceOptions options)
    : renderer_(&renderer), options_(std::move(options)) {
  if (!(options_.frames_per_second > 0.0) || !std::isfinite(options_.frames_per_second)) {
    throw RenderError("frame sequence rate must be a positive number of frames per second, got " +
                      std::to_string(options_.frames_per_second));
  }
  if (options_.directory.empty()) throw RenderError("frame sequence needs an output directory");
  std::error_code ec;
  std::filesystem::create_directories(options_.directory, ec);
  if (ec) throw RenderError("cannot create frame folder " + options_.directory + ": " + ec.message());
}

bool FrameSequenceRecorder::observe(const mjData& data) {
  if (!start_time_) start_time_ = data.time;
  const double period = 1.0 / options_.frames_per_second;
  const double due = *start_time_ + static_cast<double>(next_index_) * period;
  if (data.time + kTimeSlack < due) return false;

  FrameSettings settings = options_.settings;
  if (options_.overlay_time) {
    char text[64];
    std::snprintf(text, sizeof text, "t = %.3f s", data.time);
    settings.overlay_text = text;
  }
  const std::string path =
      (std::filesystem::path(options_.directory) / numbered(options_.file_prefix, frames_written())).string();
  write_png(renderer_->render(data, options_.camera, settings), path, options_.compression);
  files_.push_back(path);
  // skip frame times this step jumped over, so the sequence keeps its rate instead of bunching
  next_index_ = static_cast<long>(std::floor((data.time + kTimeSlack - *start_time_) / period)) + 1;
  return true;
}

std::string FrameSequenceRecorder::frame_pattern() const {
  return (std::filesystem::path(options_.directory) / (options_.file_prefix + "%06d.png")).string();
}

std::optional<std::string> find_executable(const std::string& name) {
  if (name.empty()) return std::nullopt;
  if (name.find('/') != std::string::npos) {
    if (::access(name.c_str(), X_OK) == 0) return name;
    return std::nullopt;
  }
  const char* path = std::getenv("PATH");
  std::stringstream folders(path != nullptr ? path : "");
  std::string folder;
  while (std::getline(folders, folder, ':')) {
    const std::string candidate = (std::filesystem::path(folder.empty() ? "." : folder) / name).string();
    if (::access(candidate.c_str(), X_OK) == 0 && !std::filesystem::is_directory(candidate)) return candidate;
  }
  return std::nullopt;
}

// ffmpeg is run with posix_spawn and an argument vector, not a shell, so paths need no quoting;
// its stderr goes to a file next to the output and becomes the message if it fails.
VideoResult encode_mp4(const std::string& frame_pattern, double frames_per_second, const std::string& output,
                       const std::string& ffmpeg) {
  const std::optional<std::string> program = find_executable(ffmpeg);
  if (!program) {
    return {VideoResult::Status::ffmpeg_missing,
            "ffmpeg not found (looked for '" + ffmpeg + "' on PATH): no mp4 written; the PNG frames " + frame_pattern +
                " are kept (install it with apt-get install ffmpeg)"};
  }
  const std::filesystem::path out(output);
  std::error_code ec;
  if (!out.parent_path().empty()) std::filesystem::create_directories(out.parent_path(), ec);
  const std::string log = output + ".ffmpeg.log";
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", frames_per_second);

  // even sizes: yuv420p, the pixel format every player decodes, needs them
  std::vector<std::string> args = {*program, "-y", "-loglevel", "error", "-framerate", rate, "-i", frame_pattern,
                                   "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-pix_fmt", "yuv420p",
                                   output};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, program->c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    return {VideoResult::Status::ffmpeg_failed, "cannot start " + *program + ": " + std::strerror(spawned)};
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && std::filesystem::exists(output);
  std::ifstream log_file(log);
  std::string log_text((std::istreambuf_iterator<char>(log_file)), std::istreambuf_iterator<char>());
  std::filesystem::remove(log, ec);
  if (!ok) {
    return {VideoResult::Status::ffmpeg_failed,
            *program + " failed to encode " + frame_pattern + " into " + output +
                (WIFEXITED(status) ? " (exit " + std::to_string(WEXITSTATUS(status)) + ")" : " (killed)") +
                (log_text.empty() ? "" : ": " + log_text)};
  }
  return {VideoResult::Status::written, "wrote " + output + " from " + frame_pattern};
}

}  // namespace octamp::sim
