// Trace files (io/trace_file.hpp): reading with the file's name in every message, capped
// reads, atomic saves, and the recorder saving a live session as it grows.
#include "io/trace_file.hpp"

#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "edit/action_vocabulary.hpp"

namespace bs {
namespace {

namespace fs = std::filesystem;

const fs::path kTraces = fs::path(BIOSKETCH_TEST_DATA) / "traces";

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class TraceFiles : public ::testing::Test {
protected:
  void SetUp() override {
    m_dir = fs::temp_directory_path() / ("bs_trace_file_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
  }
  void TearDown() override { fs::remove_all(m_dir); }
  std::size_t entries() const {
    return std::size_t(std::distance(fs::directory_iterator(m_dir), fs::directory_iterator()));
  }
  fs::path m_dir;
};

ActionEvent action(const char* name, double t) { return ActionEvent{name, "", t}; }

TEST(TraceFile, LoadsAFixture) {
  auto t = load_trace(kTraces / "good_line.json", builtin_actions());
  ASSERT_TRUE(t) << t.error().message();
  EXPECT_EQ(t->events.size(), 61u);
}

// Reading a file adds nothing to the parser's message but the file's name as its label.
TEST(TraceFile, EveryBadFixtureIsRefusedUnderItsName) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(kTraces)) {
    const std::string name = e.path().filename().string();
    if (!name.starts_with("bad_")) continue;
    auto from_file = load_trace(e.path(), builtin_actions());
    auto from_text = parse_trace(read_text(e.path()), name, builtin_actions());
    ASSERT_FALSE(from_file) << name;
    ASSERT_FALSE(from_text) << name;
    EXPECT_EQ(from_file.error().message(), from_text.error().message());
    EXPECT_EQ(from_file.error().file, name);
    ++n;
  }
  EXPECT_GE(n, 10u);
  auto deep = load_trace(kTraces / "bad_x_range.json", builtin_actions());
  ASSERT_FALSE(deep);
  EXPECT_EQ(deep.error().message(), "bad_x_range.json: events[3].x: 1.7 is outside [0,1]");
}

TEST_F(TraceFiles, RefusesAHugeFileBeforeReadingIt) {
  const fs::path big = m_dir / "big.json";
  { std::ofstream(big) << "{"; }
  fs::resize_file(big, kMaxTraceBytes + 4096);  // sparse: cheap to make
  auto t = load_trace(big, builtin_actions());
  ASSERT_FALSE(t);
  EXPECT_EQ(t.error().message(), "big.json: the file is 67112960 bytes, more than the 64 MiB limit");
}

TEST_F(TraceFiles, RefusesUnreadableFiles) {
  auto missing = load_trace("/nonexistent/dir/none.json", builtin_actions());
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().message(), "none.json: cannot read /nonexistent/dir/none.json: No such file or directory");
  auto is_dir = load_trace(m_dir, builtin_actions());
  ASSERT_FALSE(is_dir);
  EXPECT_NE(is_dir.error().message().find("it is a directory"), std::string::npos);
}

TEST_F(TraceFiles, SaveWritesTheWholeTraceAtomically) {
  auto t = load_trace(kTraces / "good_all_fields.json", builtin_actions());
  ASSERT_TRUE(t);
  const fs::path out = m_dir / "session.json";
  { std::ofstream(out) << "old"; }
  ASSERT_TRUE(save_trace(out, *t, builtin_actions()));
  EXPECT_EQ(read_text(out), serialize_trace(*t, builtin_actions()));
  auto back = load_trace(out, builtin_actions());
  ASSERT_TRUE(back) << back.error().message();
  EXPECT_EQ(serialize_trace(*back, builtin_actions()), serialize_trace(*t, builtin_actions()));
  EXPECT_EQ(entries(), 1u);
}

TEST_F(TraceFiles, SaveFailuresNameThePathAndLeaveNothing) {
  const fs::path missing = m_dir / "no" / "such" / "x.json";
  auto r = save_trace(missing, Trace{}, builtin_actions());
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find(missing.string()), std::string::npos) << r.error();
  EXPECT_NE(r.error().find("No such file or directory"), std::string::npos) << r.error();
  { std::ofstream(m_dir / "plain") << "x"; }
  r = save_trace(m_dir / "plain" / "x.json", Trace{}, builtin_actions());
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("Not a directory"), std::string::npos) << r.error();
  EXPECT_FALSE(save_trace(m_dir, Trace{}, builtin_actions()));
  EXPECT_EQ(entries(), 1u);  // "plain"
}

TEST_F(TraceFiles, AFailedSaveLeavesThePreviousFile) {
  const fs::path out = m_dir / "session.json";
  { std::ofstream(out) << "previous complete trace"; }
  Trace big;
  for (int i = 0; i < 2000; ++i) big.events.push_back(action("edit.undo", double(i)));
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  auto* old_handler = ::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  auto r = save_trace(out, big, builtin_actions());
  ::setrlimit(RLIMIT_FSIZE, &old);
  ::signal(SIGXFSZ, old_handler);
  ASSERT_FALSE(r);
  EXPECT_EQ(read_text(out), "previous complete trace");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(TraceFiles, RecorderSavesPeriodicallyAndOnDestruction) {
  const fs::path file = m_dir / "p.json";
  {
    TraceFileRecorder rec(file, {1280, 800}, 0, builtin_actions(), TraceFileSettings{1.0});
    EXPECT_FALSE(rec.dirty());
    rec.record(action("tool.ink", 0.0));
    EXPECT_TRUE(rec.dirty());
    ASSERT_TRUE(rec.maybe_flush(0.5));
    EXPECT_FALSE(fs::exists(file));  // not due yet
    ASSERT_TRUE(rec.maybe_flush(1.0));
    ASSERT_TRUE(fs::exists(file));
    EXPECT_FALSE(rec.dirty());
    EXPECT_EQ(load_trace(file, builtin_actions())->events.size(), 1u);
    rec.record(action("edit.undo", 1.2));
    ASSERT_TRUE(rec.maybe_flush(1.5));  // within the interval of the last save
    EXPECT_EQ(load_trace(file, builtin_actions())->events.size(), 1u);
  }
  auto back = load_trace(file, builtin_actions());  // the destructor saved the rest
  ASSERT_TRUE(back) << back.error().message();
  EXPECT_EQ(back->events.size(), 2u);
  EXPECT_EQ(entries(), 1u);
}

TEST_F(TraceFiles, RecorderWithNothingRecordedWritesNothingUntilAsked) {
  const fs::path file = m_dir / "quiet.json";
  { TraceFileRecorder rec(file, {800, 600}, 7, builtin_actions()); }
  EXPECT_FALSE(fs::exists(file));
  TraceFileRecorder rec(file, {800, 600}, 7, builtin_actions());
  ASSERT_TRUE(rec.flush());
  auto back = load_trace(file, builtin_actions());
  ASSERT_TRUE(back) << back.error().message();
  EXPECT_EQ(back->seed, 7u);
  EXPECT_TRUE(back->events.empty());
}

TEST_F(TraceFiles, AFailedRecorderSaveStaysDirtyAndNamesTheFile) {
  const fs::path file = m_dir / "gone" / "r.json";
  TraceFileRecorder rec(file, {800, 600}, 1, builtin_actions(), TraceFileSettings{0.0});
  rec.record(action("tool.ink", 0.0));
  auto r = rec.flush();
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find(file.string()), std::string::npos) << r.error();
  EXPECT_TRUE(rec.dirty());
  fs::create_directory(m_dir / "gone");
  ASSERT_TRUE(rec.flush());
  EXPECT_FALSE(rec.dirty());
  EXPECT_EQ(load_trace(file, builtin_actions())->events.size(), 1u);
}

}  // namespace
}  // namespace bs
