#include "twin/io/model_paths.h"

#include <gtest/gtest.h>
#include "tests/test_paths.h"

namespace ddp::twin {
namespace {

namespace fs = std::filesystem;

TEST(ModelPathsTest, FindsTheModelsBesideTheBinaryFromAnyWorkingDirectory) {
  const fs::path before = fs::current_path();
  fs::current_path(fs::temp_directory_path());
  const fs::path models = ModelsDir();
  fs::current_path(before);
  EXPECT_TRUE(fs::exists(models / "car.xml"));
  // tests run from build/bin, so the binary's ../../models is the source tree's
  EXPECT_TRUE(fs::equivalent(models, ddp::test::SourceDir() / "models"));
}

TEST(ModelPathsTest, ShippedScenesResolve) {
  const fs::path models = ModelsDir();
  EXPECT_EQ(ScenePath(models, "street"), models / "scenes" / "street.xml");
  EXPECT_EQ(ScenePath(models, "intersection"), models / "scenes" / "intersection.xml");
}

TEST(ModelPathsTest, UnknownOrUnsafeScenesAreRejectedWithTheKnownOnes) {
  const fs::path models = ModelsDir();
  try {
    ScenePath(models, "highway");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("highway"), std::string::npos);
    EXPECT_NE(what.find("intersection, street"), std::string::npos) << what;
  }
  EXPECT_THROW(ScenePath(models, "../car"), std::invalid_argument);
  EXPECT_THROW(ScenePath(models, ""), std::invalid_argument);
}

}  // namespace
}  // namespace ddp::twin
