#pragma once
// Settings of the simulated robot (config_schema.hpp style). Limits are TIAGo++ OMNI's
// (tiago_facts.md §3.1, ROS 1 TIAGo++ omni controller [D1]; §1 joint tables).
#include <array>
#include <cstdint>

namespace bodyfollow::sim {

struct BaseLimits {
  double linear_velocity = 1.0;         // m/s, each of vx, vy
  double linear_acceleration = 0.7;     // m/s²
  double angular_velocity = 1.396;      // rad/s
  double angular_acceleration = 1.396;  // rad/s²
  double command_timeout = 0.25;        // s without a command: ramp to a stop

  template <class V>
  void describe(V& v) {
    v.number("linear_velocity", linear_velocity, "m/s", 0.0, 1.0,
             "Largest |vx| and |vy| (omni base controller: 1.0 m/s).");
    v.number("linear_acceleration", linear_acceleration, "m/s^2", 0.0, 1.0,
             "Largest translational acceleration (TIAGo++ omni, ROS 1: 0.7 m/s^2).");
    v.number("angular_velocity", angular_velocity, "rad/s", 0.0, 2.09,
             "Largest |wz| (TIAGo++ omni, ROS 1: 80 deg/s = 1.396 rad/s).");
    v.number("angular_acceleration", angular_acceleration, "rad/s^2", 0.0, 2.09,
             "Largest angular acceleration (TIAGo++ omni, ROS 1: 1.396 rad/s^2).");
    v.number("command_timeout", command_timeout, "s", 0.0, 10.0,
             "Without a new twist for this long the base ramps to a stop (cmd_vel_timeout).");
  }
};

struct LaserConfig {
  bool enabled = true;
  int rays = 541;                           // over 270°: 0.5° apart
  double field_of_view = 4.71238898038469;  // rad, 270°
  double rate = 10.0;                       // Hz
  double range_min = 0.05;                  // m
  double range_max = 10.0;                  // m
  double noise_stddev = 0.0;                // m, Gaussian, from the seeded generator

  template <class V>
  void describe(V& v) {
    v.flag("enabled", enabled, "Cast the front and rear base laser scans.");
    v.integer("rays", rays, 200, 2000, "Rays per scan, evenly spread over the field of view.");
    v.number("field_of_view", field_of_view, "rad", 0.1, 6.2832,
             "Scan width, centred on the laser's x axis (SICK 561: 270 deg).");
    v.number("rate", rate, "Hz", 1.0, 100.0, "Scans per second (10 Hz as PAL's sensors).");
    v.number("range_min", range_min, "m", 0.0, 1.0, "Closest reported range.");
    v.number("range_max", range_max, "m", 1.0, 100.0, "Farther hits read +infinity.");
    v.number("noise_stddev", noise_stddev, "m", 0.0, 0.1,
             "Range noise (seeded; 0 for exact ranges).");
  }
};

struct SimConfig {
  double physics_timestep = 0.002;  // s
  std::uint64_t seed = 1;
  BaseLimits base;
  LaserConfig lasers;
  // Start pose of the joints in core::kPortJointNames order: PAL's TIAGo++ home pose
  // (torso 0.15, arms tucked, head level, fingers open 0.044).
  std::array<double, 21> initial_joints{0.15,    0.0,    0.0, -1.1,  1.4679, 2.714, 1.7095,
                                        -1.5708, 1.3898, 0.0, -1.1,  1.4679, 2.714, 1.7095,
                                        -1.5708, 1.3898, 0.0, 0.044, 0.044,  0.044, 0.044};
  std::array<double, 3> initial_base{0.0, 0.0, 0.0};  // x m, y m, yaw rad in odom
  // MuJoCo no-slip iterations on the steps where a gripper pinches a cloth particle (both
  // fingers touching it; pinch_noslip.hpp); 0: never.
  int pinch_noslip_iterations = 4;

  template <class V>
  void describe(V& v) {
    v.number("physics_timestep", physics_timestep, "s", 0.0001, 0.01,
             "MuJoCo step; the control period must be a multiple of it.");
    v.integer("seed", seed, 0, 1LL << 62, "Seed of every random choice in the simulation.");
    v.section("base", base, "Omni base velocity and acceleration limits.");
    v.section("lasers", lasers, "Front and rear base lasers.");
    v.numbers("initial_joints", initial_joints, "rad or m", -4.0, 4.0,
              "Start joint positions in RobotPort order (PAL home pose).");
    v.numbers("initial_base", initial_base, "m, m, rad", -100.0, 100.0,
              "Start pose of base_footprint in odom: x, y, yaw.");
    v.integer("pinch_noslip_iterations", pinch_noslip_iterations, 0, 100,
              "MuJoCo no-slip iterations while a gripper pinches a cloth particle (0: off).");
  }
};

}  // namespace bodyfollow::sim
