#include "sim/experiments/sweep_parameters.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace octamp::sim {

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

const std::vector<SweepParameter>& sweep_parameters() {
  // ranges: beyond them the segmentation has no sphere to speak of, the teacher is no longer a
  // careful person, or the physics reads a pose it never settles to
  static const std::vector<SweepParameter> all = {
      {"segmentation.radius", 0.05, 1.0, "m", "surveillance sphere around the target (paper Sec. III-B)",
       [](RunSettings& s) -> double& { return s.loop.segmenter.radius; }},
      {"segmentation.hysteresis", 0.0, 0.1, "m", "the sphere is entered below radius - h and left above radius + h",
       [](RunSettings& s) -> double& { return s.loop.segmenter.hysteresis; }},
      {"classify.path_tolerance", 0.0, 0.2, "m", "largest distance from the start-goal chord of a point-to-point motion",
       [](RunSettings& s) -> double& { return s.loop.grounding.fit.classify.path_tolerance; }},
      {"classify.angle_tolerance", 0.0, 1.0, "rad", "largest orientation detour of a point-to-point motion",
       [](RunSettings& s) -> double& { return s.loop.grounding.fit.classify.angle_tolerance; }},
      {"player.pass_distance", 0.001, 0.2, "m", "distance from a pass-through boundary at which the next segment starts",
       [](RunSettings& s) -> double& { return s.loop.player.pass_distance; }},
      {"player.pass_angle", 0.01, 1.0, "rad", "the same for the orientation",
       [](RunSettings& s) -> double& { return s.loop.player.pass_angle; }},
      {"player.lag_distance", 0.0, 0.5, "m",
       "phase stopping: a hand lagging its stored path by more than this slows the path's clock (0: never)",
       [](RunSettings& s) -> double& { return s.loop.player.lag_distance; }},
      {"player.lag_angle", 0.0, 3.2, "rad", "the same for the orientation (0: orientation lag ignored)",
       [](RunSettings& s) -> double& { return s.loop.player.lag_angle; }},
      {"player.speed_headroom", 1.0, 3.0, "1",
       "factor on the controller's Cartesian speed limits while a stored motion plays (1: the same limits)",
       [](RunSettings& s) -> double& { return s.loop.player.speed_headroom; }},
      {"player.settle_timeout", 0.5, 60.0, "s", "time a replayed motion has to come to rest at its final pose",
       [](RunSettings& s) -> double& { return s.loop.player.settle_timeout; }},
      {"player.scene_check_clearance", 0.0, 0.05, "m",
       "rehearsals checked against the scene: overlap that still counts as touching (0: no check)",
       [](RunSettings& s) -> double& { return s.loop.player.scene_check_clearance; }},
      {"player.max_frame_turn", 0.0, 3.2, "rad",
       "with the scene check: largest turn of a symmetric target's frame an empty-handed replay may take (0: none)",
       [](RunSettings& s) -> double& { return s.loop.player.max_frame_turn; }},
      {"player.turn_grasp_angle", 0.0, 3.2, "rad",
       "held object's axis in the hand against the demonstration's beyond which a stored turn-over asks for a new demonstration (pi or more: never)",
       [](RunSettings& s) -> double& { return s.loop.player.turn_grasp_angle; }},
      {"player.finger_roll_turn", 0.0, 3.2, "rad",
       "empty-handed motions turning the hand more than this are rehearsed and may be played with the fingers the other way up (pi or more: never)",
       [](RunSettings& s) -> double& { return s.loop.player.finger_roll_turn; }},
      {"player.demonstration_frame", 0.0, 2.0, "1",
       "non-zero: a stored motion replays in the target's symmetric frame nearest its demonstration's (0: nearest the table's x axis; 2: a container's in the demonstration's own yaw)",
       [](RunSettings& s) -> double& { return s.loop.player.demonstration_frame; }},
      {"loop.ask_when_struck", 0.0, 1.0, "1",
       "non-zero (default): with a teacher, a stored pick whose rehearsal in the scene as it stands presses the arm into something (the lifted object's own brushes aside) is asked for instead (needs player.decline_struck_clearance)",
       [](RunSettings& s) -> double& { return s.loop.ask_when_struck; }},
      {"player.decline_struck_clearance", 0.0, 0.05, "m",
       "overlap that counts as a strike when a stored pick is rehearsed in the scene before it is played (0: not rehearsed so)",
       [](RunSettings& s) -> double& { return s.loop.player.decline_struck_clearance; }},
      {"player.let_go_on_contact", 0.0, 1.0, "1",
       "non-zero: a stored set-down opens the hand where the held object comes to rest near its end (within PlayerConfig::set_down_distance; 0: it plays to its end pose)",
       [](RunSettings& s) -> double& { return s.loop.player.let_go_on_contact; }},
      {"loop.settle_time", 0.0, 10.0, "s", "rest after an action before its predicates are read",
       [](RunSettings& s) -> double& { return s.loop.settle_time; }},
      {"loop.return_to_rest", 0.0, 3.0, "1",
       "when an empty-handed arm returns to its rest posture before an action: 0 never, 1 shoulder bent back, 2 also wrist flipped, 3 whenever off rest",
       [](RunSettings& s) -> double& { return s.loop.return_to_rest; }},
      {"loop.avoid_refused", 0.0, 1.0, "1",
       "non-zero: actions the teacher could not perform are stored with their state and plans avoid them there (0: the paper's loop)",
       [](RunSettings& s) -> double& { return s.loop.avoid_refused; }},
      {"loop.redemonstrate_failed", 0.0, 1.0, "1",
       "non-zero: a context whose stored schema failed in a replay is demonstrated again the next time it comes (0: replayed however it fared)",
       [](RunSettings& s) -> double& { return s.loop.redemonstrate_failed; }},
      {"loop.ask_when_unreachable", 0.0, 1.0, "1",
       "non-zero: a stored motion whose rehearsal reaches in no way is demonstrated again instead of played (0: played)",
       [](RunSettings& s) -> double& { return s.loop.ask_when_unreachable; }},
      {"teacher.position_noise", 0.0, 0.02, "m", "the teacher's uniform waypoint offset",
       [](RunSettings& s) -> double& { return s.teacher.position_noise; }},
      {"teacher.height_noise", 0.0, 0.03, "m", "the teacher's uniform offset of approach and carry heights",
       [](RunSettings& s) -> double& { return s.teacher.height_noise; }},
      {"teacher.speed_noise", 0.0, 0.5, "1", "the teacher's uniform pace variation, a fraction of the speed limits",
       [](RunSettings& s) -> double& { return s.teacher.speed_noise; }},
  };
  return all;
}

std::vector<experiments::Setting> checked_settings(std::vector<experiments::Setting> settings) {
  const auto& known = sweep_parameters();
  std::sort(settings.begin(), settings.end(), [](const auto& a, const auto& b) { return a.key < b.key; });
  for (std::size_t i = 0; i < settings.size(); ++i) {
    const auto& s = settings[i];
    if (i > 0 && settings[i - 1].key == s.key) throw std::invalid_argument("--set " + s.key + " is given twice");
    const auto p = std::find_if(known.begin(), known.end(), [&](const SweepParameter& k) { return k.key == s.key; });
    if (p == known.end()) {
      std::string keys;
      for (const auto& k : known) keys += (keys.empty() ? "" : ", ") + k.key;
      throw std::invalid_argument("--set: unknown parameter '" + s.key + "'; known: " + keys);
    }
    if (s.value < p->min || s.value > p->max)
      throw std::invalid_argument("--set " + s.key + "=" + number(s.value) + ": out of range [" + number(p->min) + ", " +
                                  number(p->max) + "] " + p->unit);
  }
  return settings;
}

RunSettings run_settings(const std::vector<experiments::Setting>& settings) {
  RunSettings r;
  const auto& known = sweep_parameters();
  for (const auto& s : checked_settings(settings))
    for (const auto& k : known)
      if (k.key == s.key) k.field(r) = s.value;
  return r;
}

std::string sweep_parameter_help() {
  RunSettings defaults;
  std::string out;
  for (const auto& k : sweep_parameters()) {
    out += "  " + k.key + " = " + number(k.field(defaults)) + " " + k.unit + " in [" + number(k.min) + ", " +
           number(k.max) + "]: " + k.what + "\n";
  }
  return out;
}

}  // namespace octamp::sim
