#include "sim/teaching/teaching_oracle.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "core/statespace/seed_mixing.hpp"
#include "sim/teaching/lesson.hpp"
#include "sim/teaching/skill.hpp"

namespace octamp::sim {

namespace {

// the request's text hashed from the teacher's seed: a demonstration's variation depends on
// them alone, on every platform
std::uint64_t requestSeed(std::uint64_t seed, const TeachingRequest& request) {
  std::uint64_t h = statespace::kFnvOffsetBasis ^ seed;
  for (const auto* a : {&request.previous, &request.now, &request.next}) h = statespace::fnv1a(a->str() + "|", h);
  return statespace::splitmix64(h);
}


}  // namespace

TeachingOracle::TeachingOracle(const TaskScene& scene, std::uint64_t seed, OracleConfig config)
    : scene_(&scene), config_(config), seed_(seed) {
  const auto& spec = scene.spec();
  for (const auto& use : spec.teacher_skills) {
    const std::string at = spec.file + ":" + std::to_string(use.line) + ": error: the teacher's skill for '" + use.op + "': ";
    const Skill* skill = findSkill(use.skill);
    if (skill == nullptr) {
      std::string known;
      for (const auto& k : teacherSkills()) known += (known.empty() ? "" : ", ") + k.name;
      throw scenario::ScenarioError(at + "no skill is called '" + use.skill + "' (the teacher's skills: " + known + ")");
    }
    if (const std::string wrong = skill->check(use); !wrong.empty()) throw scenario::ScenarioError(at + wrong);
  }
}

TeacherOutcome TeachingOracle::demonstrate(World& world, Robot& robot, const TeachingRequest& request) {
  const auto& spec = scene_->spec();
  const scenario::SkillUse* use = spec.skill_for(request.now.name);
  if (use == nullptr)
    throw std::invalid_argument("teacher: " + spec.file + " declares no skill for the operator '" + request.now.name +
                                "' (its 'teacher' section)");
  const scenario::SkillUse* next_use = request.next.name.empty() ? nullptr : spec.skill_for(request.next.name);
  const SkillStep step{request.now, *use, request.next.name.empty() ? nullptr : &request.next, next_use};
  std::mt19937_64 rng(requestSeed(seed_, request));
  Lesson lesson(*scene_, world, robot, config_, rng);
  const ControllerConfig normal = robot.arm().config();
  // a person's pace varies from one demonstration to the next
  const double pace = 1.0 + lesson.jitter(config_.speed_noise);
  const ScopedSpeedLimits paced(robot.arm(), normal.max_linear_speed * pace, normal.max_angular_speed * pace);
  const std::optional<std::string> failure = findSkill(use->skill)->perform(lesson, step);
  return {!failure.has_value(), failure.value_or("")};
}

}  // namespace octamp::sim
