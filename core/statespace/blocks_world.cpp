#include "core/statespace/blocks_world.hpp"

namespace octamp::statespace {

std::string reverse_tower_problem(int n) {
  std::string objs, init = "(handempty) (ontable b1) (clear b" + std::to_string(n) + ")", goal;
  for (int i = 1; i <= n; ++i) objs += " b" + std::to_string(i);
  for (int i = 2; i <= n; ++i) init += " (on b" + std::to_string(i) + " b" + std::to_string(i - 1) + ")";
  for (int i = 1; i < n; ++i) goal += " (on b" + std::to_string(i) + " b" + std::to_string(i + 1) + ")";
  return "(define (problem rev) (:domain blocksworld) (:objects" + objs + " - block) (:init " + init +
         ") (:goal (and" + goal + ")))";
}

}  // namespace octamp::statespace
