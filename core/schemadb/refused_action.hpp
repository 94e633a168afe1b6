#pragma once
// An action the teacher was asked to demonstrate and could not: task-level feedback of a
// geometric infeasibility that the object-centred symbols cannot express (e.g. pouring into the
// cup on the left past a vessel standing on the middle part, beyond this arm's reach). The
// planner avoids the action in exactly that state from then on; the SchemaDatabase keeps it
// with the schemata, so a later process plans as the one that learned it.

#include <string>
#include <vector>

#include "core/schema/symbolic_action.hpp"

namespace octamp::schemadb {

/// One refused action: the state it was asked in, the action, and what physically went wrong.
struct RefusedAction {
  std::vector<std::string> state;  ///< the true facts before the action, sorted ("(on tablem whitec)")
  schema::SymbolicAction action;   ///< grounded, as planned
  std::string cause;               ///< the failure's physical cause, as the execution log gave it
  std::string created_at;          ///< ISO-8601 UTC when stored (set by the database)
};

}  // namespace octamp::schemadb
