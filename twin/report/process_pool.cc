#include "twin/report/process_pool.h"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <optional>

namespace ddp::twin {

namespace {

// What a child sends: one status byte ('+' done, '-' threw) and then the text.
void WriteAll(int fd, const std::string& text) {
  size_t off = 0;
  while (off < text.size()) {
    const ssize_t n = ::write(fd, text.data() + off, text.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) ::_exit(3);
    off += static_cast<size_t>(n);
  }
}

[[noreturn]] void Child(int fd, size_t i, const std::function<std::string(size_t)>& work) {
  std::string out;
  int status = 0;
  try {
    out = "+" + work(i);
  } catch (const std::exception& e) {
    out = std::string("-") + e.what();
    status = 1;
  } catch (...) {
    out = "-unknown error";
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

}  // namespace

std::vector<std::string> RunJobs(size_t n, int jobs, const std::function<std::string(size_t)>& work,
                                 const std::function<void(size_t)>& done) {
  std::vector<std::string> results(n);
  if (jobs <= 1) {
    for (size_t i = 0; i < n; ++i) {
      results[i] = work(i);
      if (done) done(i);
    }
    return results;
  }
  std::vector<Running> running;
  size_t next = 0;
  std::optional<std::string> failure;
  while (next < n || !running.empty()) {
    while (!failure && next < n && static_cast<int>(running.size()) < jobs) {
      int fds[2];
      if (::pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
      std::cout.flush();
      std::cerr.flush();
      std::fflush(nullptr);
      const pid_t pid = ::fork();
      if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
      if (pid == 0) {
        ::close(fds[0]);
        for (const Running& r : running) ::close(r.fd);
        Child(fds[1], next, work);
      }
      ::close(fds[1]);
      running.push_back({next++, pid, fds[0], {}});
    }
    if (running.empty()) break;
    std::vector<pollfd> polls;
    for (const Running& r : running) polls.push_back({r.fd, POLLIN, 0});
    if (::poll(polls.data(), polls.size(), -1) < 0) {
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
      } else if (!failure) {
        failure = !r.buffer.empty() && r.buffer[0] == '-'
                      ? r.buffer.substr(1)
                      : "job " + std::to_string(r.job) + ": the child process died (status " +
                            std::to_string(status) + ")";
      }
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(k));
    }
  }
  if (failure) throw ChildJobError(*failure);
  return results;
}

}  // namespace ddp::twin
