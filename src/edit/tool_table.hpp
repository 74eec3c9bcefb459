#pragma once
// The tool table: every tool, once. The editor makes its tools from it, the action
// vocabulary (edit/action_vocabulary.hpp) registers "tool.<name>" and each tool's own
// actions from it, the toolbox (ui/) lays out its tool buttons from it, Session reads
// which tools are available from it, and the docs test checks docs/actions.md against the
// vocabulary made from it. Adding a tool is one file pair in edit/tools/ and one row in
// builtin_tools() (tool_table.cpp).
//
// A row without `make` is a tool of a capability that has not landed: it is listed (the
// toolbox shows it greyed, a trace may select it) but selecting it does nothing.
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "edit/tool.hpp"
#include "input/actions.hpp"

namespace bs {

struct ToolInfo {
  std::string_view name;         // "brush": selected by the action "tool.brush"
  std::string_view icon;         // an icon of ui/icons.json
  std::string_view description;  // of the tool.<name> action (docs/actions.md)
  std::span<const ActionInfo> actions;  // the tool's own actions, handled by Tool::action
  std::unique_ptr<Tool> (*make)() = nullptr;

  bool available() const { return make != nullptr; }
};

class ToolTable {
public:
  ToolTable() = default;
  // Throws std::invalid_argument on a duplicate or empty name (a programming error).
  explicit ToolTable(std::vector<ToolInfo> rows);
  void add(const ToolInfo& row);

  std::span<const ToolInfo> rows() const { return m_rows; }
  // The row's index, or -1.
  int find(std::string_view name) const;
  // The row whose own actions include `action` (not "tool.<name>"), or -1.
  int owner_of(std::string_view action) const;

private:
  std::vector<ToolInfo> m_rows;
};

// The tools of the application, in toolbox order.
const ToolTable& builtin_tools();

}  // namespace bs
