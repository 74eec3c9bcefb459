#include "edit/action_vocabulary.hpp"

#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace bs {
namespace {

// The names the UI, the kiosk scripts and the traces rely on (the foundation task's list,
// verbatim, then those of later capabilities: distributions).
const std::set<std::string> kRequired = {
    "tool.ink", "tool.brush", "tool.eraser", "tool.texture", "tool.fill", "tool.arrow", "tool.flow",
    "tool.gradient", "tool.cut", "tool.cells", "tool.navigate", "shape.category",
    "shape.commit", "shape.import", "shape.select", "edit.undo", "edit.redo", "edit.clear", "timeline.play",
    "timeline.pause", "timeline.toggle", "timeline.seek", "timeline.add_event", "mode.create",
    "mode.play", "camera.reset", "camera.preset", "camera.orbit", "camera.zoom", "camera.pan",
    "scene.export_gltf", "scene.save", "scene.load", "kiosk.scenario", "kiosk.attract",
    "texture.color", "texture.synthesize", "texture.k", "fill.run",
    // the story engine
    "timeline.remove_event", "timeline.move_event", "timeline.goto_event", "arrow.delete"};

const ActionInfo* find_action(std::string_view name) { return builtin_actions().find(name); }

TEST(Actions, RegistryHoldsExactlyTheRequiredNames) {
  std::set<std::string> names;
  for (const ActionInfo& a : builtin_actions().all()) {
    EXPECT_TRUE(names.insert(std::string(a.name)).second) << "duplicate " << a.name;
    EXPECT_FALSE(a.description.empty()) << a.name;
  }
  EXPECT_EQ(names, kRequired);
}

TEST(Actions, FindAction) {
  const ActionInfo* seek = find_action("timeline.seek");
  ASSERT_NE(seek, nullptr);
  EXPECT_EQ(seek->name, "timeline.seek");
  EXPECT_EQ(seek->arity, ActionArity::required);
  EXPECT_EQ(seek->kind, ActionValueKind::number);
  EXPECT_EQ(find_action("tool.hammer"), nullptr);
  EXPECT_EQ(find_action(""), nullptr);
  EXPECT_EQ(find_action("tool.brush "), nullptr);
  EXPECT_EQ(find_action("scene.export_gltf")->arity, ActionArity::optional);
  EXPECT_EQ(find_action("edit.undo")->arity, ActionArity::none);
}

TEST(Actions, ValueValidationAndCanonicalForm) {
  auto check = [](std::string_view name, std::string_view value) {
    return validate_action_value(*find_action(name), value);
  };
  EXPECT_EQ(check("timeline.seek", "1.50").value(), "1.5");
  EXPECT_EQ(check("timeline.seek", "0").value(), "0");
  EXPECT_FALSE(check("timeline.seek", "-1").has_value());
  EXPECT_FALSE(check("timeline.seek", "").has_value());
  EXPECT_FALSE(check("timeline.seek", "nan").has_value());
  EXPECT_FALSE(check("timeline.seek", "inf").has_value());
  EXPECT_FALSE(check("timeline.seek", "1.5s").has_value());
  EXPECT_FALSE(check("camera.zoom", "0").has_value());  // a factor must be > 0
  EXPECT_EQ(check("camera.zoom", "2").value(), "2");
  EXPECT_EQ(check("camera.orbit", "0.10 -2e-1").value(), "0.1 -0.2");
  EXPECT_FALSE(check("camera.orbit", "0.1").has_value());
  EXPECT_FALSE(check("camera.pan", "0.1 x").has_value());
  EXPECT_FALSE(check("camera.pan", "0.1 0.2 0.3").has_value());
  EXPECT_EQ(check("camera.preset", "top").value(), "top");
  const auto bad = check("camera.preset", "sideways");
  ASSERT_FALSE(bad.has_value());
  EXPECT_EQ(bad.error(), "\"sideways\" is not one of front|top|side");
  EXPECT_EQ(check("shape.category", "bacterium").value(), "bacterium");
  EXPECT_FALSE(check("shape.category", "virus").has_value());
  EXPECT_EQ(check("scene.export_gltf", "").value(), "");
  EXPECT_EQ(check("scene.export_gltf", "out/scene.gltf").value(), "out/scene.gltf");
  EXPECT_FALSE(check("scene.export_gltf", "a\nb").has_value());
  EXPECT_FALSE(check("scene.export_gltf", "\xff\xfe").has_value());
  EXPECT_FALSE(check("kiosk.scenario", "").has_value());
  EXPECT_FALSE(check("edit.undo", "1").has_value());
  EXPECT_EQ(check("edit.undo", "").value(), "");
  EXPECT_FALSE(check("kiosk.scenario", std::string(kMaxActionValue + 1, 'a')).has_value());
}

TEST(Actions, ValuesAreParsedOnceIntoTypedValues) {
  auto parse = [](std::string_view name, std::string_view value) {
    return parse_action_value(*find_action(name), value);
  };
  EXPECT_DOUBLE_EQ(parse("timeline.seek", "1.50")->number, 1.5);
  EXPECT_EQ(parse("camera.orbit", "0.10 -2e-1")->pair, glm::dvec2(0.1, -0.2));
  EXPECT_EQ(parse("camera.orbit", "0.10 -2e-1")->text, "0.1 -0.2");
  const auto named = parse("texture.color", "collagen");
  ASSERT_TRUE(named);
  EXPECT_FALSE(named->color_is_rgb);
  EXPECT_EQ(named->text, "collagen");
  const auto rgb = parse("texture.color", "0.5 0.25 1");
  ASSERT_TRUE(rgb);
  EXPECT_TRUE(rgb->color_is_rgb);
  EXPECT_EQ(rgb->color, glm::vec3(0.5f, 0.25f, 1.0f));
  EXPECT_FALSE(parse("texture.color", "purple"));
  EXPECT_FALSE(parse("texture.color", "0.5 0.5"));
  EXPECT_FALSE(parse("texture.color", "0.5 0.5 2"));
  EXPECT_FALSE(parse("texture.color", "0.5 0.5 0.5 0.5"));
  EXPECT_FALSE(parse("texture.color", "nan 0 0"));
}

TEST(Actions, CapabilitiesThatHaveNotLandedAreMarkedUnavailable) {
  // They validate (a trace or a layout may name them) but do nothing.
  for (const char* name : {"tool.flow", "tool.gradient", "tool.cut", "tool.cells", "shape.select",
                           "kiosk.scenario", "kiosk.attract"})
    EXPECT_FALSE(find_action(name)->available) << name;
  for (const char* name : {"tool.ink", "tool.brush", "tool.eraser", "tool.texture", "tool.fill", "tool.navigate",
                           "tool.arrow", "timeline.add_event", "texture.synthesize", "fill.run", "mode.play",
                           "camera.orbit", "arrow.delete"})
    EXPECT_TRUE(find_action(name)->available) << name;
}

// docs/actions.md must document every registered action and nothing else: every
// `name.with_dot` in backticks that looks like an action is compared with the registry.
TEST(Actions, DocumentationListsEveryAction) {
  std::ifstream in(BIOSKETCH_DOCS "/actions.md");
  ASSERT_TRUE(in) << "cannot open docs/actions.md";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  // A word in backticks is action-like when it starts with the prefix of some action
  // ("tool.", "timeline.", ...), so a misspelt or stale action name is caught too.
  std::set<std::string> prefixes;
  for (const ActionInfo& a : builtin_actions().all()) prefixes.insert(std::string(a.name.substr(0, a.name.find('.'))));
  std::set<std::string> documented;
  for (std::size_t at = doc.find('`'); at != std::string::npos;) {
    const std::size_t end = doc.find('`', at + 1);
    if (end == std::string::npos) break;
    const std::string word = doc.substr(at + 1, end - at - 1);
    const std::size_t dot = word.find('.');
    const std::string prefix = word.substr(0, dot);
    const bool action_like = dot != std::string::npos && prefixes.count(prefix) && word.find(' ') == std::string::npos;
    if (action_like) documented.insert(word);
    at = doc.find('`', end + 1);
  }
  for (const ActionInfo& a : builtin_actions().all())
    EXPECT_TRUE(documented.count(std::string(a.name))) << a.name << " is not in docs/actions.md";
  for (const std::string& d : documented)
    EXPECT_NE(find_action(d), nullptr) << "docs/actions.md names unknown action " << d;
}

}  // namespace
}  // namespace bs
