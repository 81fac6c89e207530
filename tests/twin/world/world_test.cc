#include "twin/world/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "tests/twin/mujoco_test_fixture.h"
#include "twin/world/mujoco_errors.h"
#include "twin/world/physics_guard.h"

namespace ddp::twin {
namespace {

namespace fs = std::filesystem;
using planner::AgentMotion;
using planner::Path;
using planner::Pose2;
using planner::SpeedProfile;

// ego footprint in the car frame (models/car.xml "chassis"): x ∈ [-0.1249, 0.4551], |y| ≤ 0.155
constexpr double kFront = 0.4551;
constexpr double kHalfWidth = 0.155;

class WorldTest : public testing::MujocoTest {
 protected:
  static AgentBody Pedestrian(const std::string& name = "ped") {
    return {name, AgentKind::kPedestrian, 0.3, 0.3};
  }
  static int Steps(const World& w, double seconds) {
    return static_cast<int>(std::lround(seconds / w.timestep()));
  }
};

TEST_F(WorldTest, LoadsBothScenesWithAgents) {
  for (const char* scene : {"street", "intersection"}) {
    World w(Models(), Scene(scene), {Pedestrian(), {"car", AgentKind::kCar, 0.58, 0.31}});
    EXPECT_EQ(w.agent_count(), 2);
    EXPECT_EQ(w.AgentIndex("car"), 1);
    EXPECT_DOUBLE_EQ(w.timestep(), 0.002);  // models/README.md, timestep study
    EXPECT_NEAR(w.wheelbase(), 0.3302, 1e-9);
    EXPECT_THROW(w.AgentIndex("nobody"), std::out_of_range);
  }
}

TEST_F(WorldTest, ResetPlacesTheRearAxleAtThePose) {
  World w(Models(), Scene("street"), {});
  w.Reset({2.0, -0.3, 0.5}, 1.5);
  const EgoTruth e = w.Ego();
  EXPECT_NEAR(e.pose.x, 2.0, 1e-9);
  EXPECT_NEAR(e.pose.y, -0.3, 1e-9);
  EXPECT_NEAR(e.pose.heading, 0.5, 1e-6);
  EXPECT_NEAR(e.speed, 1.5, 1e-9);
  EXPECT_NEAR(e.lateral_speed, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(w.time(), 0.0);
  // resting on compressed tyres: rear axle just below the wheel radius
  EXPECT_LT(w.rest_height(), 0.05);
  EXPECT_GT(w.rest_height(), 0.049);
  const OrientedBox f = w.EgoFootprint();
  EXPECT_NEAR(f.length, 0.58, 1e-9);
  EXPECT_NEAR(f.width, 0.31, 1e-9);
  EXPECT_NEAR(f.heading, 0.5, 1e-6);
  const double c = 0.1651;  // rear axle to footprint centre
  EXPECT_NEAR(f.centre.x(), 2.0 + c * std::cos(0.5), 1e-4);
  EXPECT_NEAR(f.centre.y(), -0.3 + c * std::sin(0.5), 1e-4);
}

TEST_F(WorldTest, RollsOnAtTheInitialSpeedWithoutATransient) {
  World w(Models(), Scene("street"), {});
  w.Reset({0.0, -0.3, 0.0}, 1.5);
  w.Step(Steps(w, 1.0));
  const EgoTruth e = w.Ego();
  EXPECT_NEAR(e.speed, 1.5 * w.rolling_radius() / 0.05, 0.01);
  EXPECT_NEAR(e.pose.x, 1.5, 0.02);
  EXPECT_NEAR(e.pose.y, -0.3, 1e-3);
  EXPECT_NEAR(w.time(), 1.0, 1e-9);
}

TEST_F(WorldTest, ResetWithSteeringStartsOnTheArc) {
  World w(Models(), Scene("street"), {});
  w.Reset({0.0, 0.0, 0.0}, 1.0, 0.3);
  const EgoTruth e = w.Ego();
  EXPECT_NEAR(e.steering, 0.3, 1e-9);
  EXPECT_NEAR(e.yaw_rate, std::tan(0.3) / 0.3302, 1e-9);
  w.Step(Steps(w, 0.5));
  EXPECT_NEAR(w.Ego().yaw_rate, std::tan(0.3) / 0.3302, 0.05);
}

TEST_F(WorldTest, TargetsAreClampedToTheActuatorRanges) {
  World w(Models(), Scene("street"), {});
  w.Reset({0.0, -0.3, 0.0}, 0.0);
  w.SetDrive(50.0, 2.0 * w.drive_force_limit());
  w.SetSteering(-2.0);
  EXPECT_DOUBLE_EQ(w.data().ctrl[0], 5.039);
  EXPECT_DOUBLE_EQ(w.data().ctrl[1], -0.4189);
  EXPECT_DOUBLE_EQ(w.model().actuator_forcerange[1], w.drive_force_limit());
  EXPECT_THROW(w.SetDrive(std::nan(""), 1.0), std::invalid_argument);
  EXPECT_THROW(w.SetSteering(std::nan("")), std::invalid_argument);
}

TEST_F(WorldTest, TheControllerIsSteppedBeforeEveryPhysicsStep) {
  World w(Models(), Scene("street"), {});
  w.Reset({0.0, -0.3, 0.0}, 0.0);
  std::vector<double> times;
  w.SetController([&](double t) {
    times.push_back(t);
    if (times.size() == 2) w.SetDrive(1.0, w.drive_force_limit());  // acts on the next step
  });
  w.Step(1);
  EXPECT_EQ(w.data().ctrl[0], 0.0);
  w.Step(2);
  EXPECT_EQ(w.data().ctrl[0], 1.0);
  ASSERT_EQ(times.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(times[k], k * w.timestep()) << k;
  w.SetController(nullptr);
  w.Step(1);
  EXPECT_EQ(times.size(), 3u);
}

TEST_F(WorldTest, DetectsAPedestrianInTheCarsWay) {
  World w(Models(), Scene("street"), {Pedestrian()});
  w.SetAgentPose(0, {1.0, -0.3, 0.0});
  w.Reset({0.0, -0.3, 0.0}, 1.5);
  EXPECT_TRUE(w.AgentsInContact().empty());
  EXPECT_NEAR(w.Clearance(0), 1.0 - 0.15 - kFront, 1e-4);
  const StepReport r = w.Step(Steps(w, 0.5));
  ASSERT_TRUE(r.AnyContact());
  ASSERT_TRUE(r.first_contact[0].has_value());
  // the bumper reaches the pedestrian's face after (0.85 − 0.4551) / 1.5 s
  EXPECT_NEAR(*r.first_contact[0], (1.0 - 0.15 - kFront) / 1.5, 0.01);
  EXPECT_DOUBLE_EQ(r.min_clearance[0], 0.0);
}

TEST_F(WorldTest, ContactImpliesZeroClearanceAndClearanceBeforeIsPositive) {
  World w(Models(), Scene("street"), {Pedestrian()});
  w.SetAgentPose(0, {1.2, -0.25, 0.3});
  w.Reset({0.0, -0.3, 0.0}, 1.0);
  double last_clearance = w.Clearance(0);
  bool touched = false;
  for (int k = 0; k < Steps(w, 1.2) && !touched; ++k) {
    w.Step(1);
    touched = !w.AgentsInContact().empty();
    if (!touched) {
      EXPECT_LE(w.Clearance(0), last_clearance + 1e-9);
      last_clearance = w.Clearance(0);
    }
  }
  ASSERT_TRUE(touched);
  EXPECT_DOUBLE_EQ(w.Clearance(0), 0.0);
  EXPECT_LT(last_clearance, 0.01);  // one 1 ms step at 1 m/s before
}

TEST_F(WorldTest, AgentBesideTheLaneIsNotTouchedAndClearanceIsTheGap) {
  World w(Models(), Scene("street"), {Pedestrian()});
  w.SetAgentPose(0, {0.5, 1.0, 0.0});
  w.Reset({0.0, 0.0, 0.0}, 1.0);
  // ego footprint spans |y| ≤ 0.155, the pedestrian y ∈ [0.85, 1.15]
  EXPECT_NEAR(w.Clearance(0), 0.85 - kHalfWidth, 1e-4);
  const StepReport r = w.Step(Steps(w, 1.0));
  EXPECT_FALSE(r.AnyContact());
  EXPECT_NEAR(r.min_clearance[0], 0.85 - kHalfWidth, 2e-3);
}

TEST_F(WorldTest, AgentsDoNotCollideWithTheGroundOrScene) {
  // a standing pedestrian overlaps the ground plane and the sidewalk boxes
  World w(Models(), Scene("intersection"), {Pedestrian(), Pedestrian("b")});
  w.SetAgentPose(0, {1.2, 1.2, 0.0});
  w.SetAgentPose(1, {1.3, 1.2, 0.0});  // and each other
  w.Reset({-3.0, -0.3, 0.0}, 0.0);
  w.Step(10);
  const mjModel& m = w.model();
  const mjData& d = w.data();
  for (int c = 0; c < d.ncon; ++c) {
    for (const int g : {d.contact[c].geom1, d.contact[c].geom2}) {
      const std::string body = mj_id2name(&m, mjOBJ_BODY, m.geom_bodyid[g]);
      EXPECT_EQ(body.rfind("agent", 0), std::string::npos) << "agent geom in a contact";
    }
  }
  EXPECT_EQ(d.ncon, 4);  // just the four tyres
}

TEST_F(WorldTest, ScriptedAgentFollowsItsMotion) {
  World w(Models(), Scene("street"), {Pedestrian()});
  const AgentMotion motion(Path({{0.0, 1.2}, {4.0, 1.2}, {4.0, -2.0}}),
                           SpeedProfile::Constant(1.0));
  w.SetAgentMotion(0, motion);
  w.Reset({-5.0, -0.3, 0.0}, 0.0);
  EXPECT_NEAR(w.AgentPose(0).x, 0.0, 1e-12);
  w.Step(Steps(w, 5.0));
  const Pose2 p = w.AgentPose(0);
  const Pose2 q = motion.PoseAt(w.time());
  EXPECT_NEAR(p.x, q.x, 1e-12);
  EXPECT_NEAR(p.y, q.y, 1e-12);
  EXPECT_NEAR(p.heading, -std::numbers::pi / 2, 1e-12);  // turned onto the crossing leg
  EXPECT_NEAR(p.y, 0.2, 1e-9);
  // the MuJoCo body is where the script put it
  const int body = mj_name2id(&w.model(), mjOBJ_BODY, "agent0");
  EXPECT_NEAR(w.data().xpos[3 * body], 4.0, 1e-9);
  EXPECT_NEAR(w.data().xpos[3 * body + 1], 0.2, 1e-9);
}

TEST_F(WorldTest, AnAgentIsOnItsScriptTheMomentItGetsOne) {
  World w(Models(), Scene("street"), {Pedestrian(), Pedestrian("late")});
  w.Reset({-5.0, -0.3, 0.0}, 0.0);
  const AgentMotion motion(Path({{0.0, 1.2}, {4.0, 1.2}}), SpeedProfile::Constant(1.0));
  // before any physics step: the pose, the MuJoCo body and the clearance are the script's
  w.SetAgentMotion(0, motion);
  EXPECT_NEAR(w.AgentPose(0).x, 0.0, 1e-12);
  EXPECT_NEAR(w.AgentPose(0).y, 1.2, 1e-12);
  const int body = mj_name2id(&w.model(), mjOBJ_BODY, "agent0");
  EXPECT_NEAR(w.data().xpos[3 * body], 0.0, 1e-9);
  EXPECT_LT(w.Clearance(0), 5.0);  // not parked kilometres away
  // a script given later starts at that time's pose
  w.Step(Steps(w, 1.0));
  w.SetAgentMotion(1, motion);
  EXPECT_NEAR(w.AgentPose(1).x, motion.PoseAt(w.time()).x, 1e-12);
}

TEST_F(WorldTest, CrossingPedestrianHitsTheCarAndTheReportSaysWhen) {
  World w(Models(), Scene("street"), {Pedestrian()});
  // walks across the ego lane at x = 2 reaching y = −0.3 at t = 1.5 s; the car arrives then too
  w.SetAgentMotion(0, AgentMotion(Path({{2.0, 1.2}, {2.0, -2.0}}), SpeedProfile::Constant(1.0)));
  w.Reset({0.0, -0.3, 0.0}, 1.0);
  const StepReport r = w.Step(Steps(w, 3.0));
  ASSERT_TRUE(r.first_contact[0].has_value());
  EXPECT_GT(*r.first_contact[0], 1.0);
  EXPECT_LT(*r.first_contact[0], 1.8);
}

TEST_F(WorldTest, MissingSceneIsALoadErrorNamingIt) {
  try {
    World w(Models(), Models() / "scenes" / "nowhere.xml", {});
    FAIL() << "no exception";
  } catch (const ModelLoadError& e) {
    EXPECT_EQ(e.file().filename(), "nowhere.xml");
    EXPECT_NE(std::string(e.what()).find("nowhere.xml"), std::string::npos) << e.what();
  }
}

TEST_F(WorldTest, BrokenCarModelIsALoadErrorWithMujocosMessage) {
  const fs::path dir = fs::path(::testing::TempDir()) / "ddplan_broken_models";
  fs::create_directories(dir);
  std::ofstream(dir / "car.xml")
      << "<mujoco><worldbody><geom type=\"sphere\" size=\"0.1\"/></worldbody>"
         "<actuator><motor joint=\"missing\"/></actuator></mujoco>";
  try {
    World w(dir, Scene("street"), {});
    FAIL() << "no exception";
  } catch (const ModelLoadError& e) {
    EXPECT_EQ(e.file(), dir / "car.xml");
    const std::string what = e.what();
    EXPECT_NE(what.find("car.xml"), std::string::npos) << what;
    EXPECT_NE(what.find("missing"), std::string::npos) << what;  // MuJoCo names the joint
  }
}

TEST_F(WorldTest, CarModelWithoutTheNeededPartsIsRejected) {
  const fs::path dir = fs::path(::testing::TempDir()) / "ddplan_partial_models";
  fs::create_directories(dir);
  std::ofstream(dir / "car.xml") << "<mujoco><worldbody><body name=\"car\"><freejoint/>"
                                    "<geom type=\"sphere\" size=\"0.1\"/></body></worldbody>"
                                    "</mujoco>";
  EXPECT_THROW(World(dir, Scene("street"), {}), std::runtime_error);
}

// not a MujocoTest: MuJoCo warning is what this test wants
TEST(WorldWarningTest, InstabilityEndsTheRunWithAPhysicsWarning) {
  // 100 ms steps are far beyond the stiff servo's stability limit: the state blows up, and World
  // must say so instead of continuing from MuJoCo's silent reset
  WorldOptions options;
  options.timestep = 0.1;
  bool warned = false;
  try {
    World w(ModelsDir(), ModelsDir() / "scenes" / "street.xml", {}, options);
    w.Reset({0.0, -0.3, 0.0}, 5.0);
    w.SetDrive(-5.0, w.drive_force_limit());
    w.SetSteering(0.4189);
    for (int k = 0; k < 400; ++k) w.Step(1);
  } catch (const PhysicsWarning& e) {
    warned = true;
    EXPECT_EQ(e.kind(), mjWARN_BADQACC);
    EXPECT_NE(std::string(e.what()).find("bad number in qacc"), std::string::npos) << e.what();
  } catch (const PhysicsUnstable& e) {
    // the physics guard sees the divergence (thousands of m/s) steps before MuJoCo's NaN
    warned = true;
    EXPECT_GT(e.sim_time(), 0.0);
    EXPECT_NE(e.detail().find("the car moves at"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(warned);
}

}  // namespace
}  // namespace ddp::twin
