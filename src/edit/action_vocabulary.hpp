#pragma once
// The application's action vocabulary: input's base actions (camera, editing, scene files,
// timeline, modes, kiosk) and, from a tool table, "tool.<name>" for every row plus each
// tool's own actions. The trace reader, the UI spec reader and the editor validate with
// it; docs/actions.md lists it (a test keeps them in step).
#include "edit/tool_table.hpp"
#include "input/actions.hpp"

namespace bs {

ActionRegistry make_action_registry(const ToolTable& tools);
// make_action_registry(builtin_tools()), made once.
const ActionRegistry& builtin_actions();

}  // namespace bs
