#pragma once
// A CSV trace of the hand during an execution: at every physics step (or every n-th) the TCP
// pose the arm has, the pose it is commanded to, the gripper's opening, the arm's seven joint
// angles (the redundant arm reaches one TCP pose in many postures, and a replay from the
// demonstrated pose in another posture can fail to follow the same path), and which action of
// which plan the loop is on, taught or stored. What `solve --frames` shows as pictures, in
// numbers: a demonstration and a later replay of its schema can be laid over each other to see
// where along the path they part (e.g. where a turn of the wrist is made). After the hand's
// columns come each scene object's position and tilt (`<name>_x,_y,_z,_tilt`, tilt in rad from
// upright), so a replay that strikes a neighbour can be compared with the scene the motion was
// demonstrated in.

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "sim/execution/execution_loop.hpp"

namespace octamp::sim {

/// Writes one CSV row per sampled physics step. Rows are flushed when the writer is destroyed.
class MotionTrace {
 public:
  /// An object whose pose is traced: its name (the columns' prefix) and its MuJoCo body.
  struct TracedObject {
    std::string name;
    int body = -1;
  };

  /// Opens (truncates) `path`; one row every `every` physics steps (>= 1); `objects` add four
  /// columns each after kHeader's.
  /// @throws std::runtime_error naming the file when it cannot be written, std::invalid_argument for every < 1.
  MotionTrace(const std::string& path, int every = 1, std::vector<TracedObject> objects = {});

  /// The hand's columns, in order (the file's first line begins with them).
  static constexpr const char* kHeader =
      "time,plan,step,action,source,tcp_x,tcp_y,tcp_z,tcp_qw,tcp_qx,tcp_qy,tcp_qz,"
      "target_x,target_y,target_z,target_qw,target_qx,target_qy,target_qz,gripper_width,"
      "q1,q2,q3,q4,q5,q6,q7";

  void observe(const PhysicsMoment& moment);
  [[nodiscard]] long rows() const noexcept { return rows_; }

 private:
  struct Close {
    void operator()(std::FILE* f) const noexcept { std::fclose(f); }
  };
  std::unique_ptr<std::FILE, Close> file_;
  std::string path_;
  int every_;
  std::vector<TracedObject> objects_;
  long seen_ = 0;
  long rows_ = 0;
};

}  // namespace octamp::sim
