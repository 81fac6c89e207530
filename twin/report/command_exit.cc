#include "twin/report/command_exit.h"

#include <string>

#include "twin/episode/stop_signals.h"
#include "twin/io/number_format.h"
#include "twin/report/process_pool.h"
#include "twin/world/mujoco_errors.h"
#include "twin/world/physics_guard.h"

namespace ddp::twin {

planner::ExitReport ReportCommandException() {
  try {
    throw;
  } catch (const StopRequested& e) {
    return {planner::kExitSignalBase + e.signo(),
            std::string(e.what()) + " (temporaries removed, child processes stopped)"};
  } catch (const ChildJobError& e) {  // the child classified it with this function
    return {e.status(), e.what()};
  } catch (const PhysicsWarning& e) {
    return {kExitPhysicsUnstable, "physics went unstable at simulated t = " +
                                      FormatFixed(e.sim_time(), 3) + " s: " + e.what()};
  } catch (const PhysicsUnstable& e) {  // its message names the simulated time
    return {kExitPhysicsUnstable, "physics went unstable at simulated t = " +
                                      FormatFixed(e.sim_time(), 3) + " s: " + e.detail()};
  } catch (const MujocoError& e) {  // World::Step adds the simulated time
    return {kExitPhysicsUnstable, std::string("physics failed: ") + e.what()};
  } catch (...) {  // bad input (InputError, ValidationError) 2, a bug 70, another failure 1
    return planner::ReportCurrentException();
  }
}

}  // namespace ddp::twin
