#pragma once
// A child process for tools and tests: fork + exec, SIGTERM/SIGKILL, wait with
// resource usage. Linux only; throws HubError on fork/exec failure.

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "coop/hub/hub_error.hpp"

namespace coop::hub {

class ChildProcess {
 public:
  /// Starts argv[0] with arguments; stdout/stderr go to log_path (appended) when set.
  explicit ChildProcess(const std::vector<std::string>& argv, const std::string& log_path = "") {
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    // Everything that may allocate happens before fork: the child of a
    // multi-threaded parent may only call async-signal-safe functions.
    const int log_fd = log_path.empty() ? -1
                                        : ::open(log_path.c_str(),
                                                 O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    pid_ = ::fork();
    if (pid_ < 0) {
      if (log_fd >= 0) ::close(log_fd);
      throw HubError("fork failed");
    }
    if (pid_ == 0) {
      if (log_fd >= 0) {
        ::dup2(log_fd, 1);
        ::dup2(log_fd, 2);
      }
      ::execv(args[0], args.data());
      ::_exit(127);
    }
    if (log_fd >= 0) ::close(log_fd);
  }
  ~ChildProcess() {
    if (running()) {
      kill(SIGKILL);
      (void)wait();
    }
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  bool running() const { return pid_ > 0 && !reaped_; }
  void kill(int sig) const {
    if (running()) ::kill(pid_, sig);
  }
  /// Waits for exit; returns the exit code (128 + signal when killed).
  int wait() {
    if (reaped_) return code_;
    int status = 0;
    rusage ru{};
    if (::wait4(pid_, &status, 0, &ru) == pid_) {
      usage_ = ru;
      code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    reaped_ = true;
    return code_;
  }
  /// Waits up to timeout for exit; kills it (SIGKILL) afterwards. Returns the exit code.
  int waitFor(std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      int status = 0;
      rusage ru{};
      const pid_t r = ::wait4(pid_, &status, WNOHANG, &ru);
      if (r == pid_) {
        usage_ = ru;
        code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        reaped_ = true;
        return code_;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    kill(SIGKILL);
    return wait();
  }
  /// CPU time (user + system) of the exited child [s].
  double cpuSeconds() const {
    return static_cast<double>(usage_.ru_utime.tv_sec + usage_.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(usage_.ru_utime.tv_usec + usage_.ru_stime.tv_usec);
  }

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  int code_ = -1;
  rusage usage_{};
};

}  // namespace coop::hub
