#pragma once

/// @file
/// The physical world of a run: the MuJoCo model (car + scene + agent bodies, immutable once
/// loaded) and its state (mutable). A runner resets it, sets the car's actuators (SetDrive,
/// SetSteering: what the VESC emulator drives), steps it (with a controller stepped before
/// each physics step, if one is set), reads the ego's state, and learns which agents touched
/// the ego and how close they came.

#include <mujoco/mujoco.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/geometry/agent_motion.h"
#include "planner/geometry/pose2.h"
#include "twin/world/agent_body.h"
#include "twin/world/oriented_box.h"

namespace ddp::twin {

/// Load-time options of a world.
struct WorldOptions {
  /// Overrides the timestep of models/car.xml (s); for timestep studies.
  std::optional<double> timestep;
  /// The scale the agents are drawn to (car.yaml `geometry.world_scale`; 1: full size). Only
  /// what is drawn depends on it (ComposeWorldXml), never the physics.
  double world_scale = 1.0;
  /// Give the agents their visual bodies (ComposeWorldXml). A world nobody draws leaves them
  /// out: they never collide and weigh nothing, so the physics is the same bits either way,
  /// but a car's eight geoms cost a headless run about 15 % of its time (README "Numbers").
  bool visual_bodies = true;
};

/// The ego car's true state, read from the physics.
struct EgoTruth {
  planner::Pose2 pose;         ///< rear-axle centre (m) and yaw (rad) in the world plane
  double speed = 0.0;          ///< rear-axle velocity along the heading (m/s)
  double lateral_speed = 0.0;  ///< rear-axle velocity to the left of the heading (m/s)
  double yaw_rate = 0.0;       ///< rad/s, counter-clockwise positive
  double steering = 0.0;       ///< bicycle-model steering angle, the servo's output (rad)
  double wheel_speed = 0.0;    ///< mean wheel surface speed ω·r (m/s): what the VESC measures
};

/// What happened to the ego and agents during World::Step.
struct StepReport {
  /// Per agent: the simulated time of its first contact with the ego in these steps, if any.
  std::vector<std::optional<double>> first_contact;
  /// Per agent: the smallest footprint distance (m) to the ego over these steps.
  std::vector<double> min_clearance;
  /// True if any agent touched the ego.
  bool AnyContact() const;
};

/// One car in one scene with scripted agents. Not copyable (it owns MuJoCo's model and data).
class World final {
 public:
  /// Composes and loads models_dir/car.xml + scene_xml + agents, then lets the car settle at
  /// rest once to learn its resting height. Throws ModelLoadError (with the file and MuJoCo's
  /// message) if the model does not load, std::runtime_error if the car model lacks a part
  /// World needs.
  World(const std::filesystem::path& models_dir, const std::filesystem::path& scene_xml,
        std::vector<AgentBody> agents, WorldOptions options = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  /// Time 0: places the car's rear axle at pose (resting height), rolling straight at speed
  /// (m/s) with the wheels turning to match, steering at angle (rad) with actuator targets
  /// holding both; scripted agents go to their t = 0 pose.
  void Reset(const planner::Pose2& pose, double speed, double steering = 0.0);

  /// Puts the car at pose (rear axle, resting height) rolling at speed with steering, now,
  /// without touching time or agents: a real car's estimated pose mirrored into the world, so
  /// contacts and clearances are computed against virtual agents.
  void PlaceEgo(const planner::Pose2& pose, double speed, double steering = 0.0);

  /// The drive as a motor controller holds it: the speed loop's set point (m/s) with the
  /// tractive force capped at `max_force` (N, clamped to [0, the model's motor current
  /// limit]). A cap of 0 lets the car coast; set point 0 with a cap brakes with that force
  /// (SET_CURRENT_BRAKE); a set point beyond reach with a cap pushes with that force
  /// (SET_CURRENT). Reset and PlaceEgo restore the model's cap.
  void SetDrive(double wheel_speed, double max_force);
  /// Sets only the steering servo's set point (rad, clamped).
  void SetSteering(double steering);
  /// The model's tractive force limit of the drive (N): the motor current limit at the tyres.
  double drive_force_limit() const { return drive_force_limit_; }
  /// Tractive force the drive applies now (N, forward positive).
  double drive_force() const;

  /// Poses agent i now (footprint centre and heading). Throws std::out_of_range for a bad i.
  void SetAgentPose(int agent, const planner::Pose2& pose);

  /// Agent i follows motion: it is posed at motion.PoseAt(time()) at once (so it is never
  /// seen anywhere but on its script), then at motion.PoseAt(t) before each physics step and
  /// at PoseAt(0) by Reset.
  void SetAgentMotion(int agent, planner::AgentMotion motion);

  /// The car's controller, stepped with the physics: called before each physics step with
  /// the time of the state it steps from (the twin's VESC emulator; as a simulator steps its
  /// sim driver, so no loop interleaves its calls with the steps). Empty for none; whoever
  /// sets one clears it before it goes out of scope.
  void SetController(std::function<void(double time)> controller);

  /// Advances `steps` physics steps (the controller, then scripted agents, first in each). Throws
  /// PhysicsWarning the step MuJoCo flags a warning (instability, full contact buffer, NaN),
  /// PhysicsUnstable (twin/world/physics_guard.h) the step the car leaves physical bounds.
  StepReport Step(int steps);

  /// The ego's state after the last step.
  EgoTruth Ego() const;
  /// Agent i's pose (footprint centre, heading) as last set.
  planner::Pose2 AgentPose(int agent) const;
  /// The ego footprint: the chassis box's plan (it contains every ego collision geom).
  OrientedBox EgoFootprint() const;
  /// Agent i's footprint.
  OrientedBox AgentFootprint(int agent) const;
  /// Distance (m) between the ego and agent footprints: 0 when they touch.
  double Clearance(int agent) const;
  /// Agents whose geoms are in contact with an ego geom in MuJoCo's current contact list.
  std::vector<int> AgentsInContact() const;

  /// Simulated time since Reset (s).
  double time() const;
  /// Physics timestep (s).
  double timestep() const;
  /// Number of agents.
  int agent_count() const { return static_cast<int>(agents_.size()); }
  /// The agents' bodies, in scenario order.
  const std::vector<AgentBody>& agents() const { return agents_; }
  /// Index of the agent with this scenario name; throws std::out_of_range naming it.
  int AgentIndex(const std::string& name) const;
  /// Resting height of the rear axle above ground (tyre contacts compressed).
  double rest_height() const { return rest_height_; }
  /// Front-to-rear axle distance of the car model (m).
  double wheelbase() const { return wheelbase_; }
  /// Effective rolling radius (m): wheel radius less half the tyre compression.
  double rolling_radius() const { return rolling_radius_; }

  /// MuJoCo's model and data, for rendering and inspection; the model never changes.
  const mjModel& model() const { return *model_; }
  const mjData& data() const { return *data_; }

 private:
  struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  struct DataDeleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };
  void CheckAgent(int agent) const;
  void PlaceCar(const planner::Pose2& pose, double speed, double steering);
  void PlaceAgent(int agent, const planner::Pose2& pose);
  void SetSteeringJoints(double steering);
  double PolyOf(int equality, double x) const;

  std::unique_ptr<mjModel, ModelDeleter> model_;
  std::unique_ptr<mjData, DataDeleter> data_;
  std::vector<AgentBody> agents_;
  std::vector<std::optional<planner::AgentMotion>> motions_;
  std::function<void(double)> controller_;
  std::vector<planner::Pose2> agent_poses_;
  std::vector<int> geom_agent_;  // per geom: agent index, or -1
  std::vector<bool> geom_ego_;   // per geom: part of the ego car
  int car_body_ = -1, chassis_geom_ = -1, drive_act_ = -1, steer_act_ = -1;
  double drive_force_limit_ = 0.0;
  int steer_joint_ = -1, fl_steer_ = -1, fr_steer_ = -1, ack_left_ = -1, ack_right_ = -1;
  std::vector<int> wheel_joints_;
  std::vector<int> agent_mocap_;  // per agent: its mocap index
  double wheel_radius_ = 0.0, wheelbase_ = 0.0;
  double rest_height_ = 0.0, rolling_radius_ = 0.0;
  double rest_quat_[4] = {1, 0, 0, 0};  // settled attitude at zero yaw
};

}  // namespace ddp::twin
