#pragma once
// Grounded symbolic actions (`pick-top whiteb blueb`) and action-context keys (a_pre, a_now,
// a_post). Independent of the planner's types: a plan is any sequence of (name, args).

#include <compare>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace octamp::schema {

/// An operator name with grounded arguments, all lower-case. An empty name stands for "no
/// action" (before the first or after the last step of a plan).
struct SymbolicAction {
  std::string name;
  std::vector<std::string> args;

  [[nodiscard]] bool empty() const { return name.empty(); }
  /// "pick-top whiteb blueb"; "" for the empty action.
  [[nodiscard]] std::string str() const;
  /// Reads "pick-top whiteB blueB" or "(pick-top whiteb blueb)", lower-casing; "", "()" and
  /// "-" are the empty action. @throws std::invalid_argument on unbalanced parentheses or bad characters.
  [[nodiscard]] static SymbolicAction parse(std::string_view text);

  friend auto operator<=>(const SymbolicAction&, const SymbolicAction&) = default;
  friend bool operator==(const SymbolicAction&, const SymbolicAction&) = default;
};

/// Maps an object name to the name used in keys (e.g. whiteb → box); must be deterministic.
using ObjectAbstraction = std::function<std::string(const std::string&)>;

/// Keeps every name.
[[nodiscard]] ObjectAbstraction identity_abstraction();
/// Renames the objects in `classes`, keeps the others.
[[nodiscard]] ObjectAbstraction abstraction_from_map(std::map<std::string, std::string> classes);
[[nodiscard]] SymbolicAction abstract(const SymbolicAction& action, const ObjectAbstraction& abstraction);

/// How a schema is keyed: by the whole context (the method) or by a_now alone (the SA baseline).
enum class KeyKind { Context, SingleAction };

/// The lookup key of an action context. For KeyKind::SingleAction pre and post are empty.
/// A wider window than the paper's (K actions on each side) keeps the actions beyond the
/// neighbours in `earlier` and `later`, nearest first; the paper's key has them empty.
struct ActionContextKey {
  SymbolicAction pre;
  SymbolicAction now;
  SymbolicAction post;
  KeyKind kind = KeyKind::Context;
  std::vector<SymbolicAction> earlier;  ///< a_{t-2}, a_{t-3}, …
  std::vector<SymbolicAction> later;    ///< a_{t+2}, a_{t+3}, …

  [[nodiscard]] static ActionContextKey single_action(SymbolicAction now);
  /// "place-top cup table | pick-side bottle table | pour water bottle cup"; "-" for an empty
  /// action; the SA form is "* | pick-side bottle table | *". A window's sides list their
  /// actions in plan order, joined by " ; ".
  [[nodiscard]] std::string str() const;
  /// The actions before a_t in plan order ("a_{t-2} ; a_{t-1}"), "" when there are none: what
  /// the database stores as the key's pre (for the paper's key, pre.str()).
  [[nodiscard]] std::string before_text() const;
  /// The actions after a_t in plan order ("a_{t+1} ; a_{t+2}"), "" when there are none.
  [[nodiscard]] std::string after_text() const;
  /// A key from its three stored texts. @throws std::invalid_argument on an unreadable action.
  [[nodiscard]] static ActionContextKey from_texts(std::string_view before, std::string_view now,
                                                   std::string_view after, KeyKind kind);

  friend auto operator<=>(const ActionContextKey&, const ActionContextKey&) = default;
  friend bool operator==(const ActionContextKey&, const ActionContextKey&) = default;
};

/// The context of step t of a plan: (a_{t-1}, a_t, a_{t+1}), empty actions beyond the ends.
/// @throws std::out_of_range if t >= plan.size().
[[nodiscard]] ActionContextKey context_at(std::span<const SymbolicAction> plan, std::size_t t);
/// The window of `k` actions on each side of step t (k = 1: context_at), cut at the plan's
/// ends; k < 0 takes the whole plan. @throws std::out_of_range if t >= plan.size().
[[nodiscard]] ActionContextKey context_window(std::span<const SymbolicAction> plan, std::size_t t, int k);
[[nodiscard]] ActionContextKey abstract(const ActionContextKey& key, const ObjectAbstraction& abstraction);

/// The paper's 4-tuple (a_pre, a_now, a_post, m): grounded actions and the schema label m.
struct ActionContext {
  ActionContextKey actions;  ///< as observed in the plan (not abstracted)
  std::string schema;        ///< m, the label of the schema that grounds it
};

/// A readable, unique schema label derived from a key, usable as a knowledge-base name:
/// "place-top_cup_table__pick-side_bottle_table__pour_water_bottle_cup" (SA keys start "sa__").
[[nodiscard]] std::string schema_label(const ActionContextKey& key);

}  // namespace octamp::schema
