#include "edit/tool_table.hpp"

#include <stdexcept>
#include <string>

#include "edit/tools/arrow_tool.hpp"
#include "edit/tools/brush_tool.hpp"
#include "edit/tools/eraser_tool.hpp"
#include "edit/tools/fill_tool.hpp"
#include "edit/tools/ink_tool.hpp"
#include "edit/tools/navigate_tool.hpp"
#include "edit/tools/texture_tool.hpp"

namespace bs {

namespace {

template <class T>
std::unique_ptr<Tool> make() {
  return std::make_unique<T>();
}

}  // namespace

ToolTable::ToolTable(std::vector<ToolInfo> rows) {
  for (const ToolInfo& r : rows) add(r);
}

void ToolTable::add(const ToolInfo& row) {
  if (row.name.empty() || find(row.name) >= 0)
    throw std::invalid_argument("tool table: duplicate or empty tool name '" + std::string(row.name) + "'");
  m_rows.push_back(row);
}

int ToolTable::find(std::string_view name) const {
  for (std::size_t i = 0; i < m_rows.size(); ++i)
    if (m_rows[i].name == name) return int(i);
  return -1;
}

int ToolTable::owner_of(std::string_view action) const {
  for (std::size_t i = 0; i < m_rows.size(); ++i)
    for (const ActionInfo& a : m_rows[i].actions)
      if (a.name == action) return int(i);
  return -1;
}

const ToolTable& builtin_tools() {
  // Toolbox order. Rows without a maker are capabilities still to land (shown greyed).
  static const ToolTable table({
      {"ink", "ink", "Ink pen: plain 2D strokes drawn on the view plane (annotations).", {}, make<InkTool>},
      {"brush", "brush",
       "Region brush: paints a 2D region turned into a 3D shape; pressure scales the brush, the eraser end carves it.",
       {}, make<BrushTool>},
      {"eraser", "eraser",
       "Eraser: removes the ink strokes it crosses, or carves the region being painted (the pen's eraser end does the "
       "same with the other tools).",
       {}, make<EraserTool>},
      {"texture", "texture",
       "Texture exemplar: opens a square exemplar frame facing the view; pen strokes drawn in it become the exemplar of "
       "an endless 3D field of fibres (texture.synthesize grows it).",
       TextureTool::actions(), make<TextureTool>},
      {"fill", "fill",
       "Container filling: a pen tap on a shape selects it as the container (a see-through window opens in its wall "
       "there); pen strokes then paint sub-shapes inside it with the region brush; fill.run fills it.",
       FillTool::actions(), make<FillTool>},
      {"arrow", "arrow",
       "Arrow: a stroke from an element is its trajectory, at the speed it was drawn, from the playhead; a tap on an "
       "element switches its random motion on or off; a tap on an arrow selects it (arrow.delete removes it).",
       ArrowTool::actions(), make<ArrowTool>},
      {"flow", "flow", "Flow: arrows and a line inside a container define a flow field.", {}, nullptr},
      {"gradient", "gradient", "Gradient triangle: a directional force on shapes of one category.", {}, nullptr},
      {"cut", "cut", "Cut: a view-plane stroke hides what lies inside a narrow triangle at its end.", {}, nullptr},
      {"cells", "cells", "Membrane cells: taps on a surface add Voronoi-like cell kernels.", {}, nullptr},
      {"navigate", "navigate",
       "Navigate: pointer drags move the camera instead of drawing (a drag orbits; Shift or both buttons pan).",
       {}, make<NavigateTool>},
  });
  return table;
}

}  // namespace bs
