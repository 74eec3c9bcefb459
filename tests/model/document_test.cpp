// Revisions are stamped from what changed, never by hand, and the collections are listed
// once (model/document.hpp).
#include "model/document.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace bs {
namespace {

Shape shape(std::uint32_t id) {
  Shape s;
  s.id = id;
  s.parts.push_back({});
  s.parts.back().region.add_stamp({{0.0f, 0.0f}, 1.0f, false});
  return s;
}

TEST(Document, OnlyWhatChangedGetsANewRevision) {
  std::uint64_t counter = 0;
  Document before;
  Document d = before;
  d.shapes = {shape(1), shape(2)};
  d.fills.push_back({1, 1, {2}, 1, 0});
  ASSERT_TRUE(stamp_revisions(d, before, counter));
  const auto r1 = d.shapes[0].revision, r2 = d.shapes[1].revision, rf = d.fills[0].revision;
  EXPECT_NE(r1, r2);
  EXPECT_GT(d.revision, std::max({r1, r2, rf}));

  before = d;
  d.shapes[1].parts[0].region.add_stamp({{1.0f, 0.0f}, 1.0f, false});
  ASSERT_TRUE(stamp_revisions(d, before, counter));
  EXPECT_EQ(d.shapes[0].revision, r1);  // untouched
  EXPECT_GT(d.shapes[1].revision, r2);  // its input changed
  EXPECT_EQ(d.fills[0].revision, rf);

  // A change that changes nothing stamps nothing.
  before = d;
  EXPECT_FALSE(stamp_revisions(d, before, counter));
  EXPECT_EQ(d.revision, before.revision);

  // Ink has no ids: the document revision alone tells.
  before = d;
  d.ink.push_back({});
  ASSERT_TRUE(stamp_revisions(d, before, counter));
  EXPECT_GT(d.revision, before.revision);
  EXPECT_EQ(d.shapes[1].revision, before.shapes[1].revision);
}

TEST(Document, AHandSetRevisionCannotHideAChangeNorFakeOne) {
  std::uint64_t counter = 100;
  Document before;
  before.shapes = {shape(1)};
  before.shapes[0].revision = 5;
  Document d = before;
  d.shapes[0].color.r = 0.5f;
  d.shapes[0].revision = 5;  // a change with a stale revision is still seen
  ASSERT_TRUE(stamp_revisions(d, before, counter));
  EXPECT_EQ(d.shapes[0].revision, 101u);
  before = d;
  d.shapes[0].revision = 999;  // a revision bumped without a change is put back
  EXPECT_FALSE(stamp_revisions(d, before, counter));
  EXPECT_EQ(d.shapes[0].revision, 101u);
}

TEST(Document, RemovedAndReorderedElementsChangeTheDocument) {
  std::uint64_t counter = 0;
  Document before;
  before.shapes = {shape(1), shape(2)};
  stamp_revisions(before, Document{}, counter);
  Document d = before;
  std::swap(d.shapes[0], d.shapes[1]);
  EXPECT_TRUE(stamp_revisions(d, before, counter));
  d = before;
  d.shapes.pop_back();
  EXPECT_TRUE(stamp_revisions(d, before, counter));
}

TEST(Document, CollectionsAreVisitedOnceEachInFileOrder) {
  Document d;
  d.ink.push_back({});
  d.shapes = {shape(3)};
  std::vector<std::string> names;
  for_each_collection(d, [&](std::string_view name, const auto&) { names.emplace_back(name); });
  EXPECT_EQ(names, (std::vector<std::string>{"ink", "shapes", "fibres", "fills", "trajectories", "motions", "events"}));
  EXPECT_FALSE(d.empty());
  d.clear();
  EXPECT_TRUE(d.empty());
  EXPECT_EQ(d.next_shape_id, 1u);  // ids are not the collections': they keep counting
}

TEST(Document, IdCountersAreListedWithTheirCollections) {
  Document d;
  d.next_fill_id = 4;
  d.next_event_id = 9;
  std::vector<std::pair<std::string, std::uint32_t>> counters;
  for_each_id_counter(d, [&](std::string_view name, std::uint32_t next) { counters.emplace_back(name, next); });
  EXPECT_EQ(counters, (std::vector<std::pair<std::string, std::uint32_t>>{{"next_shape_id", 1},
                                                                        {"next_fibre_id", 1},
                                                                        {"next_fill_id", 4},
                                                                        {"next_trajectory_id", 1},
                                                                        {"next_motion_id", 1},
                                                                        {"next_event_id", 9}}));
  // Each counter is its collection's: incrementing one through the visitor reaches the member.
  for_each_id_counter(d, [](std::string_view, std::uint32_t& next) { ++next; });
  EXPECT_EQ(d.next_shape_id, 2u);
  EXPECT_EQ(d.next_motion_id, 2u);
  EXPECT_EQ(d.next_event_id, 10u);
  // A counter that moved is a change even when no element did.
  std::uint64_t counter = 0;
  const Document before = d;
  EXPECT_FALSE(stamp_revisions(d, before, counter));
  d.next_trajectory_id = 7;
  EXPECT_TRUE(stamp_revisions(d, before, counter));
}

TEST(Document, EqualityComparesEveryMember) {
  Document a;
  a.shapes = {shape(1)};
  Document b = a;
  EXPECT_EQ(a, b);
  b.events.push_back({});
  EXPECT_NE(a, b);
  b = a;
  b.next_motion_id = 3;
  EXPECT_NE(a, b);
  b = a;
  b.revision = 1;
  EXPECT_NE(a, b);
}

TEST(Document, RestampGivesEveryElementAFreshRevision) {
  Document d;
  d.shapes = {shape(1), shape(2)};
  d.shapes[0].revision = d.shapes[1].revision = 7;
  std::uint64_t counter = 40;
  restamp_all(d, counter);
  EXPECT_EQ(d.shapes[0].revision, 41u);
  EXPECT_EQ(d.shapes[1].revision, 42u);
  EXPECT_EQ(d.revision, 43u);
  EXPECT_EQ(max_revision(d), 43u);
}

}  // namespace
}  // namespace bs
