#pragma once
// The one subprocess helper of the tests: run the built gwsweep (or any shell command line) to
// completion with its exit status, stdout and stderr captured; or spawn it in the background
// (fork/exec, extra environment, output to a log file) and wait for a file or for its exit, as the
// kill-and-resume tests do.

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "tests/support/file_bytes.hpp"

namespace gwsweep::testing_support {

/// `text` single-quoted for the shell.
inline std::string shell_quoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct ProcessResult {
  int status = -1;  ///< the exit status, -1 if the process did not exit normally
  std::string out;
  std::string err;
};

/// Runs the shell command line `command` (already quoted) through std::system, capturing stdout
/// and stderr through files stdout.txt and stderr.txt in `scratch_dir`, which are removed
/// afterwards.
inline ProcessResult run_command(const std::string& command,
                                 const std::filesystem::path& scratch_dir) {
  const std::filesystem::path out = scratch_dir / "stdout.txt";
  const std::filesystem::path err = scratch_dir / "stderr.txt";
  const std::string line =
      command + " >" + shell_quoted(out.string()) + " 2>" + shell_quoted(err.string());
  const int raw = std::system(line.c_str());
  ProcessResult result;
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  result.out = file_bytes(out);
  result.err = file_bytes(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return result;
}

/// Runs `gwsweep ARGS` (ARGS already shell-quoted) to completion; see run_command.
inline ProcessResult run_gwsweep(const std::string& args,
                                 const std::filesystem::path& scratch_dir) {
  return run_command(shell_quoted(GWSWEEP_BINARY) + " " + args, scratch_dir);
}

/// Starts `gwsweep ARGS` (no shell) in the background with stdout and stderr sent to the file
/// `log` and `env` (NAME, VALUE) added to its environment; returns the child's pid.
inline pid_t spawn_gwsweep(const std::vector<std::string>& args, const std::string& log,
                           const std::vector<std::pair<std::string, std::string>>& env = {}) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    for (const auto& [name, value] : env) ::setenv(name.c_str(), value.c_str(), 1);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(GWSWEEP_BINARY));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(GWSWEEP_BINARY, argv.data());
    ::_exit(127);
  }
  return pid;
}

/// Waits until `path` exists (true), or the child exits or `timeout` passes (false).
inline bool wait_for_file(const std::string& path, pid_t child,
                          std::chrono::seconds timeout = std::chrono::seconds(60)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (std::filesystem::exists(path)) return true;
    int status = 0;
    if (::waitpid(child, &status, WNOHANG) == child) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

/// Waits for the child to end and returns its raw waitpid status (WIFEXITED etc. apply).
inline int wait_exit(pid_t child) {
  int status = 0;
  ::waitpid(child, &status, 0);
  return status;
}

}  // namespace gwsweep::testing_support
