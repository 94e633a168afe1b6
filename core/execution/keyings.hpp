#pragma once
// The keyings octamp has built in, by name: the paper's two (ac, sa) and the ones its Sec. V
// points to (wider windows, neighbours by operator, objects by label or by shape). Each maps a
// plan step to the key a schema is stored and looked up under; the loop, the teacher and the
// player are the same for every keying.

#include <string>
#include <vector>

#include "core/execution/custom_keying.hpp"
#include "core/schema/symbolic_action.hpp"

namespace octamp::execution {

/// A built-in keying's name and what its key is made of (for the help text and the report).
struct KeyingInfo {
  std::string name;
  std::string looks_at;
};

/// Every built-in keying, the paper's two first. `ac-window-K` stands for K = 2 … 9.
[[nodiscard]] const std::vector<KeyingInfo>& builtin_keyings();

/// What a keying name resolves to: the database's key kind, and the key function for every
/// keying but ac and sa (which ContextKeyer keys itself).
struct KeyingChoice {
  schema::KeyKind kind = schema::KeyKind::Context;
  CustomKeying keying;
};

/// @throws std::invalid_argument naming the built-in keyings when `name` is none of them.
[[nodiscard]] KeyingChoice keying_by_name(const std::string& name);
/// True when `name` is a built-in keying (ac-window-K for K = 2 … 9 included).
[[nodiscard]] bool is_builtin_keying(const std::string& name);
/// The built-in names for a command line's choice list (ac-window-2 … ac-window-9 spelled out).
[[nodiscard]] std::vector<std::string> builtin_keying_names();
/// "ac, sa, ac-operators, …" for messages.
[[nodiscard]] std::string builtin_keying_list();

}  // namespace octamp::execution
