#pragma once
// The simulated TIAGo++ OMNI behind core::RobotPort. Time is owned by the simulation: it
// advances only in advance(dt), in whole physics steps, and never reads the wall clock, so
// one seed and one command sequence give one trajectory, bit for bit. Real-time pacing is a
// separate concern (realtime_pacer.hpp).
//
// Servo behaviour (docs/simulation.md): the port moves each joint's setpoint towards its
// target within the joint's URDF velocity limit (torso 0.07 m/s, head 3 rad/s, arms
// 1.76–2.35 rad/s, fingers 0.05 m/s); MuJoCo's PD actuators track the setpoint within the
// URDF effort limits; gravity and Coriolis loads on the servoed joints are compensated, as
// PAL's position controllers do. The base twist is ramped within BaseLimits.
#include <array>
#include <filesystem>
#include <memory>
#include <random>
#include <string>

#include "bodyfollow/core/robot_port.hpp"
#include "bodyfollow/sim/base_laser.hpp"
#include "bodyfollow/sim/contact_prefilter.hpp"
#include "bodyfollow/sim/mujoco_model.hpp"
#include "bodyfollow/sim/pinch_noslip.hpp"
#include "bodyfollow/sim/sim_config.hpp"

namespace bodyfollow::sim {

class HeadCamera;

class MujocoRobot final : public core::RobotPort {
 public:
  // `scene_mjcf` is a scene from models/scenes/ (or the bare robot MJCF). Throws with the
  // file and the reason when the model does not load or lacks a robot joint.
  MujocoRobot(const std::filesystem::path& scene_mjcf, const SimConfig& config);
  MujocoRobot(ModelPtr model, const SimConfig& config);
  ~MujocoRobot() override;
  MujocoRobot(const MujocoRobot&) = delete;
  MujocoRobot& operator=(const MujocoRobot&) = delete;

  void read_joint_states(core::JointStates& out) const override;
  void read_odometry(core::BaseOdometryState& out) const override;
  [[nodiscard]] double time() const override { return data_->time; }

  void send_base_twist(const core::BaseTwistCommand& command) override;
  void send_joint_targets(const core::JointTargets& targets) override;
  void send_gripper_targets(const core::GripperTargets& targets) override;

  core::PortStatus read_laser(core::LaserId id, core::LaserScan& out) override;
  // Renders on demand (the first call creates the GL context: EGL, else OSMesa).
  core::PortStatus read_head_camera(core::RgbImage& out) override;

  void advance(double dt) override;

  // True when the last command asked for more than a limit allows (it was clamped).
  [[nodiscard]] bool last_command_clamped() const { return clamped_; }
  // Why the camera is unavailable ("" when it works or was not asked for yet).
  [[nodiscard]] const std::string& camera_error() const { return camera_error_; }
  // Name of the GL back end of the camera ("egl" or "osmesa"), "" before the first render.
  [[nodiscard]] std::string camera_backend() const;

  [[nodiscard]] const mjModel& model() const { return *model_; }
  [[nodiscard]] const mjData& data() const { return *data_; }
  // Scenes and tests may place objects: call mj_forward-dependent reads only after advance().
  [[nodiscard]] mjData& mutable_data() { return *data_; }

 private:
  void step_once();
  void update_base_control(double dt);
  void cast_lasers();

  ModelPtr model_;
  DataPtr data_;
  ContactPairTable pair_table_;  // of model_, published around the steps (contact_prefilter.hpp)
  SimConfig config_;
  std::mt19937_64 rng_;
  PinchNoslip pinch_noslip_;

  struct ServoJoint {
    int qpos = -1;
    int dof = -1;
    int actuator = -1;
    double lower = 0.0, upper = 0.0, max_velocity = 0.0;
  };
  std::array<ServoJoint, core::kPortJointCount> joints_{};
  core::PortJointArray target_{};     // latest command, within limits
  core::PortJointArray setpoint_{};   // rate-limited towards target_, sent to the actuators
  core::PortJointArray max_force_{};  // per joint (fingers: the gripper command's limit)
  std::array<int, 3> base_qpos_{}, base_dof_{}, base_actuator_{};

  core::BaseTwistCommand base_target_{};
  core::BaseTwistCommand base_twist_{};  // ramped, in base_footprint
  double base_command_time_ = 0.0;
  bool clamped_ = false;
  double pending_time_ = 0.0;

  std::array<BaseLaser, 2> lasers_;
  std::array<core::LaserScan, 2> scans_;
  std::array<bool, 2> scan_fresh_{};
  double next_scan_time_ = 0.0;

  std::unique_ptr<HeadCamera> camera_;
  std::string camera_error_;
  bool camera_tried_ = false;
};

}  // namespace bodyfollow::sim
