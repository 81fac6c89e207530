#pragma once

/// @file
/// Stopping a command from outside: while a StopSignals lives (`twin` installs one for every
/// command), SIGINT, SIGTERM, SIGHUP and SIGQUIT only record that they came — the handler does
/// nothing else, so it is async-signal-safe — and the main flow acts on the flag where it is
/// safe to. `twin run`'s episode asks once per tick (EpisodeOptions::stop), so the car is told
/// to brake and the run's outputs are written instead of the process ending with the car
/// driving on its last command. Everywhere else (between a sweep's or a report's runs, in the
/// report's process pool, before a commit) ThrowIfReceived throws StopRequested, and the
/// unwinding is the clean-up: every temporary and child process is owned by an object whose
/// destructor removes it or stops and reaps it (OutputFiles, the MP4 encoder's ffmpeg, the
/// process pool's workers), so the command exits 128 + N with nothing half-written and no
/// orphan (README, "Outputs and signals").

#include <array>
#include <csignal>
#include <optional>
#include <stdexcept>
#include <string>

namespace ddp::twin {

/// A stop signal came: thrown from the main flow (never from the handler) to unwind a
/// command; what() is "stopped by SIGTERM". The CLI exits kExitSignalBase + signo().
class StopRequested : public std::runtime_error {
 public:
  explicit StopRequested(int signo);
  /// The signal that came.
  int signo() const { return signo_; }

 private:
  int signo_;
};

/// The stop signals' handlers for its lifetime (one at a time: the flag is the process's).
class StopSignals final {
 public:
  /// The signals handled: Ctrl-C, kill's default, a closed terminal, Ctrl-\.
  static constexpr std::array<int, 4> kSignals = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};

  /// Installs a handler (sigaction) that only sets a flag, async-signal-safe. A signal the
  /// process inherited as ignored (nohup's SIGHUP, a background job's SIGINT) stays ignored.
  /// Each handler is reset by its first signal (SA_RESETHAND), so a second one ends the
  /// process as it would without. Throws std::logic_error if another StopSignals is alive.
  StopSignals();
  /// Puts back the dispositions that were there before.
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  /// The first stop signal received since construction, 0 if none.
  int received() const;
  /// "stopped by SIGTERM" once a signal came, else nothing (for EpisodeOptions::stop).
  std::optional<std::string> StopReason() const;

  /// The first stop signal received while a StopSignals is installed, 0 if none (or none is
  /// installed): for code that has no StopSignals at hand.
  static int Received();
  /// Throws StopRequested if a stop signal came (Received() != 0); else nothing.
  static void ThrowIfReceived();

  /// "SIGINT", "SIGTERM", "SIGHUP", "SIGQUIT", else "signal N".
  static std::string Name(int signo);

 private:
  std::array<struct sigaction, kSignals.size()> previous_{};
};

}  // namespace ddp::twin
