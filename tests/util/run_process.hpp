#pragma once
// Runs a command line through the shell for end-to-end tests of the app binary and
// returns its exit status and everything it printed (stdout and stderr together).
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace bs::test {

struct ProcessResult {
  int exit_status = -1;  // -1 if it did not exit normally (crashed, killed)
  std::string output;
};

inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline ProcessResult run_process(const std::string& command) {
  ProcessResult r;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) r.output.append(buf, n);
  const int status = ::pclose(pipe);
  if (WIFEXITED(status)) r.exit_status = WEXITSTATUS(status);
  return r;
}

}  // namespace bs::test
