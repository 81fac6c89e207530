#include "twin/report/process_pool.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <optional>

namespace ddp::twin {

namespace {

// What a child sends: one status byte ('+' done, '-' threw) and then the text; after '-', the
// exit status in three digits and the message.
void WriteAll(int fd, const std::string& text) {
  size_t off = 0;
  while (off < text.size()) {
    const ssize_t n = ::write(fd, text.data() + off, text.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) ::_exit(3);
    off += static_cast<size_t>(n);
  }
}

std::string Failure(const planner::ExitReport& r) {
  char digits[8];
  std::snprintf(digits, sizeof digits, "%03d", std::clamp(r.status, 0, 255));
  return std::string("-") + digits + r.message;
}

[[noreturn]] void Child(int fd, size_t i, const std::function<std::string(size_t)>& work,
                        const JobFailureReport& report_failure) {
  std::string out;
  int status = 0;
  try {
    out = "+" + work(i);
  } catch (...) {
    planner::ExitReport r{planner::kExitInternalError, "unknown error"};
    try {
      if (report_failure) {
        r = report_failure();
      } else {
        throw;
      }
    } catch (const std::exception& e) {
      r = {planner::kExitFailure, e.what()};
    } catch (...) {
    }
    out = Failure(r);
    status = 1;
  }
  WriteAll(fd, out);
  ::close(fd);
  std::fflush(nullptr);
  ::_exit(status);  // no atexit handlers, no destructors of the parent's objects
}

struct Running {
  size_t job = 0;
  pid_t pid = -1;
  int fd = -1;
  std::string buffer;
};

// Kills and reaps every running child: the pool ends with an exception.
void StopAll(std::vector<Running>& running) noexcept {
  for (const Running& r : running) ::kill(r.pid, SIGKILL);
  for (const Running& r : running) {
    ::close(r.fd);
    while (::waitpid(r.pid, nullptr, 0) < 0 && errno == EINTR) {
    }
  }
  running.clear();
}

// The job's failure as the child sent it: "-" and three digits of status, then the message.
ChildJobError Decode(const Running& r, int wait_status) {
  if (r.buffer.size() >= 4 && r.buffer[0] == '-') {
    return ChildJobError(r.buffer.substr(4), std::stoi(r.buffer.substr(1, 3)));
  }
  return ChildJobError("job " + std::to_string(r.job) + ": the child process died (status " +
                           std::to_string(wait_status) + ")",
                       planner::kExitFailure);
}

}  // namespace

std::vector<std::string> RunJobs(size_t n, int jobs, const std::function<std::string(size_t)>& work,
                                 const std::function<void(size_t)>& done,
                                 const JobFailureReport& report_failure,
                                 const std::function<void()>& check) {
  std::vector<std::string> results(n);
  if (jobs <= 1) {
    for (size_t i = 0; i < n; ++i) {
      if (check) check();
      results[i] = work(i);
      if (done) done(i);
    }
    return results;
  }
  std::vector<Running> running;
  size_t next = 0;
  std::optional<ChildJobError> failure;
  size_t failed_job = n;  // the lowest failing job: the one a serial run stops at
  try {
    while (next < n || !running.empty()) {
      if (check) check();
      while (!failure && next < n && static_cast<int>(running.size()) < jobs) {
        int fds[2];
        if (::pipe(fds) != 0)
          throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
        std::cout.flush();
        std::cerr.flush();
        std::fflush(nullptr);
        const pid_t pid = ::fork();
        if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
        if (pid == 0) {
          ::close(fds[0]);
          for (const Running& r : running) ::close(r.fd);
          Child(fds[1], next, work, report_failure);
        }
        ::close(fds[1]);
        running.push_back({next++, pid, fds[0], {}});
      }
      if (running.empty()) break;
      std::vector<pollfd> polls;
      for (const Running& r : running) polls.push_back({r.fd, POLLIN, 0});
      // a signal that comes just before poll does not interrupt it: wake up to check anyway
      if (::poll(polls.data(), polls.size(), check ? 100 : -1) < 0) {
        if (errno == EINTR) continue;
        throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
      }
      for (size_t k = running.size(); k-- > 0;) {
        if (!(polls[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
        Running& r = running[k];
        char buf[65536];
        const ssize_t got = ::read(r.fd, buf, sizeof buf);
        if (got < 0 && errno == EINTR) continue;
        if (got > 0) {
          r.buffer.append(buf, static_cast<size_t>(got));
          continue;
        }
        // end of the child's output: reap it and take its result
        ::close(r.fd);
        int status = 0;
        while (::waitpid(r.pid, &status, 0) < 0 && errno == EINTR) {
        }
        const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && !r.buffer.empty() &&
                        r.buffer[0] == '+';
        if (ok) {
          results[r.job] = r.buffer.substr(1);
          if (done) done(r.job);
        } else if (r.job < failed_job) {
          // jobs start in order, so every job before it has started: the lowest failure is the
          // serial run's, whatever order they end in
          failure = Decode(r, status);
          failed_job = r.job;
        }
        running.erase(running.begin() + static_cast<std::ptrdiff_t>(k));
      }
    }
  } catch (...) {
    StopAll(running);
    throw;
  }
  if (failure) throw *failure;
  return results;
}

}  // namespace ddp::twin
