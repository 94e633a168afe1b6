#pragma once
// Objects and table parts grouped by shape, measured in the model: a keying may name an object
// by what it is physically (its shape and size) instead of by its label, so that a motion taught
// on one cup serves an identical one. Derived from the scene alone, never from a list.

#include <map>
#include <string>

#include "sim/scenario/task_scene.hpp"

namespace octamp::sim {

/// Largest difference, per measured size, between two things of one shape class (m).
inline constexpr double kShapeTolerance = 0.002;

/// The shape class of every object and table part that shares its shape with another: objects
/// agree in height, radius and floor plate (ObjectGeometry), parts in their top's extent, each
/// within `tolerance`; objects and parts never share a class. A class is named after its
/// members' type ("cup", "box"; "tablepart" for parts), numbered ("box-2") when one type has
/// several classes. Things of a shape of their own are left out (they keep their label).
[[nodiscard]] std::map<std::string, std::string> shapeClasses(const TaskScene& scene, double tolerance = kShapeTolerance);

}  // namespace octamp::sim
