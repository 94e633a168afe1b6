#include "core/schema/schema_builder.hpp"

#include <cmath>
#include <stdexcept>

#include "core/schema/knowledge_base.hpp"

namespace octamp::schema {

Schema make_abstract_schema(const std::string& label, const std::string& target_object,
                            const std::vector<Condition>& post_conditions) {
  Schema s;
  s.root.label = label;
  s.root.object = target_object;
  for (const auto& c : post_conditions) s.root.post_conditions.push_back(canonical_condition(c));
  // printing validates the label and object against the notation, so bad names fail here
  (void)print_schema(s);
  return s;
}

Schema ground_schema(const Schema& abstract, const std::vector<demonstration::Segment>& segments,
                     const GroundingOptions& options) {
  if (!abstract.root.children.empty())
    throw std::invalid_argument("ground_schema: '" + abstract.label() + "' is already grounded");
  if (segments.empty()) throw std::invalid_argument("ground_schema: no segments for '" + abstract.label() + "'");
  Schema s = abstract;
  s.root.children.reserve(segments.size());
  for (std::size_t j = 0; j < segments.size(); ++j) {
    const auto& seg = segments[j];
    Behaviour leaf;
    leaf.label = abstract.label() + "_s" + std::to_string(j + 1);
    leaf.object = abstract.root.object;
    // s1 is released by TRUE, sj by s(j-1).done: the demonstrated order becomes the executed one
    if (j > 0) leaf.releasers.push_back(s.root.children.back().done_condition());
    leaf.post_conditions.push_back(leaf.done_condition());
    if (j + 1 == segments.size())
      leaf.post_conditions.insert(leaf.post_conditions.end(), abstract.root.post_conditions.begin(),
                                  abstract.root.post_conditions.end());
    leaf.primitive = motion::MotionPrimitive::fit(seg.times, seg.poses, options.fit);
    if (const motion::ShapedPrimitive* shaped = leaf.primitive->shaped();
        shaped && !seg.inside_area && options.plain_dmp_outside_area) {
      motion::ShapedPrimitive plain = *shaped;
      plain.reach_first = false;
      leaf.primitive = motion::MotionPrimitive(std::move(plain));
    }
    if (const motion::LinearPrimitive* linear = leaf.primitive->linear();
        linear && seg.inside_area && options.entry_inside_area) {
      motion::LinearPrimitive entering = *linear;
      entering.entry_first = true;
      leaf.primitive = motion::MotionPrimitive(std::move(entering));
    }
    leaf.gripper_at_end = seg.gripper_at_end;
    s.root.children.push_back(std::move(leaf));
  }
  return s;
}

Schema learn_from_demonstration(const Schema& abstract, const demonstration::DemonstrationRecord& record,
                                const demonstration::Segmenter& segmenter, const GroundingOptions& options) {
  if (record.target_object != abstract.root.object)
    throw std::invalid_argument("learn_from_demonstration: the demonstration monitors '" + record.target_object +
                                "' but schema '" + abstract.label() + "' targets '" + abstract.root.object + "'");
  Schema s = ground_schema(abstract, segmenter.segment(record), options);
  const Eigen::Vector3d frame_x = record.samples.front().target.orientation * Eigen::Vector3d::UnitX();
  s.frame_yaw = std::atan2(frame_x.y(), frame_x.x());
  if (!record.held_object.empty()) {
    const auto* held = record.track(record.held_object);
    if (held == nullptr) throw std::invalid_argument("learn_from_demonstration: held object '" + record.held_object + "' has no track");
    const auto& first = record.samples.front();
    s.held = HeldGrasp{first.end_effector.inverse() * held->poses.front(), first.target.inverse() * held->poses.front()};
  }
  return s;
}

}  // namespace octamp::schema
