#include "twin/world/world.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <utility>

#include "twin/world/mujoco_errors.h"
#include "twin/world/physics_guard.h"
#include "twin/world/world_xml.h"

namespace ddp::twin {
namespace {

constexpr char kVirtualFile[] = "ddplan_world.xml";
constexpr double kSettleTime = 0.5;  // s at rest: tyre contacts reach equilibrium well before

struct VfsDeleter {
  void operator()(mjVFS* v) const {
    mj_deleteVFS(v);
    delete v;
  }
};

// loads an MJCF held in memory; on failure returns nullptr and MuJoCo's message
mjModel* LoadFromString(const std::string& xml, std::string* error) {
  // mjVFS is megabytes (fixed arrays): never on the stack
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kVirtualFile, static_cast<int>(xml.size())) != 0) {
    *error = "cannot create the in-memory MJCF file";
    return nullptr;
  }
  const int index = mj_findFileVFS(vfs.get(), kVirtualFile);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char buffer[2048] = "";
  mjModel* m = mj_loadXML(kVirtualFile, vfs.get(), buffer, sizeof buffer);
  if (m == nullptr) *error = buffer;
  return m;
}

// loads a file on its own; "" if it loads, MuJoCo's message otherwise
std::string ProbeFile(const std::filesystem::path& file) {
  char buffer[2048] = "";
  mjModel* m = mj_loadXML(file.string().c_str(), nullptr, buffer, sizeof buffer);
  if (m == nullptr) return buffer[0] ? buffer : "unknown error";
  mj_deleteModel(m);
  return "";
}

int Require(const mjModel* m, mjtObj type, const char* name, const char* what,
            const std::filesystem::path& car_xml) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) {
    throw std::runtime_error(car_xml.string() + ": the car model has no " + what + " named '" +
                             name + "'");
  }
  return id;
}

double YawOf(const mjtNum* q) {  // q = (w, x, y, z)
  return std::atan2(2.0 * (q[0] * q[3] + q[1] * q[2]), 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]));
}

}  // namespace

bool StepReport::AnyContact() const {
  return std::any_of(first_contact.begin(), first_contact.end(),
                     [](const std::optional<double>& t) { return t.has_value(); });
}

World::World(const std::filesystem::path& models_dir, const std::filesystem::path& scene_xml,
             std::vector<AgentBody> agents, WorldOptions options)
    : agents_(std::move(agents)) {
  InstallMujocoHandlers();
  const std::filesystem::path car_xml = models_dir / "car.xml";
  std::string error;
  model_.reset(LoadFromString(
      ComposeWorldXml(car_xml, scene_xml, agents_, options.world_scale, options.visual_bodies),
      &error));
  if (!model_) {
    // name the file at fault: each include loads on its own unless it is broken
    for (const auto& file : {car_xml, scene_xml}) {
      const std::string own = ProbeFile(file);
      if (!own.empty()) throw ModelLoadError(file, own);
    }
    throw ModelLoadError(scene_xml, "composing it with " + car_xml.string() + " and " +
                                        std::to_string(agents_.size()) + " agents: " + error);
  }
  mjModel* m = model_.get();
  if (options.timestep) {
    if (!(*options.timestep > 0.0)) throw std::invalid_argument("timestep must be > 0");
    m->opt.timestep = *options.timestep;
  }
  if (m->opt.integrator == mjINT_RK4) {
    throw std::runtime_error(car_xml.string() +
                             ": World steps with mj_step1/mj_step2, which RK4 does not support");
  }

  car_body_ = Require(m, mjOBJ_BODY, "car", "body", car_xml);
  chassis_geom_ = Require(m, mjOBJ_GEOM, "chassis", "geom", car_xml);
  drive_act_ = Require(m, mjOBJ_ACTUATOR, "drive", "actuator", car_xml);
  steer_act_ = Require(m, mjOBJ_ACTUATOR, "steer", "actuator", car_xml);
  drive_force_limit_ = m->actuator_forcerange[2 * drive_act_ + 1];
  steer_joint_ = Require(m, mjOBJ_JOINT, "steering", "joint", car_xml);
  fl_steer_ = Require(m, mjOBJ_JOINT, "fl_steer", "joint", car_xml);
  fr_steer_ = Require(m, mjOBJ_JOINT, "fr_steer", "joint", car_xml);
  ack_left_ = Require(m, mjOBJ_EQUALITY, "ackermann_left", "equality", car_xml);
  ack_right_ = Require(m, mjOBJ_EQUALITY, "ackermann_right", "equality", car_xml);
  for (const char* j : {"rl_spin", "rr_spin", "fl_spin", "fr_spin"}) {
    wheel_joints_.push_back(Require(m, mjOBJ_JOINT, j, "joint", car_xml));
  }
  wheel_radius_ = m->geom_size[3 * Require(m, mjOBJ_GEOM, "rl_tyre", "geom", car_xml)];
  // front-axle (knuckle) and rear-axle (rear wheel) positions in the car frame
  wheelbase_ = m->body_pos[3 * Require(m, mjOBJ_BODY, "fl_knuckle", "body", car_xml)] -
               m->body_pos[3 * Require(m, mjOBJ_BODY, "rl_wheel", "body", car_xml)];
  if (m->body_jntnum[car_body_] < 1 || m->jnt_type[m->body_jntadr[car_body_]] != mjJNT_FREE) {
    throw std::runtime_error(car_xml.string() + ": body 'car' must have a free joint first");
  }

  geom_ego_.assign(m->ngeom, false);
  geom_agent_.assign(m->ngeom, -1);
  for (int g = 0; g < m->ngeom; ++g) {
    geom_ego_[g] = m->body_rootid[m->geom_bodyid[g]] == car_body_;
  }
  for (int i = 0; i < agent_count(); ++i) {
    const int body = mj_name2id(m, mjOBJ_BODY, AgentBodyName(i).c_str());
    agent_mocap_.push_back(m->body_mocapid[body]);
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] == body) geom_agent_[g] = i;
    }
  }
  motions_.resize(agents_.size());
  for (int i = 0; i < agent_count(); ++i) {
    agent_poses_.push_back({1000.0 + 10.0 * i, 0.0, 0.0});
  }

  data_.reset(mj_makeData(m));
  if (!data_) throw MujocoError("mj_makeData failed (out of memory)");

  // settle once at rest to learn the resting height and attitude of the rigid car
  mjData* d = data_.get();
  mj_resetData(m, d);
  const int steps = static_cast<int>(std::ceil(kSettleTime / m->opt.timestep));
  for (int k = 0; k < steps; ++k) {
    mj_step(m, d);
    ThrowOnPhysicsWarning(*d);
  }
  const int qadr = m->jnt_qposadr[m->body_jntadr[car_body_]];
  rest_height_ = d->qpos[qadr + 2];
  // strip the (tiny) yaw so Reset can compose the pose's yaw with the settled pitch and roll
  const double yaw = YawOf(d->qpos + qadr + 3);
  const mjtNum unyaw[4] = {std::cos(-0.5 * yaw), 0.0, 0.0, std::sin(-0.5 * yaw)};
  mju_mulQuat(rest_quat_, unyaw, d->qpos + qadr + 3);
  // MuJoCo puts the contact point midway through the penetration: that is the lever arm
  rolling_radius_ = 0.5 * (rest_height_ + wheel_radius_);
  Reset({0.0, 0.0, 0.0}, 0.0);
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

double World::PolyOf(int equality, double x) const {
  const mjtNum* c = model_->eq_data + mjNEQDATA * equality;
  return c[0] + x * (c[1] + x * (c[2] + x * (c[3] + x * c[4])));
}

void World::SetSteeringJoints(double steering) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  d->qpos[m->jnt_qposadr[steer_joint_]] = steering;
  d->qpos[m->jnt_qposadr[fl_steer_]] = PolyOf(ack_left_, steering);
  d->qpos[m->jnt_qposadr[fr_steer_]] = PolyOf(ack_right_, steering);
}

void World::Reset(const planner::Pose2& pose, double speed, double steering) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.heading) ||
      !std::isfinite(speed) || !std::isfinite(steering)) {
    throw std::invalid_argument("World::Reset: pose, speed and steering must be finite");
  }
  mj_resetData(model_.get(), data_.get());
  PlaceCar(pose, speed, steering);
  for (int i = 0; i < agent_count(); ++i) {
    PlaceAgent(i, motions_[i] ? motions_[i]->PoseAt(0.0) : agent_poses_[i]);
  }
  mj_step1(model_.get(), data_.get());  // kinematics, contacts and actuator state of the new state
  ThrowOnPhysicsWarning(*data_);
}

void World::PlaceEgo(const planner::Pose2& pose, double speed, double steering) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.heading) ||
      !std::isfinite(speed) || !std::isfinite(steering)) {
    throw std::invalid_argument("World::PlaceEgo: pose, speed and steering must be finite");
  }
  PlaceCar(pose, speed, steering);
  mj_step1(model_.get(), data_.get());
  ThrowOnPhysicsWarning(*data_);
}

void World::PlaceCar(const planner::Pose2& pose, double speed, double steering) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  const int qadr = m->jnt_qposadr[m->body_jntadr[car_body_]];
  const int vadr = m->jnt_dofadr[m->body_jntadr[car_body_]];
  d->qpos[qadr + 0] = pose.x;
  d->qpos[qadr + 1] = pose.y;
  d->qpos[qadr + 2] = rest_height_;
  const mjtNum yaw[4] = {std::cos(0.5 * pose.heading), 0.0, 0.0, std::sin(0.5 * pose.heading)};
  mju_mulQuat(d->qpos + qadr + 3, yaw, rest_quat_);
  const double lo = m->actuator_ctrlrange[2 * steer_act_];
  const double hi = m->actuator_ctrlrange[2 * steer_act_ + 1];
  const double delta = std::clamp(steering, lo, hi);
  SetSteeringJoints(delta);
  d->qvel[vadr + 0] = speed * std::cos(pose.heading);
  d->qvel[vadr + 1] = speed * std::sin(pose.heading);
  // free-joint angular velocity is in the body frame: the kinematic yaw rate v tanδ / L
  d->qvel[vadr + 5] = speed * std::tan(delta) / wheelbase_;
  for (const int j : wheel_joints_) d->qvel[m->jnt_dofadr[j]] = speed / rolling_radius_;
  // the actuators hold the placed state: rolling on at speed with the full current limit
  SetDrive(speed, drive_force_limit_);
  SetSteering(delta);
}

void World::SetDrive(double wheel_speed, double max_force) {
  if (!std::isfinite(wheel_speed) || !std::isfinite(max_force)) {
    throw std::invalid_argument("World::SetDrive: targets must be finite");
  }
  const mjtNum* r = model_->actuator_ctrlrange;
  data_->ctrl[drive_act_] = std::clamp(wheel_speed, r[2 * drive_act_], r[2 * drive_act_ + 1]);
  // the force cap is the controller's current limit: part of the model, set per command
  const double cap = std::clamp(max_force, 0.0, drive_force_limit_);
  model_->actuator_forcerange[2 * drive_act_] = -cap;
  model_->actuator_forcerange[2 * drive_act_ + 1] = cap;
}

void World::SetSteering(double steering) {
  if (!std::isfinite(steering)) throw std::invalid_argument("World::SetSteering: not finite");
  const mjtNum* r = model_->actuator_ctrlrange;
  data_->ctrl[steer_act_] = std::clamp(steering, r[2 * steer_act_], r[2 * steer_act_ + 1]);
}

double World::drive_force() const { return data_->actuator_force[drive_act_]; }

void World::CheckAgent(int agent) const {
  if (agent < 0 || agent >= agent_count()) {
    throw std::out_of_range("agent index " + std::to_string(agent) + " out of range (" +
                            std::to_string(agent_count()) + " agents)");
  }
}

void World::PlaceAgent(int agent, const planner::Pose2& pose) {
  const int mocap = agent_mocap_[agent];
  mjtNum* p = data_->mocap_pos + 3 * mocap;
  p[0] = pose.x;
  p[1] = pose.y;
  p[2] = 0.0;
  mjtNum* q = data_->mocap_quat + 4 * mocap;
  q[0] = std::cos(0.5 * pose.heading);
  q[1] = 0.0;
  q[2] = 0.0;
  q[3] = std::sin(0.5 * pose.heading);
  agent_poses_[agent] = pose;
}

void World::SetAgentPose(int agent, const planner::Pose2& pose) {
  CheckAgent(agent);
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.heading)) {
    throw std::invalid_argument("World::SetAgentPose: pose must be finite");
  }
  PlaceAgent(agent, pose);
  // kinematics and contacts must reflect the agent where it now stands
  mj_step1(model_.get(), data_.get());
}

void World::SetAgentMotion(int agent, planner::AgentMotion motion) {
  CheckAgent(agent);
  motions_[agent] = std::move(motion);
  // the agent is on its script from this moment, not only from the next physics step: an
  // observation or clearance read before that step must see it where the script has it
  PlaceAgent(agent, motions_[agent]->PoseAt(data_->time));
  mj_step1(model_.get(), data_.get());
  ThrowOnPhysicsWarning(*data_);
}

void World::SetController(std::function<void(double time)> controller) {
  controller_ = std::move(controller);
}

StepReport World::Step(int steps) {
  if (steps < 0) throw std::invalid_argument("World::Step: steps must be >= 0");
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  StepReport report;
  report.first_contact.assign(agents_.size(), std::nullopt);
  report.min_clearance.assign(agents_.size(), std::numeric_limits<double>::infinity());
  for (int k = 0; k < steps; ++k) {
    if (controller_) controller_(d->time);
    // step2 integrates the state step1 evaluated; step1 then evaluates the new state, so
    // kinematics and contacts always describe the current time
    try {
      mj_step2(m, d);
      for (int i = 0; i < agent_count(); ++i) {
        if (motions_[i]) PlaceAgent(i, motions_[i]->PoseAt(d->time));
      }
      mj_step1(m, d);
    } catch (const MujocoError& e) {
      // MuJoCo's message knows no time; the run's report needs it
      throw MujocoError(std::string(e.what()) + " (at simulated t = " + std::to_string(d->time) +
                        " s)");
    }
    ThrowOnPhysicsWarning(*d);
    CheckFreeBody(*m, *d, car_body_, "the car");  // divergence MuJoCo does not flag
    for (const int i : AgentsInContact()) {
      if (!report.first_contact[i]) report.first_contact[i] = d->time;
    }
    for (int i = 0; i < agent_count(); ++i) {
      report.min_clearance[i] = std::min(report.min_clearance[i], Clearance(i));
    }
  }
  return report;
}

EgoTruth World::Ego() const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  const int qadr = m->jnt_qposadr[m->body_jntadr[car_body_]];
  const int vadr = m->jnt_dofadr[m->body_jntadr[car_body_]];
  EgoTruth s;
  s.pose = {d->qpos[qadr], d->qpos[qadr + 1], YawOf(d->qpos + qadr + 3)};
  const double c = std::cos(s.pose.heading), sn = std::sin(s.pose.heading);
  // the body origin is the rear-axle centre; free-joint linear velocity is in world frame
  s.speed = c * d->qvel[vadr] + sn * d->qvel[vadr + 1];
  s.lateral_speed = -sn * d->qvel[vadr] + c * d->qvel[vadr + 1];
  mjtNum omega_world[3];
  mju_rotVecQuat(omega_world, d->qvel + vadr + 3, d->qpos + qadr + 3);
  s.yaw_rate = omega_world[2];
  s.steering = d->qpos[m->jnt_qposadr[steer_joint_]];
  // actuator length is gear · tendon = r · mean wheel angle, so its rate is ω·r
  s.wheel_speed = d->actuator_velocity[drive_act_];
  return s;
}

planner::Pose2 World::AgentPose(int agent) const {
  CheckAgent(agent);
  return agent_poses_[agent];
}

OrientedBox World::EgoFootprint() const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  const mjtNum* p = d->geom_xpos + 3 * chassis_geom_;
  const mjtNum* r = d->geom_xmat + 9 * chassis_geom_;  // row-major: column 0 = box x axis
  OrientedBox f;
  f.centre = {p[0], p[1]};
  f.heading = std::atan2(r[3], r[0]);
  f.length = 2.0 * m->geom_size[3 * chassis_geom_];
  f.width = 2.0 * m->geom_size[3 * chassis_geom_ + 1];
  return f;
}

OrientedBox World::AgentFootprint(int agent) const {
  CheckAgent(agent);
  const planner::Pose2& p = agent_poses_[agent];
  return {{p.x, p.y}, p.heading, agents_[agent].length, agents_[agent].width};
}

double World::Clearance(int agent) const { return Distance(EgoFootprint(), AgentFootprint(agent)); }

std::vector<int> World::AgentsInContact() const {
  const mjData* d = data_.get();
  std::vector<int> touching;
  for (int c = 0; c < d->ncon; ++c) {
    const int g1 = d->contact[c].geom1, g2 = d->contact[c].geom2;
    int agent = -1;
    if (geom_ego_[g1] && geom_agent_[g2] >= 0) agent = geom_agent_[g2];
    if (geom_ego_[g2] && geom_agent_[g1] >= 0) agent = geom_agent_[g1];
    if (agent >= 0 && std::find(touching.begin(), touching.end(), agent) == touching.end()) {
      touching.push_back(agent);
    }
  }
  std::sort(touching.begin(), touching.end());
  return touching;
}

double World::time() const { return data_->time; }

double World::timestep() const { return model_->opt.timestep; }

int World::AgentIndex(const std::string& name) const {
  for (int i = 0; i < agent_count(); ++i) {
    if (agents_[i].name == name) return i;
  }
  throw std::out_of_range("no agent named '" + name + "'");
}

}  // namespace ddp::twin
