#pragma once
// The PDDL requirements octamp reads, and the warnings for supported constructs a file uses
// without declaring their requirement. Internal to the readers; parser.hpp is the API.

#include <functional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "core/pddl/ast.hpp"
#include "core/pddl/reader.hpp"

namespace octamp::pddl::detail {

/// Reads a (:requirements ...) body up to its closing paren and returns the requirements
/// with the ones they imply. @throws PddlError on a requirement octamp does not support.
[[nodiscard]] std::vector<std::string> parse_requirements(Cursor& c);

/// The requirements a file may rely on, and the warnings for the supported constructs it uses
/// without them. Fast Downward reads a construct whatever the requirements say, and IPC
/// domains rely on that (docs/planner.md lists the benchmark tasks that do), so octamp reads
/// them too rather than make users edit files every other planner reads. Each missing
/// requirement is reported once, at its first use: one declaration fixes every use.
/// Requirements octamp does not support stay errors (parse_requirements and the numeric
/// forms), declared or not.
class RequirementUse {
 public:
  explicit RequirementUse(std::vector<PddlWarning>& out) : out_(out) {}

  void declare(const std::vector<std::string>& requirements) { declared_.insert(requirements.begin(), requirements.end()); }
  /// A requirement already reported for another file (the domain, for its problem).
  void already_reported(const std::string& requirement) { reported_.insert(requirement); }
  [[nodiscard]] bool declares(std::string_view requirement) const { return declared_.count(requirement) > 0; }

  /// A construct at `at` needs `requirement`. `used()` gives the start of the message, e.g.
  /// "'forall' used in the precondition of 'a'"; it is only called when a warning is due, so
  /// the common (declared) case assembles no text.
  template <typename Used>
  void need(std::string_view requirement, const SourceLocation& at, Used&& used) {
    if (declares(requirement) || reported_.count(requirement)) return;
    reported_.emplace(requirement);
    out_.push_back({at, std::string(requirement),
                    used() + " without declaring " + std::string(requirement) + " (accepted, as Fast Downward does)"});
  }

 private:
  std::set<std::string, std::less<>> declared_;  // with the ones they imply (:adl -> its parts)
  std::set<std::string, std::less<>> reported_;
  std::vector<PddlWarning>& out_;
};

/// Warns (once) when `names` carry types but the file does not declare :typing.
void check_typing_used(RequirementUse& requirements, const std::vector<TypedName>& names);

}  // namespace octamp::pddl::detail
