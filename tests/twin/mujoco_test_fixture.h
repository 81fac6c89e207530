#pragma once

// A fixture that fails any test during which MuJoCo sent a warning (as MuJoCo's own engine
// tests do), and helpers shared by the twin's tests.

#include <gtest/gtest.h>

#include <filesystem>

#include "twin/io/model_paths.h"
#include "twin/world/mujoco_errors.h"

namespace ddp::twin::testing {

class MujocoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    InstallMujocoHandlers();
    warnings_before_ = MujocoWarningCount();
  }
  void TearDown() override {
    EXPECT_EQ(MujocoWarningCount(), warnings_before_)
        << "MuJoCo warned during the test: " << LastMujocoWarning();
  }
  static std::filesystem::path Models() { return ModelsDir(); }
  static std::filesystem::path Scene(const char* name) {
    return ModelsDir() / "scenes" / (std::string(name) + ".xml");
  }

 private:
  long warnings_before_ = 0;
};

}  // namespace ddp::twin::testing
