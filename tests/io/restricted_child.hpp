// Runs code in a forked child whose writes fail the way a full disk or a read-only folder makes
// them fail, so that tests of partial writes leave the test process untouched. Tests may run as
// root (CI does), for whom permission bits do not stop writes: the read-only case then drops to
// the unprivileged "nobody" user in the child first.
#pragma once

#include <fcntl.h>
#include <grp.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace hrt::testing {

enum class Restriction {
  FullDisk,     // RLIMIT_FSIZE of `fileSizeLimit` bytes with SIGXFSZ ignored: writes fail with EFBIG
  ReadOnlyDir,  // the caller made the folder 0555; as root the child becomes nobody (uid 65534)
  AddressSpace, // RLIMIT_AS of `limit` bytes: allocations past it fail (not under ASan, whose
                // shadow memory needs terabytes of address space)
};

struct ChildOutcome {
  bool started = false;   // false: the restriction could not be set up (message in `output`)
  int exitCode = -1;      // -1: killed by a signal
  std::string output;     // what the child wrote to stdout and stderr
};

// Forks; the child applies `restriction`, then runs `body` (its return value is the exit code,
// its stdout/stderr are captured). Exit code 125 is reserved for "could not restrict".
// `fileSizeLimit` is the limit in bytes of FullDisk and AddressSpace.
inline ChildOutcome runRestricted(Restriction restriction, const std::function<int()>& body,
                                  rlim_t fileSizeLimit = 1000) {
  int fds[2];
  if (::pipe(fds) != 0) return {false, -1, "pipe failed"};
  const pid_t pid = ::fork();
  if (pid < 0) return {false, -1, "fork failed"};
  if (pid == 0) {
    ::dup2(fds[1], STDOUT_FILENO);
    ::dup2(fds[1], STDERR_FILENO);
    ::close(fds[0]);
    ::close(fds[1]);
    // Lowers the soft limit of `resource` (kept across exec), or gives up on the restriction.
    auto lowerLimit = [](auto resource, rlim_t value) {
      struct rlimit limit {};
      ::getrlimit(resource, &limit);
      limit.rlim_cur = value;
      if (::setrlimit(resource, &limit) != 0) {
        ::dprintf(STDERR_FILENO, "setrlimit failed\n");
        ::_exit(125);
      }
    };
    if (restriction == Restriction::AddressSpace) {
      lowerLimit(RLIMIT_AS, fileSizeLimit);
    } else if (restriction == Restriction::FullDisk) {
      std::signal(SIGXFSZ, SIG_IGN);   // kept across exec, like the limit itself
      lowerLimit(RLIMIT_FSIZE, fileSizeLimit);
    } else if (::geteuid() == 0) {
      const gid_t nogroup = 65534;
      if (::setgroups(0, nullptr) != 0 || ::setgid(nogroup) != 0 || ::setuid(65534) != 0) {
        ::dprintf(STDERR_FILENO, "cannot drop root privileges\n");
        ::_exit(125);
      }
    }
    std::fflush(nullptr);
    const int code = body();
    std::fflush(nullptr);
    ::_exit(code);
  }
  ::close(fds[1]);
  ChildOutcome outcome;
  char buffer[4096];
  for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) != 0;) {
    if (n < 0) {
      if (errno == EINTR) continue;
      break;
    }
    outcome.output.append(buffer, static_cast<size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  outcome.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  outcome.started = outcome.exitCode != 125;
  return outcome;
}

// Runs a program (argv[0] is its path) under `restriction`; returns its exit code and output.
inline ChildOutcome runProgramRestricted(Restriction restriction, const std::vector<std::string>& argv,
                                         rlim_t fileSizeLimit = 1000) {
  return runRestricted(
      restriction,
      [&argv] {
        std::vector<char*> args;
        for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
        args.push_back(nullptr);
        ::execv(args[0], args.data());
        ::dprintf(STDERR_FILENO, "cannot run %s\n", args[0]);
        return 126;
      },
      fileSizeLimit);
}

}  // namespace hrt::testing
