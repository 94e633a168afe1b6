#include "sim/execution/motion_trace.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <mujoco/mujoco.h>

namespace octamp::sim {

MotionTrace::MotionTrace(const std::string& path, int every, std::vector<TracedObject> objects)
    : path_(path), every_(every), objects_(std::move(objects)) {
  if (every < 1) throw std::invalid_argument("motion trace: one row every " + std::to_string(every) + " steps (must be >= 1)");
  file_.reset(std::fopen(path.c_str(), "w"));
  if (!file_) throw std::runtime_error("motion trace " + path + ": cannot be written (" + std::strerror(errno) + ")");
  std::fputs(kHeader, file_.get());
  for (const TracedObject& o : objects_) std::fprintf(file_.get(), ",%s_x,%s_y,%s_z,%s_tilt", o.name.c_str(), o.name.c_str(), o.name.c_str(), o.name.c_str());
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
  const mjData* d = m.world.raw();
  for (const TracedObject& o : objects_) {
    const mjtNum* x = d->xpos + 3 * o.body;
    // xmat row-major: its last row is the world z axis in the body's frame, [8] its own z's z
    const double tilt = std::acos(std::clamp(d->xmat[9 * o.body + 8], -1.0, 1.0));
    std::fprintf(file_.get(), ",%.5f,%.5f,%.5f,%.4f", x[0], x[1], x[2], tilt);
  }
  std::fputc('\n', file_.get());
  if (std::ferror(file_.get())) throw std::runtime_error("motion trace " + path_ + ": write failed");
  ++rows_;
}

}  // namespace octamp::sim
