#pragma once
// From an action context to a schema (paper Sec. III-B, Fig. 2): first an abstract schema whose
// root has a TRUE pre-condition and the planner's post-condition; after a demonstration, one
// leaf per segment s1(Obj)…sJ(Obj) chained by sj.done, sJ also setting the schema's
// post-condition, each leaf owning the primitive fitted to its segment.

#include <string>
#include <vector>

#include "core/demonstration/segmenter.hpp"
#include "core/motion/primitive.hpp"
#include "core/schema/behaviour.hpp"

namespace octamp::schema {

/// @param label the schema's label m (e.g. schema_label(key)); a knowledge-base name.
/// @param target_object the object the planner names as the action's target.
/// @param post_conditions what the planner expects to hold afterwards (canonicalised here).
/// @throws std::invalid_argument on names or conditions the notation cannot hold.
[[nodiscard]] Schema make_abstract_schema(const std::string& label, const std::string& target_object,
                                          const std::vector<Condition>& post_conditions);

/// Options of ground_schema().
struct GroundingOptions {
  motion::PrimitiveFitOptions fit;
  /// Anti-overshoot strategy per segment. A segment that starts inside the surveillance sphere
  /// starts where the previous one ended, so its shaped primitive first reaches the
  /// demonstrated start (in the object's frame) and replays the shape unscaled. A segment that
  /// starts outside (the transit from wherever the previous action left the hand) has no
  /// meaningful start in the object's frame: reaching the demonstrated one would first carry
  /// the hand to where it happened to be during the demonstration, so its DMP runs from the
  /// actual start instead (true, the default) or also reaches first (false).
  bool plain_dmp_outside_area = true;
  /// A point-to-point segment learned inside the sphere first reaches its demonstrated start
  /// (object frame) when the hand starts more than a few centimetres from it — e.g. the hand
  /// already inside the sphere of a tower on another part of the table, where the decay's
  /// straight line would cut through the tower's side. Transits outside the sphere never do.
  bool entry_inside_area = true;
};

/// Attaches the demonstrated segments as the leaves of `abstract`'s root. The abstract schema
/// has a single behaviour for its single target object, so every segment goes to that node —
/// the most emphasised one for Obj = target — and the schema stays one level deep.
/// Leaf j is labelled "<root>_s<j>" so that labels stay unique across a knowledge base.
/// @throws std::invalid_argument if `abstract` already has children or `segments` is empty.
[[nodiscard]] Schema ground_schema(const Schema& abstract, const std::vector<demonstration::Segment>& segments,
                                   const GroundingOptions& options = {});

/// The whole learning step: segments `record` and grounds `abstract` with the segments; a record
/// that began with an object in the hand gives the schema its HeldGrasp.
/// @throws std::invalid_argument if the record demonstrates another target than the schema's,
/// or as Segmenter::segment() and ground_schema() do.
[[nodiscard]] Schema learn_from_demonstration(const Schema& abstract, const demonstration::DemonstrationRecord& record,
                                              const demonstration::Segmenter& segmenter = demonstration::Segmenter(),
                                              const GroundingOptions& options = {});

}  // namespace octamp::schema
