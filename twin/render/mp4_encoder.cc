#include "twin/render/mp4_encoder.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <fstream>
#include <sstream>
#include <vector>

#include "twin/render/subprocess.h"

namespace ddp::twin::render {
namespace {

// writes all of buf to fd without letting a closed pipe raise SIGPIPE in the process
bool WriteAll(int fd, const std::uint8_t* buf, size_t n) {
  sigset_t pipe_set, old;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old);
  bool ok = true;
  while (n > 0) {
    const ssize_t w = write(fd, buf, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      if (errno == EPIPE) {
        // drop the SIGPIPE this write left pending before unblocking it
        const timespec zero = {0, 0};
        sigtimedwait(&pipe_set, nullptr, &zero);
      }
      ok = false;
      break;
    }
    buf += w;
    n -= static_cast<size_t>(w);
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  return ok;
}

std::string Num(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

}  // namespace

std::vector<std::string> X264OutputArgs(const Mp4Options& options,
                                        const std::filesystem::path& file) {
  return {"-an",
          "-c:v",
          "libx264",
          "-preset",
          options.preset,
          "-crf",
          std::to_string(options.crf),
          "-pix_fmt",
          "yuv420p",
          "-movflags",
          "+faststart",
          "-f",
          "mp4",
          file.string()};
}

std::filesystem::path CheckFfmpeg() {
  std::filesystem::path ffmpeg = FindOnPath("ffmpeg");
  if (ffmpeg.empty()) {
    throw FfmpegUnavailable("ffmpeg not found on PATH (Debian: apt-get install ffmpeg)");
  }
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw FfmpegUnavailable("ffmpeg check: pipe failed");
  SpawnOptions help;
  help.stdout_fd = fds[1];
  pid_t pid = -1;
  try {
    pid = Spawn({ffmpeg.string(), "-hide_banner", "-h", "encoder=libx264"}, help);
  } catch (const SpawnError&) {
    close(fds[0]);
    close(fds[1]);
    throw FfmpegUnavailable(ffmpeg.string() + " cannot be started");
  }
  close(fds[1]);
  std::string out;
  char buf[4096];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) != 0;) {
    if (n < 0) {
      if (errno == EINTR) continue;
      break;
    }
    out.append(buf, static_cast<size_t>(n));
  }
  close(fds[0]);
  const int rc = WaitExit(pid);
  if (rc != 0 || out.find("libx264") == std::string::npos ||
      out.find("is not recognized") != std::string::npos) {
    throw FfmpegUnavailable(ffmpeg.string() + " has no libx264 encoder");
  }
  return ffmpeg;
}

Mp4Encoder::Mp4Encoder(std::filesystem::path target, int width, int height,
                       const Mp4Options& options)
    : target_(std::move(target)), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0) {
    throw std::invalid_argument("Mp4Encoder: frame size " + std::to_string(width) + "x" +
                                std::to_string(height) + " must be positive and even");
  }
  if (!(options.fps > 0.0)) throw std::invalid_argument("Mp4Encoder: fps must be > 0");
  const std::filesystem::path ffmpeg = options.ffmpeg.empty() ? CheckFfmpeg() : options.ffmpeg;
  static std::atomic<int> counter{0};
  const std::string stem = "." + target_.filename().string() + ".tmp-" + std::to_string(getpid()) +
                           "-" + std::to_string(counter++);
  const std::filesystem::path dir =
      target_.parent_path().empty() ? std::filesystem::path(".") : target_.parent_path();
  if (!std::filesystem::is_directory(dir)) {
    throw EncodeError(target_.string() + ": no directory " + dir.string() + " to write into");
  }
  temp_ = dir / stem;
  log_ = dir / (stem + ".log");
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw EncodeError(target_.string() + ": pipe failed");
  std::vector<std::string> args = {ffmpeg.string(),
                                   "-hide_banner",
                                   "-loglevel",
                                   "error",
                                   "-y",
                                   "-f",
                                   "rawvideo",
                                   "-pix_fmt",
                                   "rgb24",
                                   "-s",
                                   std::to_string(width) + "x" + std::to_string(height),
                                   "-framerate",
                                   Num(options.fps),
                                   "-i",
                                   "pipe:0"};
  const std::vector<std::string> output = X264OutputArgs(options, temp_);
  args.insert(args.end(), output.begin(), output.end());
  SpawnOptions encode;
  encode.stdin_fd = fds[0];
  encode.stderr_file = log_;
  try {
    pid_ = Spawn(args, encode);
  } catch (const SpawnError&) {
    close(fds[0]);
    close(fds[1]);
    std::error_code ec;
    std::filesystem::remove(log_, ec);
    throw FfmpegUnavailable(ffmpeg.string() + " cannot be started");
  }
  close(fds[0]);
  pipe_ = fds[1];
}

Mp4Encoder::~Mp4Encoder() { Abandon(); }

void Mp4Encoder::Abandon() {
  if (pipe_ >= 0) close(pipe_);
  pipe_ = -1;
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    WaitExit(pid_);
    pid_ = -1;
  }
  std::error_code ec;
  std::filesystem::remove(temp_, ec);
  std::filesystem::remove(log_, ec);
}

std::string Mp4Encoder::LastErrorLine() const {
  std::ifstream in(log_);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last.empty() ? "no message" : last;
}

void Mp4Encoder::Write(const Image& frame) {
  if (pipe_ < 0) throw EncodeError(target_.string() + ": write after Close");
  if (frame.width != width_ || frame.height != height_) {
    throw std::invalid_argument("Mp4Encoder: frame is " + std::to_string(frame.width) + "x" +
                                std::to_string(frame.height) + ", the clip " +
                                std::to_string(width_) + "x" + std::to_string(height_));
  }
  if (!WriteAll(pipe_, frame.rgb.data(), frame.rgb.size())) {
    close(pipe_);
    pipe_ = -1;
    const int rc = WaitExit(pid_);
    pid_ = -1;
    const std::string why = LastErrorLine();
    Abandon();
    throw EncodeError(target_.string() + ": ffmpeg stopped (exit " + std::to_string(rc) +
                      "): " + why);
  }
  ++frames_;
}

void Mp4Encoder::Close() {
  if (pid_ < 0) return;
  close(pipe_);
  pipe_ = -1;
  const int rc = WaitExit(pid_);
  pid_ = -1;
  if (rc != 0) {
    const std::string why = LastErrorLine();
    Abandon();
    throw EncodeError(target_.string() + ": ffmpeg failed (exit " + std::to_string(rc) +
                      "): " + why);
  }
  std::error_code ec;
  std::filesystem::rename(temp_, target_, ec);
  if (ec) {
    Abandon();
    throw EncodeError(target_.string() + ": cannot rename the encoded clip into place");
  }
  std::filesystem::remove(log_, ec);
}

}  // namespace ddp::twin::render
