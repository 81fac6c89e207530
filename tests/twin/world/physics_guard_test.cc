// The physics guard at run time (twin/world/physics_guard.h): a car state no physical run reaches
// (faster than 100 m/s, spinning faster than 1000 rad/s, 1e4 m away, NaN) ends the run with
// PhysicsUnstable naming the simulated time; the car's ordinary states pass.

#include "twin/world/physics_guard.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "tests/twin/mujoco_test_fixture.h"
#include "twin/world/world.h"

namespace ddp::twin {
namespace {

class PhysicsGuardTest : public testing::MujocoTest {
 protected:
  PhysicsGuardTest() : world_(Models(), Scene("street"), {}) {}
  int Car() const { return mj_name2id(&world_.model(), mjOBJ_BODY, "car"); }
  // The PhysicsUnstable message of checking the car in d ("" if none).
  std::string ErrorOf(const mjData& d) const {
    try {
      CheckFreeBody(world_.model(), d, Car(), "the car");
    } catch (const PhysicsUnstable& e) {
      return e.what();
    }
    return "";
  }
  World world_;
};

TEST_F(PhysicsGuardTest, OrdinaryStatesPass) {
  world_.Reset({0.0, -0.3, 0.0}, 5.0);  // the car's top speed
  world_.Step(50);
  EXPECT_EQ(ErrorOf(world_.data()), "");
}

TEST_F(PhysicsGuardTest, StatesNoRunReachesAreRefusedWithTheTime) {
  world_.Reset({0.0, -0.3, 0.0}, 1.0);
  world_.Step(5);
  mjData* d = mj_copyData(nullptr, &world_.model(), &world_.data());
  const int v = world_.model().jnt_dofadr[world_.model().body_jntadr[Car()]];
  const int q = world_.model().jnt_qposadr[world_.model().body_jntadr[Car()]];
  d->qvel[v] = 463.1;
  EXPECT_EQ(ErrorOf(*d),
            "the simulation diverged at t = 0.010 s: the car moves at 463.1 m/s (bound 100 m/s); "
            "the run cannot be trusted");
  d->qvel[v] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(ErrorOf(*d).find("moves at nan m/s"), std::string::npos) << ErrorOf(*d);
  d->qvel[v] = 1.0;
  d->qvel[v + 5] = 2000.0;
  EXPECT_NE(ErrorOf(*d).find("spins at 2000 rad/s"), std::string::npos) << ErrorOf(*d);
  d->qvel[v + 5] = 0.0;
  d->qpos[q] = 2e4;
  EXPECT_NE(ErrorOf(*d).find("2e+04 m from the origin"), std::string::npos) << ErrorOf(*d);
  mj_deleteData(d);
}

TEST_F(PhysicsGuardTest, WorldStepEndsOnTheStepTheCarDiverges) {
  world_.Reset({0.0, -0.3, 0.0}, 150.0);  // as a contact that exploded leaves it
  try {
    world_.Step(1);
    ADD_FAILURE() << "no PhysicsUnstable";
  } catch (const PhysicsUnstable& e) {
    EXPECT_NEAR(e.sim_time(), 0.002, 1e-12);  // the first step, not later
    EXPECT_NE(e.detail().find("the car moves at "), std::string::npos) << e.detail();
  }
}

}  // namespace
}  // namespace ddp::twin
