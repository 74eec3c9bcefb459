#include "edit/action_vocabulary.hpp"

#include <string>

namespace bs {

ActionRegistry make_action_registry(const ToolTable& tools) {
  ActionRegistry registry;
  for (const ToolInfo& t : tools.rows()) {
    ActionInfo select;
    select.description = t.description;
    select.available = t.available();
    registry.add_named("tool." + std::string(t.name), select);
  }
  for (const ActionInfo& a : base_actions()) registry.add(a);
  for (const ToolInfo& t : tools.rows())
    for (const ActionInfo& a : t.actions) {
      ActionInfo own = a;
      own.available = a.available && t.available();
      registry.add(own);
    }
  return registry;
}

const ActionRegistry& builtin_actions() {
  static const ActionRegistry registry = make_action_registry(builtin_tools());
  return registry;
}

}  // namespace bs
