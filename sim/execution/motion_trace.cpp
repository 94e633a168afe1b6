#include "sim/execution/motion_trace.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <mujoco/mujoco.h>

namespace octamp::sim {

MotionTrace::MotionTrace(const std::string& path, int every) : path_(path), every_(every) {
  if (every < 1) throw std::invalid_argument("motion trace: one row every " + std::to_string(every) + " steps (must be >= 1)");
  file_.reset(std::fopen(path.c_str(), "w"));
  if (!file_) throw std::runtime_error("motion trace " + path + ": cannot be written (" + std::strerror(errno) + ")");
  std::fputs(kHeader, file_.get());
  std::fputc('\n', file_.get());
}

void MotionTrace::observe(const PhysicsMoment& m) {
  if (seen_++ % every_ != 0) return;
  const Pose tcp = m.robot.arm().tcpPose(m.world);
  const Pose& target = m.robot.arm().target();
  // an action holds no comma or quote ("(pick-side whitec tablem)"), so it needs no quoting
  std::fprintf(file_.get(), "%.4f,%d,%d,%.*s,%s", m.world.time(), m.plan, m.step, static_cast<int>(m.action.size()),
               m.action.data(), m.step < 0 ? "" : (m.demonstrated ? "teacher" : "stored"));
  for (const Pose* p : {&tcp, &target})
    std::fprintf(file_.get(), ",%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f", p->position.x(), p->position.y(), p->position.z(),
                 p->orientation.w(), p->orientation.x(), p->orientation.y(), p->orientation.z());
  std::fprintf(file_.get(), ",%.5f", m.robot.gripper().width(m.world));
  for (const int a : m.robot.arm().layout().qpos) std::fprintf(file_.get(), ",%.5f", m.world.raw()->qpos[a]);
  std::fputc('\n', file_.get());
  if (std::ferror(file_.get())) throw std::runtime_error("motion trace " + path_ + ": write failed");
  ++rows_;
}

}  // namespace octamp::sim
