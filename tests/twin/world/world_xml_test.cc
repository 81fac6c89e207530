#include "twin/world/world_xml.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>

#include "tests/twin/mujoco_test_fixture.h"
#include "twin/car/car_config.h"

namespace ddp::twin {
namespace {

namespace fs = std::filesystem;

class WorldXmlTest : public testing::MujocoTest {
 protected:
  // loads the composed text the way World does (in-memory file, absolute includes)
  static mjModel* Load(const std::string& xml, std::string* error) {
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    mj_makeEmptyFileVFS(vfs.get(), "w.xml", static_cast<int>(xml.size()));
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "w.xml")], xml.data(), xml.size());
    char buf[1024] = "";
    mjModel* m = mj_loadXML("w.xml", vfs.get(), buf, sizeof buf);
    mj_deleteVFS(vfs.get());
    *error = buf;
    return m;
  }
};

TEST_F(WorldXmlTest, AgentsBecomeMocapBoxesOfTheirFootprint) {
  const std::string xml = ComposeWorldXml(
      Models() / "car.xml", Scene("street"),
      {{"ped", AgentKind::kPedestrian, 0.3, 0.4}, {"car", AgentKind::kCar, 0.58, 0.31}}, 0.1);
  std::string error;
  mjModel* m = Load(xml, &error);
  ASSERT_NE(m, nullptr) << error;
  EXPECT_EQ(m->nmocap, 2);
  const int g0 = mj_name2id(m, mjOBJ_GEOM, AgentBodyName(0).c_str());
  const int g1 = mj_name2id(m, mjOBJ_GEOM, AgentBodyName(1).c_str());
  ASSERT_GE(g0, 0);
  ASSERT_GE(g1, 0);
  EXPECT_EQ(m->geom_type[g0], mjGEOM_BOX);
  EXPECT_DOUBLE_EQ(m->geom_size[3 * g0], 0.15);
  EXPECT_DOUBLE_EQ(m->geom_size[3 * g0 + 1], 0.2);
  EXPECT_DOUBLE_EQ(m->geom_size[3 * g0 + 2], 0.85);  // 1.7 m tall, standing on z = 0
  EXPECT_DOUBLE_EQ(m->geom_pos[3 * g0 + 2], 0.85);
  EXPECT_DOUBLE_EQ(m->geom_size[3 * g1 + 2], 0.1);
  EXPECT_GE(m->body_mocapid[m->geom_bodyid[g0]], 0);
  // contact bits: agents meet the ego's wheels and chassis, not the ground or each other
  const int ground = mj_name2id(m, mjOBJ_GEOM, "ground");
  const int chassis = mj_name2id(m, mjOBJ_GEOM, "chassis");
  const int tyre = mj_name2id(m, mjOBJ_GEOM, "fl_tyre");
  auto collide = [m](int a, int b) {
    return (m->geom_contype[a] & m->geom_conaffinity[b]) ||
           (m->geom_contype[b] & m->geom_conaffinity[a]);
  };
  EXPECT_TRUE(collide(g0, chassis));
  EXPECT_TRUE(collide(g0, tyre));
  EXPECT_FALSE(collide(g0, ground));
  EXPECT_FALSE(collide(g0, g1));
  EXPECT_FALSE(collide(chassis, tyre));
  EXPECT_TRUE(collide(chassis, ground));
  EXPECT_TRUE(collide(tyre, ground));
  mj_deleteModel(m);
}

// The lowest and highest z of a body's visual geoms (every group but the hidden collision
// group 3), from their world poses after mj_forward: the height a viewer sees.
std::array<double, 2> VisualZExtent(const mjModel* m, const mjData* d, int body) {
  double lo = INFINITY, hi = -INFINITY;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != body || m->geom_group[g] == 3) continue;
    const mjtNum* r = d->geom_xmat + 9 * g;  // row 2: the world z of each local axis
    const mjtNum* sz = m->geom_size + 3 * g;
    double half = 0.0;
    switch (m->geom_type[g]) {
      case mjGEOM_SPHERE:
        half = sz[0];
        break;
      case mjGEOM_CAPSULE:  // local z is the axis
        half = sz[0] + sz[1] * std::abs(r[8]);
        break;
      case mjGEOM_CYLINDER:
        half = sz[0] * std::sqrt(std::max(0.0, 1.0 - r[8] * r[8])) + sz[1] * std::abs(r[8]);
        break;
      case mjGEOM_BOX:
        half = sz[0] * std::abs(r[6]) + sz[1] * std::abs(r[7]) + sz[2] * std::abs(r[8]);
        break;
      default:
        ADD_FAILURE() << "unexpected geom type " << m->geom_type[g];
    }
    lo = std::min(lo, d->geom_xpos[3 * g + 2] - half);
    hi = std::max(hi, d->geom_xpos[3 * g + 2] + half);
  }
  return {lo, hi};
}

// A world nobody draws: each agent is its collision box alone (WorldOptions::visual_bodies)
TEST_F(WorldXmlTest, WithoutVisualBodiesAnAgentIsItsCollisionBoxAlone) {
  const std::vector<AgentBody> agents = {{"ped", AgentKind::kPedestrian, 0.3, 0.3},
                                         {"car", AgentKind::kCar, 0.58, 0.31}};
  std::string error;
  mjModel* drawn =
      Load(ComposeWorldXml(Models() / "car.xml", Scene("street"), agents, 0.1), &error);
  ASSERT_NE(drawn, nullptr) << error;
  mjModel* bare =
      Load(ComposeWorldXml(Models() / "car.xml", Scene("street"), agents, 0.1, false), &error);
  ASSERT_NE(bare, nullptr) << error;
  for (int i = 0; i < 2; ++i) {
    const int body = mj_name2id(bare, mjOBJ_BODY, AgentBodyName(i).c_str());
    ASSERT_GE(body, 0);
    EXPECT_EQ(bare->body_geomnum[body], 1) << "agent " << i;
    const int box = mj_name2id(bare, mjOBJ_GEOM, AgentBodyName(i).c_str());
    ASSERT_GE(box, 0);
    EXPECT_EQ(bare->geom_bodyid[box], body);
    EXPECT_GT(bare->geom_contype[box], 0);
  }
  EXPECT_GT(drawn->ngeom, bare->ngeom);
  EXPECT_EQ(drawn->nbody, bare->nbody);  // the same bodies, so the same physics
  mj_deleteModel(bare);
  mj_deleteModel(drawn);
}

TEST_F(WorldXmlTest, AgentsAreDrawnToTheWorldsScaleAndNeverCollideWithTheirLooks) {
  const double scale = LoadCarConfig(Models() / "car.yaml").geometry.world_scale;
  const std::string xml = ComposeWorldXml(
      Models() / "car.xml", Scene("street"),
      {{"ped", AgentKind::kPedestrian, 0.3, 0.3}, {"car", AgentKind::kCar, 0.58, 0.31}}, scale);
  std::string error;
  mjModel* m = Load(xml, &error);
  ASSERT_NE(m, nullptr) << error;
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  // a standing adult 1.7 m and a passenger car 1.5 m tall, at the car's scale (±20 %)
  const double expected[2] = {1.7 * scale, 1.5 * scale};
  for (int i = 0; i < 2; ++i) {
    const int body = mj_name2id(m, mjOBJ_BODY, AgentBodyName(i).c_str());
    ASSERT_GE(body, 0);
    const std::array<double, 2> z = VisualZExtent(m, d, body);
    EXPECT_NEAR(z[0], 0.0, 1e-9) << "agent " << i << " stands on the ground";
    EXPECT_NEAR(z[1] - z[0], expected[i], 0.2 * expected[i]) << "agent " << i;
    int shapes = 0;
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] != body || m->geom_group[g] == 3) continue;
      ++shapes;
      EXPECT_EQ(m->geom_contype[g], 0);
      EXPECT_EQ(m->geom_conaffinity[g], 0);
    }
    EXPECT_GE(shapes, i == 0 ? 2 : 6);  // a body and a head; a body, cabin, glass, 4 wheels
  }
  // a pedestrian's body is a capsule with a sphere head; a car has four cylinder wheels
  const int ped_head = mj_name2id(m, mjOBJ_GEOM, "agent0_head");
  ASSERT_GE(ped_head, 0);
  EXPECT_EQ(m->geom_type[ped_head], mjGEOM_SPHERE);
  EXPECT_EQ(m->geom_type[mj_name2id(m, mjOBJ_GEOM, "agent0_paint")], mjGEOM_CAPSULE);
  for (int w = 0; w < 4; ++w) {
    const int g = mj_name2id(m, mjOBJ_GEOM, ("agent1_wheel" + std::to_string(w)).c_str());
    ASSERT_GE(g, 0);
    EXPECT_EQ(m->geom_type[g], mjGEOM_CYLINDER);
  }
  // the collision box alone weighs: the looks add nothing to a body's mass
  const int box = mj_name2id(m, mjOBJ_GEOM, AgentBodyName(0).c_str());
  EXPECT_DOUBLE_EQ(
      m->body_mass[m->geom_bodyid[box]],
      1000.0 * 8.0 * m->geom_size[3 * box] * m->geom_size[3 * box + 1] * m->geom_size[3 * box + 2]);
  EXPECT_EQ(m->geom_group[box], 3);
  mj_deleteData(d);
  mj_deleteModel(m);
}

TEST_F(WorldXmlTest, OnlyTheGroundOfEachSceneCollides) {
  for (const char* scene : {"street", "intersection"}) {
    std::string error;
    mjModel* m = Load(ComposeWorldXml(Models() / "car.xml", Scene(scene), {}, 0.1), &error);
    ASSERT_NE(m, nullptr) << error;
    int colliding_static = 0;
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] != 0) continue;  // the scene is all in the world body
      if (m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0) {
        ++colliding_static;
        EXPECT_STREQ(mj_id2name(m, mjOBJ_GEOM, g), "ground");
      }
    }
    EXPECT_EQ(colliding_static, 1) << scene;
    mj_deleteModel(m);
  }
}

TEST_F(WorldXmlTest, PathsWithXmlSpecialCharactersAreEscaped) {
  const fs::path dir = fs::path(::testing::TempDir()) / "ddplan & \"quoted\" <models>";
  fs::create_directories(dir / "scenes");
  fs::copy_file(Models() / "car.xml", dir / "car.xml", fs::copy_options::overwrite_existing);
  fs::copy_file(Scene("street"), dir / "scenes" / "street.xml",
                fs::copy_options::overwrite_existing);
  std::string error;
  mjModel* m =
      Load(ComposeWorldXml(dir / "car.xml", dir / "scenes" / "street.xml", {}, 0.1), &error);
  EXPECT_NE(m, nullptr) << error;
  if (m) mj_deleteModel(m);
}

}  // namespace
}  // namespace ddp::twin
