#pragma once
// The robot's MJCF, generated from the URDF (the single source of truth for the robot):
// MuJoCo compiles the URDF with every link kept as its own body (no static fusion), and this
// generator writes that compiled tree back out at full double precision, adding what a URDF
// cannot say: the planar base joints (x, y, yaw), actuators, the head camera, collision
// classes and the self-contact exclusions of models/tiago_dual_omni/README.md.
// See docs/simulation.md ("Robot model").
#include <filesystem>
#include <string>

namespace bodyfollow::sim {

// Names the generated model adds beyond the URDF.
inline constexpr const char* kBaseJointX = "base_x_joint";      // slide along odom x
inline constexpr const char* kBaseJointY = "base_y_joint";      // slide along odom y
inline constexpr const char* kBaseJointYaw = "base_yaw_joint";  // hinge about odom z
inline constexpr const char* kHeadCameraName = "head_front_camera";
inline constexpr const char* kHeadCameraBody = "head_front_camera_rgb_optical_frame";
// <custom><numeric name="velocity_limit:<joint>"> holds each servoed joint's URDF velocity
// limit (rad/s or m/s), which MJCF has no attribute for.
inline constexpr const char* kVelocityLimitPrefix = "velocity_limit:";

// Collision classes (contype / conaffinity bits): the robot never touches the floor (its
// base moves on planar joints, as in PAL's Gazebo model), everything else does.
inline constexpr int kRobotCollisionBits = 1;
inline constexpr int kFloorCollisionBits = 2;
inline constexpr int kObjectCollisionBits = 3;
inline constexpr int kRobotGeomGroup = 2;  // lasers skip this group

// Head camera: 640×480, 63° horizontal field of view (facts §4).
inline constexpr int kHeadCameraWidth = 640;
inline constexpr int kHeadCameraHeight = 480;
inline constexpr double kHeadCameraHorizontalFov = 63.0 * 3.141592653589793 / 180.0;  // rad

// MJCF text of the robot for `urdf_path`. Throws std::runtime_error if MuJoCo or urdfdom
// reject the URDF.
[[nodiscard]] std::string generate_robot_mjcf(const std::filesystem::path& urdf_path);

// The shipped files: models/tiago_dual_omni/tiago_dual_omni.urdf and its generated .xml.
[[nodiscard]] std::filesystem::path robot_urdf_path(const std::filesystem::path& source_dir);
[[nodiscard]] std::filesystem::path robot_mjcf_path(const std::filesystem::path& source_dir);

}  // namespace bodyfollow::sim
