// MuJoCo's errors throw instead of waiting for Enter; warnings print and return.
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include <stdexcept>
#include <string>

#include "bodyfollow/sim/mujoco_errors.hpp"
#include "bodyfollow/sim/mujoco_model.hpp"

namespace bodyfollow::sim {
namespace {

TEST(MujocoErrors, AnErrorThrowsWithMujocosMessage) {
  install_mujoco_error_handlers();
  try {
    mju_error_i("bad thing %d", 7);
    FAIL() << "mju_error returned";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("MuJoCo error: bad thing 7"), std::string::npos)
        << e.what();
  }
}

TEST(MujocoErrors, AWarningReturns) {
  install_mujoco_error_handlers();
  ::testing::internal::CaptureStderr();
  mju_warning("just a warning");
  const std::string printed = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(printed.find("MuJoCo warning: just a warning"), std::string::npos) << printed;
}

TEST(MujocoErrors, LoadingInstallsTheHandlers) {
  (void)load_model_string("<mujoco><worldbody/></mujoco>", "empty.xml");
  EXPECT_NE(mju_user_error, nullptr);
  EXPECT_NE(mju_user_warning, nullptr);
}

}  // namespace
}  // namespace bodyfollow::sim
