#pragma once

/// @file
/// MuJoCo failures as C++ exceptions. MuJoCo's default error handler prints and calls exit(1),
/// and its warnings (instability, full contact buffer, NaN state) otherwise only bump a counter
/// in mjData while the simulation goes on producing nonsense: a library must do neither.

#include <mujoco/mujoco.h>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace ddp::twin {

/// mju_error was raised (an internal MuJoCo failure, e.g. its stack is exhausted). The mjData
/// it happened on is in an undefined state afterwards.
class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A model could not be loaded or compiled: names the file and carries MuJoCo's message.
class ModelLoadError : public std::runtime_error {
 public:
  ModelLoadError(const std::filesystem::path& file, const std::string& mujoco_message);
  /// The file that was being loaded.
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

/// MuJoCo flagged a warning during a step (mjData::warning): the run cannot be trusted.
class PhysicsWarning : public std::runtime_error {
 public:
  PhysicsWarning(mjtWarning kind, double sim_time, const std::string& detail);
  /// Which of MuJoCo's warnings fired.
  mjtWarning kind() const { return kind_; }
  /// Simulated time (s) of the step that raised it.
  double sim_time() const { return sim_time_; }

 private:
  mjtWarning kind_;
  double sim_time_;
};

/// Installs process-wide mju_user_error (throws MujocoError) and mju_user_warning (records the
/// message and counts it) handlers. Idempotent and thread-safe; World calls it.
void InstallMujocoHandlers();

/// Number of messages MuJoCo has sent to the warning handler since the process started.
long MujocoWarningCount();

/// The most recent message MuJoCo sent to the warning handler ("" if none).
std::string LastMujocoWarning();

/// A short name for a MuJoCo warning kind, e.g. "contact buffer full".
std::string WarningName(mjtWarning kind);

/// Throws PhysicsWarning for the first warning counter of d that is non-zero (MuJoCo reports
/// each kind to the handler only once per mjData, so the counters are the reliable signal).
/// mjWARN_VGEOMFULL is skipped: a full render scene says nothing about the physics.
void ThrowOnPhysicsWarning(const mjData& d);

}  // namespace ddp::twin
