#include "experiments/batch/run_settings.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "core/execution/keyings.hpp"

namespace octamp::experiments {

namespace {

std::string number_text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// the whole of `text` as a finite number
std::optional<double> number_of(const std::string& text) {
  double v = 0.0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

template <typename Enum>
void visit_choice(SettingVisitor& v, const SettingInfo& info, const std::vector<std::string>& names, Enum& field) {
  int value = static_cast<int>(field);
  v.choice(info, names, value);
  field = static_cast<Enum>(value);
}

// Sets the one setting it is given, typed by the description it meets.
class Applier final : public SettingVisitor {
 public:
  explicit Applier(const Setting& s) : s_(s) {}
  [[nodiscard]] bool found() const { return found_; }
  [[nodiscard]] const SettingValue& typed() const { return typed_; }

  void number(const SettingInfo& info, double& value) override {
    if (info.key != s_.key) return;
    found_ = true;
    std::optional<double> v;
    if (const double* d = std::get_if<double>(&s_.value)) v = std::isfinite(*d) ? std::optional(*d) : std::nullopt;
    else if (const std::string* t = std::get_if<std::string>(&s_.value)) v = number_of(*t);
    if (!v) throw std::invalid_argument(s_.key + "=" + to_string(s_.value) + ": not a finite number (" + info.unit + ")");
    if (*v < info.min || *v > info.max)
      throw std::invalid_argument(s_.key + "=" + number_text(*v) + ": out of range [" + number_text(info.min) + ", " + number_text(info.max) +
                                  "] " + info.unit);
    value = *v;
    typed_ = *v;
  }

  void flag(const SettingInfo& info, bool& value) override {
    if (info.key != s_.key) return;
    found_ = true;
    std::optional<bool> v;
    if (const bool* b = std::get_if<bool>(&s_.value)) v = *b;
    else if (const double* d = std::get_if<double>(&s_.value)) v = *d == 1.0 ? std::optional(true) : *d == 0.0 ? std::optional(false) : std::nullopt;
    else {
      const std::string& t = std::get<std::string>(s_.value);
      if (t == "true" || t == "on" || t == "1") v = true;
      else if (t == "false" || t == "off" || t == "0") v = false;
    }
    if (!v) throw std::invalid_argument(s_.key + "=" + to_string(s_.value) + ": a switch takes true or false (on/off, 1/0)");
    value = *v;
    typed_ = *v;
  }

  void choice(const SettingInfo& info, const std::vector<std::string>& names, int& value) override {
    if (info.key != s_.key) return;
    found_ = true;
    int v = -1;
    const std::string t = to_string(s_.value);
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == t) v = static_cast<int>(i);
    // a choice's position is accepted as well, as sweeps write numbers
    if (const auto n = number_of(t); v < 0 && n && *n == std::floor(*n) && *n >= 0 && *n < static_cast<double>(names.size()))
      v = static_cast<int>(*n);
    if (v < 0) {
      std::string all;
      for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
      throw std::invalid_argument(s_.key + "=" + t + ": takes one of " + all);
    }
    value = v;
    typed_ = names[static_cast<std::size_t>(v)];
  }

 private:
  const Setting& s_;
  bool found_ = false;
  SettingValue typed_;
};

// Collects the keys, or a help line per setting with its default.
class Lister final : public SettingVisitor {
 public:
  std::vector<std::string> keys;
  std::string help;

  void number(const SettingInfo& info, double& value) override {
    keys.push_back(info.key);
    help += "  " + info.key + " = " + number_text(value) + " " + info.unit + " in [" + number_text(info.min) +
            ", " + number_text(info.max) + "]: " + info.what + "\n";
  }
  void flag(const SettingInfo& info, bool& value) override {
    keys.push_back(info.key);
    help += "  " + info.key + " = " + (value ? "true" : "false") + " (true|false): " + info.what + "\n";
  }
  void choice(const SettingInfo& info, const std::vector<std::string>& names, int& value) override {
    keys.push_back(info.key);
    std::string all;
    for (const auto& n : names) all += (all.empty() ? "" : "|") + n;
    help += "  " + info.key + " = " + names[static_cast<std::size_t>(value)] + " (" + all + "): " + info.what + "\n";
  }
};

}  // namespace

void visit_settings(RunSettings& s, SettingVisitor& v) {
  // ranges: beyond them the segmentation has no sphere to speak of, the teacher is no longer a
  // careful person, or the physics reads a pose it never settles to
  auto& loop = s.loop;
  auto& player = s.loop.player;
  v.number({"segmentation.radius", "m", "surveillance sphere around the target (paper Sec. III-B)", 0.05, 1.0},
           loop.segmenter.radius);
  v.number({"segmentation.hysteresis", "m", "the sphere is entered below radius - h and left above radius + h", 0.0, 0.1},
           loop.segmenter.hysteresis);
  v.number({"classify.path_tolerance", "m", "largest distance from the start-goal chord of a point-to-point motion", 0.0, 0.2},
           loop.grounding.fit.classify.path_tolerance);
  v.number({"classify.angle_tolerance", "rad", "largest orientation detour of a point-to-point motion", 0.0, 1.0},
           loop.grounding.fit.classify.angle_tolerance);
  v.number({"player.pass_distance", "m", "distance from a pass-through boundary at which the next segment starts", 0.001, 0.2},
           player.pass_distance);
  v.number({"player.pass_angle", "rad", "the same for the orientation", 0.01, 1.0}, player.pass_angle);
  v.number({"player.lag_distance", "m",
            "phase stopping: a hand lagging its stored path by more than this slows the path's clock (0: never)", 0.0, 0.5},
           player.lag_distance);
  v.number({"player.lag_angle", "rad", "the same for the orientation (0: orientation lag ignored)", 0.0, 3.2}, player.lag_angle);
  v.number({"player.speed_headroom", "1",
            "factor on the controller's Cartesian speed limits while a stored motion plays (1: the same limits)", 1.0, 3.0},
           player.speed_headroom);
  v.number({"player.settle_timeout", "s", "time a replayed motion has to come to rest at its final pose", 0.5, 60.0},
           player.settle_timeout);
  v.number({"player.scene_check_clearance", "m",
            "rehearsals checked against the scene: overlap that still counts as touching (0: no check)", 0.0, 0.05},
           player.scene_check_clearance);
  v.number({"player.max_frame_turn", "rad",
            "with the scene check: largest turn of a symmetric target's frame an empty-handed replay may take (0: none)", 0.0,
            3.2},
           player.max_frame_turn);
  v.number({"player.turn_grasp_angle", "rad",
            "held object's axis in the hand against the demonstration's beyond which a stored turn-over asks for a new "
            "demonstration (pi or more: never)",
            0.0, 3.2},
           player.turn_grasp_angle);
  v.number({"player.finger_roll_turn", "rad",
            "empty-handed motions turning the hand more than this are rehearsed and may be played with the fingers the other "
            "way up (pi or more: never)",
            0.0, 3.2},
           player.finger_roll_turn);
  visit_choice(v,
               {"player.follow_target", "",
                "when a stored motion reads its target's pose: once as it starts, as each segment starts, or every control "
                "step, carrying the running segment along (paper Fig. 9)"},
               {"schema_start", "segment_start", "continuous"}, player.follow_target);
  v.flag({"player.demonstration_frame", "",
          "a stored motion replays in the target's symmetric frame nearest its demonstration's (false: nearest the table's x "
          "axis)"},
         player.demonstration_frame);
  v.flag({"loop.ask_when_struck", "",
          "with a teacher, a stored pick whose rehearsal in the scene as it stands presses the arm into something (the lifted "
          "object's own brushes aside) is asked for instead (needs player.decline_struck_clearance)"},
         loop.ask_when_struck);
  v.number({"player.decline_struck_clearance", "m",
            "overlap that counts as a strike when a stored pick is rehearsed in the scene before it is played (0: not "
            "rehearsed so)",
            0.0, 0.05},
           player.decline_struck_clearance);
  v.flag({"player.let_go_on_contact", "",
          "a stored set-down opens the hand where the held object comes to rest near its end (false: it plays to its end pose)"},
         player.let_go_on_contact);
  v.number({"loop.settle_time", "s", "rest after an action before its predicates are read", 0.0, 10.0}, loop.settle_time);
  visit_choice(v,
               {"loop.return_to_rest", "",
                "when an empty-handed arm returns to its rest posture before an action: never, with its shoulder bent back, "
                "also with its wrist flipped, or whenever off rest"},
               {"never", "shoulder_bent_back", "off_rest_branch", "always"}, loop.return_to_rest);
  v.flag({"loop.avoid_refused", "",
          "actions the teacher could not perform are stored with their state and plans avoid them there (false: the paper's "
          "loop)"},
         loop.avoid_refused);
  v.flag({"loop.redemonstrate_failed", "",
          "a context whose stored schema failed in a replay is demonstrated again the next time it comes (false: replayed "
          "however it fared)"},
         loop.redemonstrate_failed);
  v.number({"disturbance.probability", "1",
            "that a problem is disturbed: an object drawn from its seed is slid along the table as the hand first comes "
            "near it (0: none)",
            0.0, 1.0},
           s.disturbance.probability);
  visit_choice(v, {"disturbance.kind", "", "what is done to the object: slid along the table, or its top knocked and let go"},
               {"slide", "knock"}, s.disturbance.kind);
  v.number({"disturbance.size", "m",
            "how far the object is slid (or its top led, knocked), in a direction drawn from the problem's seed", 0.0, 0.3},
           s.disturbance.size);
  v.number({"disturbance.turn", "deg", "largest turn about the vertical it is given, drawn in [-turn, turn]", 0.0, 180.0},
           s.disturbance.turn);
  v.number({"disturbance.near", "m", "hand distance from the object at which it is slid", 0.01, 1.0}, s.disturbance.near);
  v.number({"disturbance.duration", "s", "time the slide takes", 0.05, 5.0}, s.disturbance.duration);
  v.flag({"disturbance.during_replay_only", "",
          "the hand's coming near counts only while a stored motion plays (false: also while the teacher demonstrates)"},
         s.disturbance.during_replay_only);
  v.number({"teacher.position_noise", "m", "the teacher's uniform waypoint offset", 0.0, 0.02}, s.teacher.position_noise);
  v.number({"teacher.height_noise", "m", "the teacher's uniform offset of approach and carry heights", 0.0, 0.03},
           s.teacher.height_noise);
  v.number({"teacher.speed_noise", "1", "the teacher's uniform pace variation, a fraction of the speed limits", 0.0, 0.5},
           s.teacher.speed_noise);
}

std::vector<Setting> checked_settings(std::vector<Setting> settings) {
  std::sort(settings.begin(), settings.end(), [](const auto& a, const auto& b) { return a.key < b.key; });
  for (std::size_t i = 0; i < settings.size(); ++i) {
    Setting& s = settings[i];
    if (i > 0 && settings[i - 1].key == s.key) throw std::invalid_argument(s.key + " is given twice");
    RunSettings scratch;
    Applier apply(s);
    visit_settings(scratch, apply);
    if (!apply.found()) {
      Lister all;
      visit_settings(scratch, all);
      std::string keys;
      for (const auto& k : all.keys) keys += (keys.empty() ? "" : ", ") + k;
      throw std::invalid_argument("unknown parameter '" + s.key + "'; known: " + keys);
    }
    s.value = apply.typed();
  }
  return settings;
}

std::vector<Setting> parse_settings(const std::vector<std::string>& texts) {
  std::vector<Setting> settings;
  for (const auto& text : texts) settings.push_back(parse_setting(text));
  return checked_settings(std::move(settings));
}

RunSettings run_settings(const std::vector<Setting>& settings) {
  RunSettings r;
  for (const auto& s : checked_settings(settings)) {
    Applier apply(s);
    visit_settings(r, apply);
  }
  return r;
}

RunSettings run_settings(const std::vector<Setting>& settings, const std::string& mode, int max_replans) {
  RunSettings r = run_settings(settings);
  execution::KeyingChoice keying = execution::keying_by_name(mode);
  r.loop.mode = keying.kind;
  r.loop.keying = std::move(keying.keying);
  r.loop.max_replans = max_replans;
  return r;
}

std::vector<std::string> loop_setting_texts(const std::string& loop) {
  if (loop == "octamp") return {};
  if (loop == "paper") return {"loop.ask_when_struck=0", "loop.avoid_refused=0", "loop.redemonstrate_failed=0"};
  throw std::invalid_argument("unknown loop '" + loop + "' (expected octamp or paper)");
}

std::string setting_help() {
  RunSettings defaults;
  Lister lister;
  visit_settings(defaults, lister);
  return lister.help;
}

}  // namespace octamp::experiments
