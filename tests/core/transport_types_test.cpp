// The values that cross a network or a ROS bridge are plain: trivially copyable (bytes can
// be copied as they are), standard layout, no pointers or heap.
#include <gtest/gtest.h>

#include <cstring>
#include <type_traits>

#include "bodyfollow/core/controller.hpp"

namespace bodyfollow::core {
namespace {

template <class T>
constexpr bool plain = std::is_trivially_copyable_v<T>&& std::is_standard_layout_v<T>;

static_assert(plain<OperatorInput>);
static_assert(plain<RobotState>);
static_assert(plain<Perception>);
static_assert(plain<Commands>);
static_assert(plain<PressEvents>);
static_assert(plain<Explanation>);
static_assert(plain<StepResult>);
static_assert(plain<ControllerState>);

TEST(TransportTypes, AreCopyableAsBytes) {
  Commands a;
  a.base.vx = 0.1;
  a.arms[1].mode = ArmMode::homing;
  Commands b;
  std::memcpy(&b, &a, sizeof a);
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace bodyfollow::core
