#include "twin/world/mujoco_errors.h"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <string>

namespace ddp::twin {
namespace {

TEST(MujocoErrorsTest, ErrorsThrowInsteadOfExiting) {
  InstallMujocoHandlers();
  try {
    mju_error("deliberate failure");
    FAIL() << "mju_error returned";
  } catch (const MujocoError& e) {
    EXPECT_NE(std::string(e.what()).find("deliberate failure"), std::string::npos);
  }
}

TEST(MujocoErrorsTest, WarningsAreCountedAndKept) {
  InstallMujocoHandlers();
  const long before = MujocoWarningCount();
  mju_warning("deliberate warning");
  EXPECT_EQ(MujocoWarningCount(), before + 1);
  EXPECT_NE(LastMujocoWarning().find("deliberate warning"), std::string::npos);
}

TEST(MujocoErrorsTest, ContactBufferFullBecomesAPhysicsWarning) {
  InstallMujocoHandlers();
  // three spheres on a plane but room for one contact
  const char* xml =
      "<mujoco><size nconmax=\"1\"/><worldbody><geom type=\"plane\" size=\"5 5 .1\"/>"
      "<body pos=\"0 0 .09\"><freejoint/><geom type=\"sphere\" size=\".1\"/></body>"
      "<body pos=\"1 0 .09\"><freejoint/><geom type=\"sphere\" size=\".1\"/></body>"
      "<body pos=\"2 0 .09\"><freejoint/><geom type=\"sphere\" size=\".1\"/></body>"
      "</worldbody></mujoco>";
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  mj_makeEmptyFileVFS(vfs.get(), "full.xml", static_cast<int>(std::strlen(xml)));
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "full.xml")], xml, std::strlen(xml));
  char error[512] = "";
  mjModel* m = mj_loadXML("full.xml", vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  ASSERT_NE(m, nullptr) << error;
  mjData* d = mj_makeData(m);
  EXPECT_NO_THROW(ThrowOnPhysicsWarning(*d));
  mj_step(m, d);
  try {
    ThrowOnPhysicsWarning(*d);
    ADD_FAILURE() << "no PhysicsWarning";
  } catch (const PhysicsWarning& e) {
    EXPECT_EQ(e.kind(), mjWARN_CONTACTFULL);
    EXPECT_NE(std::string(e.what()).find("contact buffer full"), std::string::npos);
    EXPECT_DOUBLE_EQ(e.sim_time(), d->time);
  }
  mj_deleteData(d);
  mj_deleteModel(m);
}

TEST(MujocoErrorsTest, LoadErrorNamesTheFile) {
  const ModelLoadError e("/some/where/car.xml", "XML Error: bad attribute");
  EXPECT_EQ(e.file(), "/some/where/car.xml");
  EXPECT_NE(std::string(e.what()).find("/some/where/car.xml"), std::string::npos);
  EXPECT_NE(std::string(e.what()).find("bad attribute"), std::string::npos);
}

TEST(MujocoErrorsTest, EveryWarningKindHasAName) {
  for (int i = 0; i < mjNWARNING; ++i) {
    EXPECT_EQ(WarningName(static_cast<mjtWarning>(i)).find("unknown"), std::string::npos);
  }
}

}  // namespace
}  // namespace ddp::twin
