// The tool table is the one place tools are listed: a tool added to a table reaches the
// editor, the action vocabulary and the editor's overlay through that row alone.
#include "edit/tool_table.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "edit/action_vocabulary.hpp"
#include "edit/edit_context.hpp"
#include "edit/editor.hpp"

namespace bs {
namespace {

// A throwaway tool: a tap drops a one-sample ink dot of its current size; "stamp.size"
// sets that size; it draws a guide while selected and counts its steps.
class StampTool final : public Tool {
public:
  void select(EditContext&) override { ++selected; }
  void deselect(EditContext&) override { ++deselected; }
  void pointer(EditContext& ctx, const PointerEvent& e) override {
    if (e.phase != PointerPhase::down) return;
    Stroke dot;
    dot.width = size;
    dot.samples.push_back({e.pos, 1.0f, e.time});
    ctx.change([&](Document& d) { d.ink.push_back(dot); });
  }
  bool action(EditContext&, std::string_view name, const ActionValue& v) override {
    if (name != "stamp.size") return false;
    size = float(v.number);  // parsed by the vocabulary
    return true;
  }
  void step(EditContext&, double, double) override { ++steps; }
  void overlay(const EditContext&, ToolOverlay& out) const override {
    out.guides.push_back({7, 1, {}, glm::mat4(1.0f)});
  }
  float size = 0.01f;
  int selected = 0, deselected = 0, steps = 0;
};

constexpr ActionInfo kStampActions[] = {
    {"stamp.size", ActionArity::required, ActionValueKind::number, {}, 0.0, true, "Sets the stamp's size."},
};

ToolTable with_stamp() {
  ToolTable t = builtin_tools();
  t.add({"stamp", "generic", "Stamp: a tap drops a dot.", kStampActions,
         [] { return std::unique_ptr<Tool>(new StampTool); }});
  return t;
}

PointerEvent tap(PointerPhase phase, glm::vec2 pos) {
  PointerEvent e;
  e.source = PointerSource::pen;
  e.phase = phase;
  e.pos = pos;
  return e;
}

TEST(ToolTable, AThrowawayToolAddedToTheTableWorksEverywhere) {
  const ToolTable table = with_stamp();
  Editor ed(true, table);
  // The vocabulary has its selection action and its own action.
  ASSERT_NE(ed.actions().find("tool.stamp"), nullptr);
  ASSERT_NE(ed.actions().find("stamp.size"), nullptr);
  EXPECT_EQ(builtin_actions().find("tool.stamp"), nullptr);  // the builtin vocabulary is untouched
  // Selecting it routes canvas input to it.
  ASSERT_TRUE(ed.apply(ActionEvent{"tool.stamp", "", 0}));
  EXPECT_EQ(ed.tool_name(), "stamp");
  const StampTool* stamp = ed.find_tool<StampTool>();
  ASSERT_NE(stamp, nullptr);
  EXPECT_EQ(stamp->selected, 1);
  // Its action is validated by the vocabulary before it gets there.
  EXPECT_FALSE(ed.apply(ActionEvent{"stamp.size", "-1", 0}));
  EXPECT_FALSE(ed.apply(ActionEvent{"stamp.size", "big", 0}));
  ASSERT_TRUE(ed.apply(ActionEvent{"stamp.size", "0.05", 0}));
  EXPECT_FLOAT_EQ(stamp->size, 0.05f);
  ed.apply(tap(PointerPhase::down, {0.4f, 0.6f}));
  ed.apply(tap(PointerPhase::up, {0.4f, 0.6f}));
  ASSERT_EQ(ed.document().ink.size(), 1u);
  EXPECT_FLOAT_EQ(ed.document().ink[0].width, 0.05f);
  // Its change is one undo step, like any other.
  ed.apply(ActionEvent{"edit.undo", "", 0});
  EXPECT_TRUE(ed.document().ink.empty());
  // It draws what it says while selected, and is stepped.
  ASSERT_EQ(ed.overlay().guides.size(), 1u);
  EXPECT_EQ(ed.overlay().guides[0].id, 7u);
  ed.step(0.0, 1.0 / 60);
  ed.step(1.0 / 60, 1.0 / 60);
  EXPECT_EQ(stamp->steps, 2);
  // Leaving it deselects it and its overlay goes.
  ed.apply(ActionEvent{"tool.ink", "", 0});
  EXPECT_EQ(stamp->deselected, 1);
  EXPECT_TRUE(ed.overlay().guides.empty());
}

TEST(ToolTable, EveryRowIsInTheVocabularyAndEveryToolActionHasAnOwner) {
  const ToolTable& t = builtin_tools();
  std::set<std::string> names;
  for (const ToolInfo& row : t.rows()) {
    EXPECT_TRUE(names.insert(std::string(row.name)).second) << row.name;
    const ActionInfo* a = builtin_actions().find("tool." + std::string(row.name));
    ASSERT_NE(a, nullptr) << row.name;
    EXPECT_EQ(a->available, row.available()) << row.name;
    EXPECT_FALSE(row.description.empty()) << row.name;
    EXPECT_FALSE(row.icon.empty()) << row.name;
    for (const ActionInfo& own : row.actions) EXPECT_EQ(t.owner_of(own.name), t.find(row.name)) << own.name;
  }
  EXPECT_THROW(ToolTable({t.rows()[0], t.rows()[0]}), std::invalid_argument);
}

TEST(ToolTable, UnavailableToolsSelectButIgnoreInput) {
  Editor ed;
  for (const ToolInfo& row : ed.tools().rows()) {
    if (row.available()) continue;
    ASSERT_TRUE(ed.apply(ActionEvent{"tool." + std::string(row.name), "", 0})) << row.name;
    EXPECT_EQ(ed.tool_name(), row.name);
    ed.apply(tap(PointerPhase::down, {0.5f, 0.5f}));
    ed.apply(tap(PointerPhase::move, {0.6f, 0.5f}));
    ed.apply(tap(PointerPhase::up, {0.6f, 0.5f}));
    EXPECT_TRUE(ed.document().ink.empty()) << row.name;
    EXPECT_TRUE(ed.document().shapes.empty()) << row.name;
  }
}

}  // namespace
}  // namespace bs
