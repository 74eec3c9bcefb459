// The atomic writer (core/atomic_file.hpp): a whole file or the old one, no temporary file
// left behind, clear errors; and a scan of the sources proving it is the only writer.
#include "core/atomic_file.hpp"

#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

namespace bs {
namespace {

namespace fs = std::filesystem;

class AtomicFile : public ::testing::Test {
protected:
  void SetUp() override {
    m_dir = fs::temp_directory_path() / ("bs_atomic_file_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
  }
  void TearDown() override {
    fs::permissions(m_dir, fs::perms::owner_all, fs::perm_options::add);
    fs::remove_all(m_dir);
  }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(m_dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  fs::path m_dir;
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_text(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

TEST_F(AtomicFile, WritesTheWholeFileAndNothingElse) {
  const fs::path out = m_dir / "doc.json";
  std::string bytes(300000, '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = char(i * 131 % 251);
  ASSERT_TRUE(write_file_atomic(out, bytes));
  EXPECT_EQ(read_text(out), bytes);
  EXPECT_EQ(entries(), (std::vector<std::string>{"doc.json"}));
  // A new file is readable by others (a document, not a secret: mkstemp makes 0600).
  EXPECT_EQ(fs::status(out).permissions() & fs::perms::others_read, fs::perms::others_read);
  // Replacing: the new bytes, still one file; an empty file is a file too.
  ASSERT_TRUE(write_file_atomic(out, "second"));
  EXPECT_EQ(read_text(out), "second");
  ASSERT_TRUE(write_file_atomic(out, ""));
  EXPECT_EQ(read_text(out), "");
  EXPECT_EQ(entries(), (std::vector<std::string>{"doc.json"}));
}

TEST_F(AtomicFile, KeepsTheModeOfTheFileItReplaces) {
  const fs::path out = m_dir / "private.json";
  write_text(out, "old");
  fs::permissions(out, fs::perms::owner_read | fs::perms::owner_write);
  ASSERT_TRUE(write_file_atomic(out, "new"));
  EXPECT_EQ(fs::status(out).permissions(), fs::perms::owner_read | fs::perms::owner_write);
}

TEST_F(AtomicFile, ARelativePathWritesInTheWorkingDirectory) {
  const fs::path before = fs::current_path();
  fs::current_path(m_dir);
  const auto r = write_file_atomic("here.txt", "x");
  fs::current_path(before);
  ASSERT_TRUE(r) << r.error();
  EXPECT_EQ(read_text(m_dir / "here.txt"), "x");
}

// Disk full in the middle of writing: a file-size limit makes write() fail after a few
// kilobytes (this works as root too). The old file stays exactly as it was and no
// temporary file remains.
TEST_F(AtomicFile, AFailedWriteLeavesTheOldFileAndNoTemporary) {
  const fs::path out = m_dir / "session.json";
  write_text(out, "previous complete file");
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  auto* old_handler = ::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const auto r = write_file_atomic(out, std::string(100000, 'x'));
  ::setrlimit(RLIMIT_FSIZE, &old);
  ::signal(SIGXFSZ, old_handler);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().rfind("cannot write " + out.string() + ": cannot write the temporary file ", 0), 0u) << r.error();
  EXPECT_NE(r.error().find("File too large"), std::string::npos) << r.error();
  EXPECT_EQ(read_text(out), "previous complete file");
  EXPECT_EQ(entries(), (std::vector<std::string>{"session.json"}));
}

TEST_F(AtomicFile, AMissingDirectoryFailsWithThePath) {
  const fs::path out = m_dir / "no" / "such" / "x.json";
  const auto r = write_file_atomic(out, "x");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error(), "cannot write " + out.string() + ": cannot create a temporary file in " +
                           (m_dir / "no" / "such").string() + ": No such file or directory");
  EXPECT_TRUE(entries().empty());
}

// Tests run as root, which ignores directory permissions: a path under a regular file
// and a directory of /proc are places where nobody can create a file.
TEST_F(AtomicFile, APathUnderARegularFileFailsCleanly) {
  write_text(m_dir / "plain", "keep");
  const fs::path out = m_dir / "plain" / "x.json";
  const auto r = write_file_atomic(out, "x");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find(out.string()), std::string::npos) << r.error();
  EXPECT_NE(r.error().find("Not a directory"), std::string::npos) << r.error();
  EXPECT_EQ(read_text(m_dir / "plain"), "keep");
  EXPECT_EQ(entries(), (std::vector<std::string>{"plain"}));
}

TEST_F(AtomicFile, AReadOnlyFileSystemFailsCleanly) {
  // /proc refuses new files whoever asks.
  const fs::path out = "/proc/self/bs_atomic_test.json";
  const auto r = write_file_atomic(out, "x");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().rfind("cannot write " + out.string() + ": cannot create a temporary file in /proc/self: ", 0), 0u)
      << r.error();
}

TEST_F(AtomicFile, AReadOnlyDirectoryFailsCleanly) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores directory permissions (see the /proc and regular-file tests)";
  const fs::path out = m_dir / "session.json";
  write_text(out, "keep");
  fs::permissions(m_dir, fs::perms::owner_read | fs::perms::owner_exec);
  const auto r = write_file_atomic(out, "new");
  fs::permissions(m_dir, fs::perms::owner_all);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("Permission denied"), std::string::npos) << r.error();
  EXPECT_EQ(read_text(out), "keep");
}

TEST_F(AtomicFile, ADirectoryAtThePathIsNotReplaced) {
  const fs::path out = m_dir / "scene.json";
  fs::create_directory(out);
  write_text(out / "inside", "keep");
  const auto r = write_file_atomic(out, "x");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("cannot rename"), std::string::npos) << r.error();
  EXPECT_TRUE(fs::is_directory(out));
  EXPECT_EQ(read_text(out / "inside"), "keep");
  EXPECT_EQ(entries(), (std::vector<std::string>{"scene.json"}));
}

TEST_F(AtomicFile, NotAFileName) {
  for (const fs::path& p : {fs::path(""), m_dir / ".", m_dir / "..", fs::path("/")}) {
    const auto r = write_file_atomic(p, "x");
    ASSERT_FALSE(r) << p;
    EXPECT_NE(r.error().find("not a file name"), std::string::npos) << r.error();
  }
  EXPECT_TRUE(entries().empty());
}

TEST_F(AtomicFile, ConcurrentWritersEachLeaveAWholeFile) {
  // Two writers of the same path (two app instances saving): each temporary file is its
  // own, so the result is one writer's whole file.
  const fs::path out = m_dir / "shared.json";
  const std::string a(200000, 'a'), b(150000, 'b');
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    for (int i = 0; i < 20; ++i)
      if (!write_file_atomic(out, a)) ::_exit(1);
    ::_exit(0);
  }
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(write_file_atomic(out, b));
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  const std::string got = read_text(out);
  EXPECT_TRUE(got == a || got == b) << got.size();
  EXPECT_EQ(entries(), (std::vector<std::string>{"shared.json"}));
}

// Every file the program writes goes through write_file_atomic: no other code in src/ or
// ui/ may create, rename or sync files itself.
TEST(AtomicFileWriters, NoOtherCodeWritesFiles) {
  const std::regex forbidden(
      R"((^|[^A-Za-z0-9_])(rename|fsync|fdatasync|mkstemp|mkostemp|creat|pwrite|copy_file|stbi_write_png|stbi_write_bmp|stbi_write_jpg|stbi_write_tga|WriteGltfSceneToFile)\s*\(|ofstream|std::fstream|O_CREAT|O_WRONLY|O_RDWR|O_TRUNC|(^|[^A-Za-z0-9_])::write\s*\(|fopen\s*\([^)]*"[wa+])");
  const fs::path root = BIOSKETCH_SOURCE_ROOT;
  const fs::path allowed = root / "src" / "core" / "atomic_file.cpp";
  std::size_t files = 0;
  bool allowed_has_them = false;
  for (const char* top : {"src", "ui"}) {
    for (const auto& e : fs::recursive_directory_iterator(root / top)) {
      const auto ext = e.path().extension();
      if (!e.is_regular_file() || (ext != ".cpp" && ext != ".hpp")) continue;
      ++files;
      std::ifstream in(e.path());
      std::string line;
      for (int n = 1; std::getline(in, line); ++n) {
        if (!std::regex_search(line, forbidden)) continue;
        if (e.path() == allowed) allowed_has_them = true;
        else ADD_FAILURE() << e.path().string() << ":" << n << " writes a file itself: " << line;
      }
    }
  }
  EXPECT_GT(files, 100u) << "the scan found too few sources to mean anything";
  EXPECT_TRUE(allowed_has_them) << "the scan does not see the atomic writer's own calls";
}

}  // namespace
}  // namespace bs
