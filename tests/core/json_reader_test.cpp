// The JSON reader (core/json_reader.hpp): places of values, the typed getters' checks and
// messages, and the whole-document parse (repeats, depth, overflow, streaming).
#include "core/json_reader.hpp"

#include <gtest/gtest.h>

namespace bs {
namespace {

using nlohmann::json;

// The refusal `read` throws on the tree of `text`, as "place: reason" (no file).
template <class F>
std::string refusal(const char* text, F&& read) {
  const json tree = json::parse(text);
  try {
    read(JsonCursor(tree));
  } catch (const JsonError& e) {
    return e.place + ": " + e.reason;
  }
  return "(accepted)";
}

TEST(JsonError, MessageIsFilePlaceReason) {
  EXPECT_EQ((JsonError{"a.json", "shapes[2].id", "missing"}).message(), "a.json: shapes[2].id: missing");
  EXPECT_EQ((JsonError{"a.json", "", "malformed JSON"}).message(), "a.json: malformed JSON");
}

TEST(JsonReader, JoinsPlaces) {
  EXPECT_EQ(join_json_place("", "x"), "x");
  EXPECT_EQ(join_json_place("events[3]", "x"), "events[3].x");
  EXPECT_EQ(join_json_place("shapes[0].parts", "[2]"), "shapes[0].parts[2]");
  EXPECT_EQ(join_json_place("color", ""), "color");
}

TEST(JsonCursor, PlacesFollowTheTree) {
  const json tree = json::parse(R"({"shapes":[{"parts":[{},{},{"region":{"stamps":[1,2,3,4,5,{"radius":-1}]}}]}]})");
  const JsonCursor root(tree);
  const JsonCursor stamp =
      root.at("shapes").at(std::size_t(0)).at("parts").at(std::size_t(2)).at("region").at("stamps").at(std::size_t(5));
  EXPECT_EQ(stamp.place(), "shapes[0].parts[2].region.stamps[5]");
  try {
    const JsonCursor radius = stamp.at("radius");
    if (radius.number() < 0) radius.fail("-1 is not positive");
    FAIL() << "not refused";
  } catch (const JsonError& e) {
    EXPECT_EQ(e.place, "shapes[0].parts[2].region.stamps[5].radius");
    EXPECT_EQ(e.reason, "-1 is not positive");
  }
  // A cursor given a base place (one element of a streamed array) goes on from it.
  const json event = json::parse(R"({"x":2})");
  EXPECT_EQ(JsonCursor(event, "events[3]").at("x").place(), "events[3].x");
}

TEST(JsonCursor, MembersAndUnknownFields) {
  auto missing = [](const JsonCursor& c) { c.at("y"); };
  EXPECT_EQ(refusal(R"({"x":1})", missing), "y: missing");
  EXPECT_EQ(refusal(R"([1])", missing), ": expected an object, got an array of 1");
  EXPECT_EQ(refusal(R"({"x":1,"z":2})", [](const JsonCursor& c) { c.allow_only({"x", "y"}, "unknown field"); }),
            "z: unknown field");
  EXPECT_EQ(refusal(R"({"x":1})", [](const JsonCursor& c) { c.allow_only({"x", "y"}, "unknown field"); }),
            "(accepted)");
  const json tree = json::parse(R"({"a":{"b":null}})");
  const JsonCursor root(tree);
  EXPECT_TRUE(root.has("a"));
  EXPECT_FALSE(root.find("b").has_value());
  ASSERT_TRUE(root.at("a").find("b").has_value());
  EXPECT_TRUE(root.at("a").find("b")->is_null());
  std::vector<std::string> places;
  root.for_each_member([&](const std::string& key, const JsonCursor& v) { places.push_back(key + "=" + v.place()); });
  EXPECT_EQ(places, (std::vector<std::string>{"a=a"}));
}

TEST(JsonCursor, Numbers) {
  auto number = [](const JsonCursor& c) { c.at("v").number(); };
  EXPECT_EQ(refusal(R"({"v":"NaN"})", number), "v: expected a number, got string \"NaN\"");
  EXPECT_EQ(refusal(R"({"v":null})", number), "v: expected a number, got null");
  EXPECT_EQ(refusal(R"({"v":1e300})", number), "(accepted)");
  auto unit = [](const JsonCursor& c) { c.at("v").number_in(0.0, 1.0); };
  EXPECT_EQ(refusal(R"({"v":1.7})", unit), "v: 1.7 is outside [0,1]");
  EXPECT_EQ(refusal(R"({"v":-0.01})", unit), "v: -0.01 is outside [0,1]");
  EXPECT_EQ(refusal(R"({"v":1})", unit), "(accepted)");
  auto to_float = [](const JsonCursor& c) { c.at("v").to_float(); };
  EXPECT_EQ(refusal(R"({"v":1e300})", to_float), "v: 1e+300 is beyond the range of a float");
  auto k = [](const JsonCursor& c) { c.at("v").float_in(1.0f, 64.0f); };
  EXPECT_EQ(refusal(R"({"v":0.5})", k), "v: 0.5 is outside [1,64]");
  auto width = [](const JsonCursor& c) { c.at("v").non_negative_float(); };
  EXPECT_EQ(refusal(R"({"v":-0.5})", width), "v: -0.5 is negative");
  // A tree built in code can hold what a parser never gives.
  const json nan = {{"v", std::nan("")}};
  EXPECT_THROW(JsonCursor(nan).at("v").number(), JsonError);
}

TEST(JsonCursor, Integers) {
  auto id = [](const JsonCursor& c) { c.at("v").integer(0, 2147483647); };
  EXPECT_EQ(refusal(R"({"v":-1})", id), "v: -1 is outside [0,2147483647]");
  EXPECT_EQ(refusal(R"({"v":4294967296})", id), "v: 4294967296 is outside [0,2147483647]");
  EXPECT_EQ(refusal(R"({"v":2.0})", id), "v: expected an integer, got number 2");
  EXPECT_EQ(refusal(R"({"v":7})", id), "(accepted)");
  auto positive = [](const JsonCursor& c) { c.at("v").integer(1, 16384); };
  EXPECT_EQ(refusal(R"({"v":0})", positive), "v: 0 is outside [1,16384]");
  auto seed = [](const JsonCursor& c) { c.at("v").unsigned_integer(); };
  EXPECT_EQ(refusal(R"({"v":18446744073709551615})", seed), "(accepted)");
  EXPECT_EQ(refusal(R"({"v":-3})", seed), "v: -3 is negative");
  EXPECT_EQ(refusal(R"({"v":1.5})", seed), "v: expected a non-negative integer, got number 1.5");
  auto u32 = [](const JsonCursor& c) { c.at("v").unsigned_integer(0xffffffffu); };
  EXPECT_EQ(refusal(R"({"v":4294967296})", u32), "v: 4294967296 is above 4294967295");
}

TEST(JsonCursor, StringsBooleansAndNames) {
  auto str = [](const JsonCursor& c) { c.at("v").string(); };
  EXPECT_EQ(refusal(R"({"v":7})", str), "v: expected a string, got number 7");
  auto flag = [](const JsonCursor& c) { c.at("v").boolean(); };
  EXPECT_EQ(refusal(R"({"v":1})", flag), "v: expected true or false, got number 1");
  auto phase = [](const JsonCursor& c) { c.at("v").one_of({"down", "move", "up"}); };
  EXPECT_EQ(refusal(R"({"v":"press"})", phase), "v: \"press\" is not one of down|move|up");
  const json tree = json::parse(R"({"v":"up"})");
  EXPECT_EQ(JsonCursor(tree).at("v").one_of({"down", "move", "up"}), 2u);
  // A hostile string is cut to an excerpt.
  const std::string long_text = "{\"v\":\"" + std::string(5000, 'a') + "\"}";
  const std::string m = refusal(long_text.c_str(), phase);
  EXPECT_LT(m.size(), 120u) << m;
  EXPECT_NE(m.find("...\" is not one of"), std::string::npos) << m;
}

TEST(JsonCursor, ArraysAndVectors) {
  auto pair = [](const JsonCursor& c) { c.at("v").array(2, 2, "[width,height] in pixels"); };
  EXPECT_EQ(refusal(R"({"v":[1]})", pair), "v: expected [width,height] in pixels, got an array of 1");
  EXPECT_EQ(refusal(R"({"v":{}})", pair), "v: expected [width,height] in pixels, got an object");
  auto capped = [](const JsonCursor& c) { c.at("v").array(1, 3); };
  EXPECT_EQ(refusal(R"({"v":[]})", capped), "v: expected an array of 1 to 3 elements, got an array of 0");
  EXPECT_EQ(refusal(R"({"v":[1,2,3,4]})", capped), "v: expected an array of 1 to 3 elements, got an array of 4");
  auto non_empty = [](const JsonCursor& c) { c.at("v").array(1); };
  EXPECT_EQ(refusal(R"({"v":[]})", non_empty), "v: expected a non-empty array, got an array of 0");
  auto any = [](const JsonCursor& c) { c.at("v").array(); };
  EXPECT_EQ(refusal(R"({"v":3})", any), "v: expected an array, got number 3");
  auto vec3 = [](const JsonCursor& c) { c.at("v").vec3(); };
  EXPECT_EQ(refusal(R"({"v":[1,2]})", vec3), "v: expected an array of 3 numbers, got an array of 2");
  EXPECT_EQ(refusal(R"({"v":[1,"y",3]})", vec3), "v[1]: expected a number, got string \"y\"");
  const json tree = json::parse(R"({"v":[0.5,-2,1e-3,4]})");
  EXPECT_EQ(JsonCursor(tree).at("v").vec4(), glm::vec4(0.5f, -2.0f, 1e-3f, 4.0f));
  EXPECT_EQ(refusal(R"({"v":[1]})", [](const JsonCursor& c) { c.at("v").at(std::size_t(3)); }), "v[3]: missing");
}

TEST(JsonReader, GuardedReadFillsTheFile) {
  const json tree = json::parse(R"({"a":[{"b":"x"}]})");
  auto r = read_json_guarded<int>("f.json", [&] { return int(JsonCursor(tree).at("a").at(std::size_t(0)).at("b").number()); });
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message(), "f.json: a[0].b: expected a number, got string \"x\"");
  auto ok = read_json_guarded<int>("f.json", [] { return 3; });
  ASSERT_TRUE(ok);
  EXPECT_EQ(*ok, 3);
}

std::string parse_refusal(std::string_view text) {
  auto r = parse_json_object(text, "d.json");
  return r ? std::string("(accepted)") : r.error().message();
}

TEST(JsonReader, ParseRefusesWhatATreeCannotShow) {
  EXPECT_EQ(parse_refusal(R"({"a":1,"b":{"c":1,"c":2}})"), "d.json: b.c: appears twice");
  EXPECT_EQ(parse_refusal(R"({"a":[{"x":1},{"y":1,"y":1}]})"), "d.json: a[1].y: appears twice");
  EXPECT_EQ(parse_refusal(R"({"a":1,"a":1})"), "d.json: a: appears twice");
  EXPECT_EQ(parse_refusal(R"({"a":[1,2,{"b":[0,1e999]}]})"), "d.json: a[2].b[1]: the number 1e999 is too large for a double");
  EXPECT_EQ(parse_refusal("[1,2,3]"), "d.json: expected a JSON object, got an array of 3");
  EXPECT_EQ(parse_refusal("{\"a\":\n[}"),
            "d.json: malformed JSON at line 2, column 2 (byte 8): syntax error while parsing value - unexpected '}'; "
            "expected '[', '{', or a literal");
  std::string deep = "{\"a\":" + std::string(100, '[') + std::string(100, ']') + "}";
  const std::string m = parse_refusal(deep);
  EXPECT_NE(m.find("nested deeper than 64 levels"), std::string::npos) << m;
  EXPECT_EQ(parse_refusal(R"({"a":[{"b":1}],"c":{"d":[true]}})"), "(accepted)");
}

TEST(JsonReader, StreamsOneArrayElementByElement) {
  std::vector<std::string> seen;
  JsonStream stream{"items", 100, "items", [&](const JsonCursor& e) {
                      seen.push_back(e.place() + "=" + e.value().dump());
                      if (e.value().is_object() && e.value().contains("bad")) e.at("bad").fail("refused");
                    }};
  auto r = parse_json_object(R"({"head":1,"items":[3,{"a":[1,2]},[4],{"bad":0},{"after":1}],"tail":{"items":[9]}})",
                             "s.json", &stream);
  ASSERT_TRUE(r) << r.error().message();
  // Every element went through the callback with its place; after the first refusal the
  // rest are only counted.
  EXPECT_EQ(seen, (std::vector<std::string>{"items[0]=3", "items[1]={\"a\":[1,2]}", "items[2]=[4]",
                                            "items[3]={\"bad\":0}"}));
  EXPECT_EQ(r->streamed, 5u);
  ASSERT_TRUE(r->element_error);
  EXPECT_EQ(r->element_error->message(), "s.json: items[3].bad: refused");
  // No tree of the streamed elements is kept; the rest of the document is (a nested
  // member of the same name is not the streamed one).
  EXPECT_EQ(r->root.at("items"), json::array());
  EXPECT_EQ(r->root.at("head"), 1);
  EXPECT_EQ(r->root.at("tail").at("items"), json::array({9}));
}

TEST(JsonReader, StreamedElementProblemsWaitForTheDocument) {
  int calls = 0;
  JsonStream stream{"items", 3, "items", [&](const JsonCursor&) { ++calls; }};
  // A repeat inside an element refuses that element, not the document.
  auto r = parse_json_object(R"({"items":[{"a":1},{"a":1,"a":2},{"a":3}]})", "s.json", &stream);
  ASSERT_TRUE(r) << r.error().message();
  ASSERT_TRUE(r->element_error);
  EXPECT_EQ(r->element_error->message(), "s.json: items[1].a: appears twice");
  EXPECT_EQ(calls, 1);
  // Past the cap, reading stops at once.
  auto big = parse_json_object(R"({"items":[1,2,3,4,{]})", "s.json", &stream);
  ASSERT_FALSE(big);
  EXPECT_EQ(big.error().message(), "s.json: items: more than 3 items");
  // Malformed text and a repeat outside the elements come before any element problem.
  EXPECT_FALSE(parse_json_object(R"({"items":[{"a":1,"a":1}],)", "s.json", &stream));
  auto dup = parse_json_object(R"({"items":[{"a":1,"a":1}],"x":1,"x":2})", "s.json", &stream);
  ASSERT_FALSE(dup);
  EXPECT_EQ(dup.error().message(), "s.json: x: appears twice");
}

}  // namespace
}  // namespace bs
