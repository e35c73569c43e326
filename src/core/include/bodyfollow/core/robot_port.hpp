#pragma once
// RobotPort: the transport-neutral boundary between the control loop and a robot (the MuJoCo
// simulation today, a ROS 1 bridge later). Plain values only: nothing here names a simulator,
// a message type or a transport. Joint values are stored in the fixed PAL joint order of
// kPortJointNames, so a tick copies arrays and never allocates.
//
// Time: the port never reads a clock. `advance(dt)` is the only way time passes on a
// simulated robot; a real robot's port returns from `advance` when its next state is in.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace bodyfollow::core {

// The commanded joints (wheels are not: the base is commanded by a twist), PAL names.
inline constexpr std::array<std::string_view, 21> kPortJointNames{
    "torso_lift_joint",
    "head_1_joint",
    "head_2_joint",
    "arm_left_1_joint",
    "arm_left_2_joint",
    "arm_left_3_joint",
    "arm_left_4_joint",
    "arm_left_5_joint",
    "arm_left_6_joint",
    "arm_left_7_joint",
    "arm_right_1_joint",
    "arm_right_2_joint",
    "arm_right_3_joint",
    "arm_right_4_joint",
    "arm_right_5_joint",
    "arm_right_6_joint",
    "arm_right_7_joint",
    "gripper_left_right_finger_joint",
    "gripper_left_left_finger_joint",
    "gripper_right_right_finger_joint",
    "gripper_right_left_finger_joint",
};
inline constexpr std::size_t kPortJointCount = kPortJointNames.size();

// Indices into kPortJointNames (arm joint k of a side: arm_first + k).
namespace port_joint {
inline constexpr std::size_t torso = 0;
inline constexpr std::size_t head_pan = 1;
inline constexpr std::size_t head_tilt = 2;
inline constexpr std::size_t arm_left_first = 3;
inline constexpr std::size_t arm_right_first = 10;
inline constexpr std::size_t gripper_left_first = 17;  // then the left finger at +1
inline constexpr std::size_t gripper_right_first = 19;
}  // namespace port_joint

using PortJointArray = std::array<double, kPortJointCount>;

// Measured joints, in kPortJointNames order: rad or m, rad/s or m/s, N·m or N.
struct JointStates {
  double stamp = 0.0;  // s, robot time of the measurement
  PortJointArray position{};
  PortJointArray velocity{};
  PortJointArray effort{};
};

// Pose of base_footprint in odom (planar) and its twist expressed in base_footprint.
struct BaseOdometryState {
  double stamp = 0.0;  // s
  double x = 0.0;      // m
  double y = 0.0;      // m
  double yaw = 0.0;    // rad
  double vx = 0.0;     // m/s, forward
  double vy = 0.0;     // m/s, left
  double wz = 0.0;     // rad/s, counter-clockwise seen from above
};

// Base twist command in base_footprint. The port applies the robot's velocity and
// acceleration limits; `timeout` after the last command it ramps the base to a stop.
struct BaseTwistCommand {
  double vx = 0.0;  // m/s
  double vy = 0.0;  // m/s
  double wz = 0.0;  // rad/s
  friend bool operator==(const BaseTwistCommand&, const BaseTwistCommand&) = default;
};

// Position targets for the torso, head and arms (kPortJointNames order; fingers ignored
// here, see GripperTargets). The port moves towards them within each joint's velocity limit.
struct JointTargets {
  PortJointArray position{};
  friend bool operator==(const JointTargets&, const JointTargets&) = default;
};

// Per-gripper finger opening target (each finger, 0 closed … 0.045 m open) and force limit.
struct GripperTarget {
  double finger_position = 0.0;  // m
  double max_force = 16.0;       // N per finger, at most the robot's own limit
  friend bool operator==(const GripperTarget&, const GripperTarget&) = default;
};
struct GripperTargets {
  GripperTarget left;
  GripperTarget right;
  friend bool operator==(const GripperTargets&, const GripperTargets&) = default;
};

// A planar laser scan, as sensor_msgs/LaserScan: ranges[i] is at angle_min + i·angle_increment
// in the laser frame; a ray that hits nothing within range_max reads +infinity.
struct LaserScan {
  double stamp = 0.0;  // s
  double angle_min = 0.0;
  double angle_increment = 0.0;
  double range_min = 0.0;
  double range_max = 0.0;
  std::vector<float> ranges;  // sized once by the port, refilled in place
};

// A packed 8-bit RGB image, row 0 at the top (ROS "rgb8").
struct RgbImage {
  double stamp = 0.0;  // s
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width·height·3, sized once by the port
};

enum class LaserId : std::uint8_t { front = 0, rear = 1 };

enum class PortStatus : std::uint8_t {
  ok = 0,
  unavailable = 1,  // this port has no such sensor, or it failed at set-up
  stale = 2,        // no new data since the last read
};

class RobotPort {
 public:
  virtual ~RobotPort() = default;

  // State (non-allocating reads into caller storage).
  virtual void read_joint_states(JointStates& out) const = 0;
  virtual void read_odometry(BaseOdometryState& out) const = 0;
  [[nodiscard]] virtual double time() const = 0;  // s, robot time

  // Commands (kept until replaced).
  virtual void send_base_twist(const BaseTwistCommand& command) = 0;
  virtual void send_joint_targets(const JointTargets& targets) = 0;
  virtual void send_gripper_targets(const GripperTargets& targets) = 0;

  // Sensors. `out` must be sized by a previous read (the first read may allocate).
  virtual PortStatus read_laser(LaserId id, LaserScan& out) = 0;
  virtual PortStatus read_head_camera(RgbImage& out) = 0;

  // Let `dt` seconds of robot time pass (one control period).
  virtual void advance(double dt) = 0;

 protected:
  RobotPort() = default;
  RobotPort(const RobotPort&) = default;
  RobotPort& operator=(const RobotPort&) = default;
};

}  // namespace bodyfollow::core
