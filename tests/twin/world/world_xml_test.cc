#include "twin/world/world_xml.h"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <memory>

#include "tests/twin/mujoco_test_fixture.h"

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
      {{"ped", AgentKind::kPedestrian, 0.3, 0.4}, {"car", AgentKind::kCar, 0.58, 0.31}});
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

TEST_F(WorldXmlTest, OnlyTheGroundOfEachSceneCollides) {
  for (const char* scene : {"street", "intersection"}) {
    std::string error;
    mjModel* m = Load(ComposeWorldXml(Models() / "car.xml", Scene(scene), {}), &error);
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
  mjModel* m = Load(ComposeWorldXml(dir / "car.xml", dir / "scenes" / "street.xml", {}), &error);
  EXPECT_NE(m, nullptr) << error;
  if (m) mj_deleteModel(m);
}

}  // namespace
}  // namespace ddp::twin
