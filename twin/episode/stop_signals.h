#pragma once

/// @file
/// Stopping a run from outside: while a StopSignals lives, SIGINT, SIGTERM, SIGHUP and SIGQUIT
/// only record that they came, and the episode asks once per tick (EpisodeOptions::stop), so
/// the car is told to brake and the run's outputs are written instead of the process ending
/// with the car driving on its last command.

#include <array>
#include <csignal>
#include <optional>
#include <string>

namespace ddp::twin {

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

  /// "SIGINT", "SIGTERM", "SIGHUP", "SIGQUIT", else "signal N".
  static std::string Name(int signo);

 private:
  std::array<struct sigaction, kSignals.size()> previous_{};
};

}  // namespace ddp::twin
