#include "core/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace bs {

namespace {

// Closes the descriptor and removes the temporary file unless the rename took it over.
class TempFile {
public:
  TempFile(std::string path, int fd) : m_path(std::move(path)), m_fd(fd) {}
  ~TempFile() {
    if (m_fd >= 0) ::close(m_fd);
    if (!m_renamed) ::unlink(m_path.c_str());
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  const std::string& path() const { return m_path; }
  int fd() const { return m_fd; }
  // close() reports errors of delayed writes (NFS, quota); its result matters.
  int close() {
    const int r = ::close(m_fd);
    m_fd = -1;
    return r;
  }
  void renamed() { m_renamed = true; }

private:
  std::string m_path;
  int m_fd;
  bool m_renamed = false;
};

}  // namespace

std::expected<void, std::string> write_file_atomic(const std::filesystem::path& path, std::string_view bytes) {
  const std::string target = path.string();
  // Arguments that do not allocate, so errno is read before anything can change it.
  auto fail = [&](int err, const char* what, const std::string& subject, const char* after = "") {
    return std::unexpected("cannot write " + target + ": " + what + subject + after + ": " + std::strerror(err));
  };
  const std::string name = path.filename().string();
  if (name.empty() || name == "." || name == "..")
    return std::unexpected("cannot write " + target + ": not a file name");
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  const std::string dir_text = dir.string();

  mode_t mode = 0644;
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode)) mode = st.st_mode & 07777;

  std::string tmp_name = (dir / ("." + name + ".tmp.XXXXXX")).string();
  const int fd = ::mkostemp(tmp_name.data(), O_CLOEXEC);
  if (fd < 0) return fail(errno, "cannot create a temporary file in ", dir_text);
  TempFile tmp(std::move(tmp_name), fd);

  // mkstemp makes the file 0600.
  if (::fchmod(tmp.fd(), mode) != 0) return fail(errno, "cannot set the mode of ", tmp.path());
  const char* data = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(tmp.fd(), data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return fail(errno, "cannot write the temporary file ", tmp.path());
    }
    data += n;
    left -= std::size_t(n);
  }
  if (::fsync(tmp.fd()) != 0) return fail(errno, "cannot fsync ", tmp.path());
  if (tmp.close() != 0) return fail(errno, "cannot close ", tmp.path());
  if (::rename(tmp.path().c_str(), path.c_str()) != 0) return fail(errno, "cannot rename ", tmp.path(), " over it");
  tmp.renamed();

  // The new file is in place; this makes its name durable too.
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd < 0) return fail(errno, "written, but cannot open its directory ", dir_text, " to fsync it");
  const int synced = ::fsync(dfd);
  const int err = errno;
  ::close(dfd);
  // EINVAL: a file system that cannot sync directories (it has nothing to make durable).
  if (synced != 0 && err != EINVAL) return fail(err, "written, but cannot fsync its directory ", dir_text);
  return {};
}

}  // namespace bs
