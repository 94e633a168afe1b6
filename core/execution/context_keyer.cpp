#include "core/execution/context_keyer.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <utility>

namespace octamp::execution {

ContextKeyer::ContextKeyer(const scenario::ScenarioSpec& spec, schema::KeyKind kind, CustomKeying custom,
                           std::optional<std::map<std::string, std::string>> shape_classes)
    : kind_(kind), custom_(std::move(custom)), keying_(spec.keying), table_parts_(spec.table_parts) {
  if (shape_classes) classes_ = schema::abstraction_from_map(std::move(*shape_classes));
  std::map<std::string, std::string> classes;
  for (const auto& o : spec.objects)
    if (std::find(keying_.abstract_types.begin(), keying_.abstract_types.end(), o.type) != keying_.abstract_types.end())
      classes[o.name] = o.type;
  abstraction_ = schema::abstraction_from_map(std::move(classes));
}

StepKey ContextKeyer::key_at(std::span<const schema::SymbolicAction> plan, std::size_t t,
                             std::span<const std::string> facts) const {
  StepKey k;
  k.observed = schema::context_at(plan, t);
  if (custom_) {
    const KeyRequest request{plan, t, &abstraction_, classes_ ? &*classes_ : nullptr, facts, table_parts_};
    k.lookup = custom_.key(request);
    if (custom_.refined) k.refined = custom_.refined(request);
    return k;
  }
  const schema::ActionContextKey abstracted = schema::abstract(k.observed, abstraction_);
  k.lookup = kind_ == schema::KeyKind::Context ? abstracted : schema::ActionContextKey::single_action(abstracted.now);
  return k;
}

std::string ContextKeyer::target_object(const schema::SymbolicAction& action) const {
  const int i = keying_.target_argument(action.name);
  if (i < 0 || i >= static_cast<int>(action.args.size()))
    throw std::invalid_argument("action '" + action.str() + "' has no argument " + std::to_string(i + 1) +
                                " to take as its target object");
  return action.args[static_cast<std::size_t>(i)];
}

schema::KeyKind key_kind_from_string(const std::string& text) {
  if (text == "ac") return schema::KeyKind::Context;
  if (text == "sa") return schema::KeyKind::SingleAction;
  throw std::invalid_argument("unknown keying mode '" + text + "' (expected ac or sa)");
}

const char* to_string(schema::KeyKind kind) { return kind == schema::KeyKind::Context ? "ac" : "sa"; }

}  // namespace octamp::execution
