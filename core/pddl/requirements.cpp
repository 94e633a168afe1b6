#include "core/pddl/requirements.hpp"

#include <algorithm>
#include <map>

namespace octamp::pddl::detail {

namespace {

const std::set<std::string> kSupportedRequirements = {
    ":strips",        ":typing",          ":negative-preconditions", ":equality", ":disjunctive-preconditions",
    ":existential-preconditions", ":universal-preconditions", ":quantified-preconditions", ":conditional-effects",
    ":adl",           ":action-costs",    ":derived-predicates",    ":negation"};

/// Requirements that name a group of others (PDDL 1.2 / 2.1); :adl also allows negations,
/// which every ADL domain of the IPC uses.
const std::map<std::string, std::vector<std::string>> kImpliedRequirements = {
    {":adl",
     {":strips", ":typing", ":negative-preconditions", ":disjunctive-preconditions", ":equality",
      ":existential-preconditions", ":universal-preconditions", ":quantified-preconditions", ":conditional-effects"}},
    {":quantified-preconditions", {":existential-preconditions", ":universal-preconditions"}},
    // PDDL 1.2's name for negative conditions, which Fast Downward's translator also accepts
    // (IPC 1998 and 2000 domains declare it)
    {":negation", {":negative-preconditions"}},
};

/// Why a known but unsupported requirement is refused.
std::string unsupported_requirement_reason(const std::string& r) {
  if (r == ":numeric-fluents" || r == ":fluents" || r == ":object-fluents")
    return "numeric fluents other than action costs are not supported (octamp reads :action-costs: "
           "the total-cost fluent increased by numbers or static functions)";
  if (r == ":durative-actions" || r == ":duration-inequalities" || r == ":continuous-effects" ||
      r == ":timed-initial-literals")
    return "temporal planning is not supported";
  if (r == ":preferences" || r == ":constraints") return "preferences and state-trajectory constraints are not supported";
  return "unknown requirement";
}

}  // namespace

std::vector<std::string> parse_requirements(Cursor& c) {
  std::vector<std::string> out;
  auto add = [&](const std::string& r) {
    if (std::find(out.begin(), out.end(), r) == out.end()) out.push_back(r);
  };
  while (!c.at_rparen()) {
    const Token& t = c.expect_symbol("a requirement such as :strips");
    if (!kSupportedRequirements.count(t.text)) {
      throw PddlError(c.at(t), "unsupported requirement '" + t.text + "': " + unsupported_requirement_reason(t.text) +
                                   " (supported: :strips :typing :negative-preconditions :equality "
                                   ":disjunctive-preconditions :existential-preconditions :universal-preconditions "
                                   ":quantified-preconditions :conditional-effects :adl :action-costs "
                                   ":derived-predicates)");
    }
    add(t.text);
    const auto it = kImpliedRequirements.find(t.text);
    if (it != kImpliedRequirements.end())
      for (const auto& r : it->second) add(r);
  }
  return out;
}

void check_typing_used(RequirementUse& requirements, const std::vector<TypedName>& names) {
  if (requirements.declares(":typing")) return;
  for (const auto& n : names)
    if (n.type != "object")
      requirements.need(":typing", n.where, [&] { return "a type ('" + n.name + " - " + n.type + "')"; });
}

}  // namespace octamp::pddl::detail
