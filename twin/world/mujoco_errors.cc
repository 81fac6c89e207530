#include "twin/world/mujoco_errors.h"

#include <atomic>
#include <mutex>

namespace ddp::twin {
namespace {

std::atomic<long> warning_count{0};
std::mutex warning_mutex;
std::string last_warning;  // guarded by warning_mutex

// throwing through MuJoCo's C frames is safe on this ABI (unwind tables everywhere), and it is
// the only way out: the handler must not return into the failed computation
[[noreturn]] void OnMujocoError(const char* message) {
  throw MujocoError(std::string("MuJoCo error: ") + message);
}

void OnMujocoWarning(const char* message) {
  std::lock_guard<std::mutex> lock(warning_mutex);
  last_warning = message;
  warning_count.fetch_add(1);
}

}  // namespace

ModelLoadError::ModelLoadError(const std::filesystem::path& file, const std::string& mujoco_message)
    : std::runtime_error(file.string() + ": cannot load the MuJoCo model: " + mujoco_message),
      file_(file) {}

PhysicsWarning::PhysicsWarning(mjtWarning kind, double sim_time, const std::string& detail)
    : std::runtime_error("MuJoCo warning at t = " + std::to_string(sim_time) +
                         " s: " + WarningName(kind) + (detail.empty() ? "" : " (" + detail + ")") +
                         "; the simulation is no longer trustworthy"),
      kind_(kind),
      sim_time_(sim_time) {}

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = OnMujocoError;
    mju_user_warning = OnMujocoWarning;
  });
}

long MujocoWarningCount() { return warning_count.load(); }

std::string LastMujocoWarning() {
  std::lock_guard<std::mutex> lock(warning_mutex);
  return last_warning;
}

std::string WarningName(mjtWarning kind) {
  switch (kind) {
    case mjWARN_INERTIA:
      return "(near) singular inertia matrix";
    case mjWARN_CONTACTFULL:
      return "contact buffer full";
    case mjWARN_CNSTRFULL:
      return "constraint buffer full";
    case mjWARN_VGEOMFULL:
      return "visual geom buffer full";
    case mjWARN_BADQPOS:
      return "bad number in qpos (unstable simulation)";
    case mjWARN_BADQVEL:
      return "bad number in qvel (unstable simulation)";
    case mjWARN_BADQACC:
      return "bad number in qacc (unstable simulation)";
    case mjWARN_BADCTRL:
      return "bad number in ctrl";
    case mjNWARNING:
      break;
  }
  return "unknown warning " + std::to_string(static_cast<int>(kind));
}

void ThrowOnPhysicsWarning(const mjData& d) {
  for (int i = 0; i < mjNWARNING; ++i) {
    if (d.warning[i].number > 0) {
      // the visual-geom buffer belongs to rendering, not to the physics of the run
      if (i == mjWARN_VGEOMFULL) continue;
      throw PhysicsWarning(static_cast<mjtWarning>(i), d.time,
                           "MuJoCo info " + std::to_string(d.warning[i].lastinfo) + ", count " +
                               std::to_string(d.warning[i].number));
    }
  }
}

}  // namespace ddp::twin
