// The twin's bad input (twin/io/input_error.h) is the planner's InputError, so `twin` exits 2
// for it and nothing else: every error type that reports the user's input is or derives from
// it, a failure of the run (a write that fails) does not.

#include "twin/io/input_error.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <type_traits>

#include "planner/core/input_error.h"
#include "planner/core/problem_validation.h"
#include "twin/car/car_link.h"
#include "twin/clip/clip_session.h"
#include "twin/io/output_files.h"
#include "twin/io/shard_spec.h"
#include "twin/io/yaml_fields.h"
#include "twin/report/report_command.h"

namespace ddp::twin {
namespace {

TEST(InputErrorTest, EveryInputErrorTypeIsThePlannersInputError) {
  static_assert(std::is_same_v<planner::InputError, InputError>);
  static_assert(std::is_base_of_v<planner::InputError, planner::ValidationError>);
  static_assert(std::is_base_of_v<InputError, OutputPathError>);
  static_assert(std::is_base_of_v<InputError, BridgeSetupError>);
  static_assert(std::is_base_of_v<InputError, ReportUsageError>);
  static_assert(!std::is_base_of_v<planner::InputError, OutputWriteError>);
}

TEST(InputErrorTest, OptionsAndFieldsThrowIt) {
  EXPECT_THROW(ParseShard("3/2"), planner::InputError);
  EXPECT_THROW(BridgeSpec::Parse("usb"), planner::InputError);
  ClipRequest size;
  size.clip = "a.mp4";
  size.size = "641x480";
  EXPECT_THROW(ParseClipRequest(size), planner::InputError);
  ClipRequest camera;
  camera.camera = "drone";
  EXPECT_THROW(ParseClipRequest(camera), planner::InputError);
  EXPECT_THROW(Field::Parse("a: [1, 2", "f.yaml"), planner::InputError);
  EXPECT_THROW(Field::Parse("a: 1", "f.yaml").Get("b"), planner::InputError);
}

}  // namespace
}  // namespace ddp::twin
