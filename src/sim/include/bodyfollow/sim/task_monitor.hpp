#pragma once
// Task events of a study scene, judged each tick from the MuJoCo state (docs/simulation.md,
// "Task events"):
//  - grasped:  the object touches both fingers of one gripper and its centre is at least
//              `lift_clearance` above where it last rested (lifted clear of its support);
//  - released: a grasped object has not touched both fingers of its gripper for
//              `release_time`;
//  - placed:   an object no gripper holds has been resting (centre speed below
//              `settle_speed` for `settle_time`) with its centre inside its target region,
//              and it has not fallen over (below);
//  - knocked_over: a rigid object no gripper holds has its own axis tilted more than
//              `knock_over_tilt` from vertical (emitted when that becomes true), outside
//              the container it belongs in: it fell;
//  - task_complete: every object of the scene is placed (emitted when that becomes true).
// The centre of a rigid object is its bottom centre + h/2 along its own axis; the cloth's is
// the mean of its particle bodies (its contacts are those of any particle). Construction resolves
// names and may throw; update() allocates nothing and never throws.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <mujoco/mujoco.h>

#include "bodyfollow/core/geometry.hpp"
#include "bodyfollow/sim/scene_description.hpp"

namespace bodyfollow::sim {

struct TaskMonitorConfig {
  double lift_clearance = 0.02;  // m
  double release_time = 0.05;    // s
  double settle_speed = 0.02;    // m/s
  double settle_time = 0.3;      // s
  double knock_over_tilt = 1.0;  // rad

  template <class V>
  void describe(V& v) {
    v.number("lift_clearance", lift_clearance, "m", 0.001, 0.5,
             "A held object counts as grasped once its centre is this far above where it last "
             "rested.");
    v.number("release_time", release_time, "s", 0.0, 2.0,
             "A grasped object is released after this long without both fingers touching it.");
    v.number("settle_speed", settle_speed, "m/s", 0.001, 1.0,
             "An object rests while its centre moves slower than this.");
    v.number("settle_time", settle_time, "s", 0.0, 5.0,
             "An object is placed after resting this long inside its target region.");
    v.number("knock_over_tilt", knock_over_tilt, "rad", 0.1, 1.6,
             "A bottle no gripper holds is knocked over once its axis tilts this far from "
             "vertical (a standing bottle that tilts past about 0.24 rad falls over); not inside "
             "the container it belongs in, where it may lie.");
  }
};

enum class TaskEventKind : std::uint8_t { grasped, released, placed, task_complete, knocked_over };
inline constexpr std::array<const char*, 5> kTaskEventNames{"grasped", "released", "placed",
                                                            "task_complete", "knocked_over"};

struct TaskEvent {
  TaskEventKind kind = TaskEventKind::grasped;
  int object = -1;                     // index into SceneDescription::objects (-1: task_complete)
  core::Side side = core::Side::left;  // grasped, released: the gripper; placed: the last
                                       // one that held it (left if none)
  double time = 0.0;                   // s, the update's time
};

class TaskMonitor {
 public:
  static constexpr std::size_t kMaxObjects = 8;

  // Throws std::invalid_argument if the model lacks an object's body or a finger, a target
  // is unknown, or the scene has more than kMaxObjects objects.
  TaskMonitor(const mjModel& model, const SceneDescription& scene,
              const TaskMonitorConfig& config = {});

  // Judges the state after a step at time t (s). Replaces events() with this update's.
  void update(const mjData& data, double t);

  // Events of the last update, in object order, task_complete last.
  [[nodiscard]] std::span<const TaskEvent> events() const { return {events_.data(), event_count_}; }
  [[nodiscard]] std::size_t object_count() const { return objects_.size(); }
  // World (odom) position of each object's centre at the last update, m.
  [[nodiscard]] std::span<const Vec3> object_positions() const {
    return {positions_.data(), objects_.size()};
  }
  // World direction of each object's own axis (unit; the cloth: straight up) at the last update.
  [[nodiscard]] std::span<const Vec3> object_axes() const {
    return {axes_.data(), objects_.size()};
  }
  // World position of each particle of a cloth at the last update (empty for a rigid object):
  // its edge, as the operator's display shows it.
  [[nodiscard]] std::span<const Vec3> object_points(std::size_t object) const {
    return {particle_positions_.data() + objects_[object].first_particle,
            objects_[object].particle_count};
  }
  [[nodiscard]] bool grasped(std::size_t object) const { return objects_[object].held; }
  [[nodiscard]] core::Side holder(std::size_t object) const { return objects_[object].side; }
  [[nodiscard]] bool placed(std::size_t object) const { return objects_[object].placed; }
  [[nodiscard]] bool knocked_over(std::size_t object) const {
    return objects_[object].knocked_over;
  }
  [[nodiscard]] bool task_complete() const { return complete_; }

 private:
  struct Tracked {
    int body = -1;                   // rigid: the object's body; cloth: -1
    std::size_t first_particle = 0;  // cloth: particles_[first_particle, + particle_count)
    std::size_t particle_count = 0;
    double half_height = 0.0;  // rigid: body origin (bottom centre) to centre along body z
    Vec3 target_min{}, target_max{};
    bool target_is_container = false;  // a bin, a basket, the wall organizer
    double rest_z = 0.0;               // centre height when it last rested, m
    double resting_for = 0.0;          // s
    double apart_for = 0.0;            // s without both fingers of the holder
    bool held = false;
    core::Side side = core::Side::left;
    bool placed = false;
    bool knocked_over = false;
    bool started = false;  // a previous position exists
  };

  void emit(TaskEventKind kind, int object, core::Side side, double t);
  Vec3 centre(const Tracked& o, const mjData& data) const;

  TaskMonitorConfig config_;
  std::vector<Tracked> objects_;
  std::vector<int> particles_;            // body ids of the cloth particles
  std::vector<Vec3> particle_positions_;  // theirs at the last update, W
  // For each geom: the object it belongs to (-1: none) and the finger it is (-1: none;
  // 2 * side + finger).
  std::vector<std::int8_t> geom_object_;
  std::vector<std::int8_t> geom_finger_;
  std::array<Vec3, kMaxObjects> positions_{};
  std::array<Vec3, kMaxObjects> axes_{};
  // Per object: the finger_bit of every finger touching it this tick.
  std::array<std::uint8_t, kMaxObjects> touching_{};
  std::array<TaskEvent, 4 * kMaxObjects + 1> events_{};
  std::size_t event_count_ = 0;
  double last_time_ = 0.0;
  bool complete_ = false;
};

}  // namespace bodyfollow::sim
