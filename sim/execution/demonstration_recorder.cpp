#include "sim/execution/demonstration_recorder.hpp"

#include <chrono>
#include <ctime>

#include "sim/scenario/target_frame.hpp"
#include "sim/grasp/held_object.hpp"

namespace octamp::sim {

DemonstrationRecorder::DemonstrationRecorder(const TaskScene& scene, const Robot& robot, std::string target,
                                             std::string source)
    : scene_(&scene), robot_(&robot) {
  record_.target_object = std::move(target);
  record_.source = std::move(source);
  // simulated demonstrations carry no wall-clock time: the same seed gives the same record
  record_.recorded_at = "1970-01-01T00:00:00Z";
  for (const auto& o : scene.spec().objects)
    if (o.name != record_.target_object) record_.others.push_back({o.name, {}});
  was_closing_ = robot.gripper().closing();
}

void DemonstrationRecorder::sample(const World& world) {
  if (!base_inv_) base_inv_ = robotBase(world).inverse();  // a fixed body: read once
  const Pose& base_inv = *base_inv_;
  if (record_.samples.empty()) record_.held_object = heldObject(*scene_, *robot_, world, record_.target_object);
  demonstration::DemonstrationSample s;
  s.time = world.time();
  s.end_effector = base_inv * robot_->arm().tcpPose(world);
  s.target = base_inv * targetFrame(*scene_, world, record_.target_object);
  // the finger drive reverses direction: that is the command the teacher gave at this step
  const bool closing = robot_->gripper().closing();
  if (closing != was_closing_) s.gripper = closing ? demonstration::GripperCommand::Close : demonstration::GripperCommand::Open;
  was_closing_ = closing;
  if (!record_.samples.empty() && !(s.time > record_.samples.back().time)) return;
  record_.samples.push_back(s);
  for (auto& track : record_.others) track.poses.push_back(base_inv * world.bodyPose(scene_->objectBody(track.name)));
}

demonstration::DemonstrationRecord DemonstrationRecorder::finish() const {
  record_.validate();
  return record_;
}

}  // namespace octamp::sim
