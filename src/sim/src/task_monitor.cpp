#include "bodyfollow/sim/task_monitor.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

#include "bodyfollow/sim/gripper_fingers.hpp"

namespace bodyfollow::sim {
namespace {

int body_id(const mjModel& m, const std::string& name, const std::string& what) {
  const int id = mj_name2id(&m, mjOBJ_BODY, name.c_str());
  if (id < 0)
    throw std::invalid_argument("TaskMonitor: the model has no body '" + name + "' (" + what + ")");
  return id;
}

}  // namespace

TaskMonitor::TaskMonitor(const mjModel& model, const SceneDescription& scene,
                         const TaskMonitorConfig& config)
    : config_(config),
      geom_object_(static_cast<std::size_t>(model.ngeom), -1),
      geom_finger_(finger_of_geoms(model, "TaskMonitor")) {
  if (scene.objects.size() > kMaxObjects) {
    throw std::invalid_argument("TaskMonitor: scene '" + scene.name + "' has " +
                                std::to_string(scene.objects.size()) + " objects, at most " +
                                std::to_string(kMaxObjects) + " supported");
  }
  // Which body belongs to which object (-1: none), then each geom through its body.
  std::vector<int> body_object(static_cast<std::size_t>(model.nbody), -1);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& so = scene.objects[i];
    Tracked o;
    const TargetRegion* target = nullptr;
    for (const TargetRegion& t : scene.targets) {
      if (t.name == so.target) target = &t;
    }
    if (target == nullptr) {
      throw std::invalid_argument("TaskMonitor: object '" + so.name + "' names unknown target '" +
                                  so.target + "'");
    }
    for (std::size_t k = 0; k < 3; ++k) {
      o.target_min[k] = target->center[k] - target->size[k] / 2;
      o.target_max[k] = target->center[k] + target->size[k] / 2;
    }
    o.target_is_container = container_named(scene, so.target) != nullptr;
    if (so.kind == ObjectKind::cloth) {
      // The cloth composite's particle bodies are named <name>_B<i>_<j>.
      const std::string prefix = so.name + "_B";
      o.first_particle = particles_.size();
      for (int b = 0; b < model.nbody; ++b) {
        const char* name = mj_id2name(&model, mjOBJ_BODY, b);
        if (name != nullptr && std::string_view(name).starts_with(prefix)) {
          particles_.push_back(b);
          body_object[static_cast<std::size_t>(b)] = static_cast<int>(i);
        }
      }
      o.particle_count = particles_.size() - o.first_particle;
      if (o.particle_count == 0) body_id(model, prefix + "*", "cloth particles");
      o.rest_z = so.position[2];
    } else {
      o.body = body_id(model, so.name, "scene object");
      o.half_height = object_shape(so.kind).height / 2;
      body_object[static_cast<std::size_t>(o.body)] = static_cast<int>(i);
      o.rest_z = so.position[2] + o.half_height;
    }
    objects_.push_back(o);
  }
  particle_positions_.resize(particles_.size());
  for (int g = 0; g < model.ngeom; ++g) {
    geom_object_[static_cast<std::size_t>(g)] =
        static_cast<std::int8_t>(body_object[static_cast<std::size_t>(model.geom_bodyid[g])]);
  }
}

Vec3 TaskMonitor::centre(const Tracked& o, const mjData& data) const {
  Vec3 c{};
  if (o.body >= 0) {
    const mjtNum* p = data.xpos + 3 * o.body;
    const mjtNum* R = data.xmat + 9 * o.body;  // row-major: column 2 is the body's z axis
    for (std::size_t k = 0; k < 3; ++k) c[k] = p[k] + R[3 * k + 2] * o.half_height;
    return c;
  }
  // A cloth: the mean of its particles, as update() has just copied them.
  for (std::size_t n = 0; n < o.particle_count; ++n) {
    const Vec3& p = particle_positions_[o.first_particle + n];
    for (std::size_t k = 0; k < 3; ++k) c[k] += p[k];
  }
  for (double& v : c) v /= static_cast<double>(o.particle_count);
  return c;
}

void TaskMonitor::emit(TaskEventKind kind, int object, core::Side side, double t) {
  if (event_count_ < events_.size()) events_[event_count_++] = {kind, object, side, t};
}

void TaskMonitor::update(const mjData& data, double t) {
  event_count_ = 0;
  const double dt = t - last_time_;
  last_time_ = t;

  touching_.fill(0);
  const auto touch = [&](int object, int finger) {
    std::uint8_t& fingers = touching_[static_cast<std::size_t>(object)];
    fingers = static_cast<std::uint8_t>(fingers | finger_bit(finger));
  };
  for (int c = 0; c < data.ncon; ++c) {
    const mjContact& contact = data.contact[c];
    const int g1 = contact.geom1, g2 = contact.geom2;
    const int o1 = geom_object_[static_cast<std::size_t>(g1)];
    const int o2 = geom_object_[static_cast<std::size_t>(g2)];
    const int f1 = geom_finger_[static_cast<std::size_t>(g1)];
    const int f2 = geom_finger_[static_cast<std::size_t>(g2)];
    if (o1 >= 0 && f2 >= 0) touch(o1, f2);
    if (o2 >= 0 && f1 >= 0) touch(o2, f1);
  }

  for (std::size_t n = 0; n < particles_.size(); ++n) {
    const mjtNum* p = data.xpos + 3 * particles_[n];
    particle_positions_[n] = {p[0], p[1], p[2]};
  }
  bool all_placed = !objects_.empty();
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    Tracked& o = objects_[i];
    const int index = static_cast<int>(i);
    const Vec3 c = centre(o, data);
    double speed = 0.0;
    if (o.started && dt > 0.0) {
      double d2 = 0.0;
      for (std::size_t k = 0; k < 3; ++k)
        d2 += (c[k] - positions_[i][k]) * (c[k] - positions_[i][k]);
      speed = std::sqrt(d2) / dt;
    }
    positions_[i] = c;
    axes_[i] = {0.0, 0.0, 1.0};
    if (o.body >= 0) {
      const mjtNum* R = data.xmat + 9 * o.body;  // row-major: column 2 is the body's z axis
      axes_[i] = {R[2], R[5], R[8]};
    }
    o.started = true;
    const bool pinched[2] = {both_fingers(touching_[i], 0), both_fingers(touching_[i], 1)};

    if (o.held) {
      const bool still = pinched[core::index(o.side)];
      o.apart_for = still ? 0.0 : o.apart_for + std::max(dt, 0.0);
      if (!still && o.apart_for >= config_.release_time) {
        o.held = false;
        o.resting_for = 0.0;
        emit(TaskEventKind::released, index, o.side, t);
      }
    } else {
      const bool lifted = c[2] >= o.rest_z + config_.lift_clearance;
      for (core::Side side : core::kSides) {
        if (!o.held && lifted && pinched[core::index(side)]) {
          o.held = true;
          o.side = side;
          o.apart_for = 0.0;
          emit(TaskEventKind::grasped, index, side, t);
        }
      }
    }

    bool inside = true;
    for (std::size_t k = 0; k < 3; ++k)
      inside = inside && c[k] >= o.target_min[k] && c[k] <= o.target_max[k];
    if (o.body >= 0 && !o.held) {
      // Lying in the container it belongs in (dropped into a bin, a basket, the organizer) a
      // bottle is where the task wants it: the study's tasks place objects "into" these
      // (Sec. IV), and how one lies there does not matter. Anywhere else it fell over.
      const bool tilted = axes_[i][2] < std::cos(config_.knock_over_tilt);  // z = cos(tilt)
      const bool fallen = tilted && !(o.target_is_container && inside);
      if (fallen && !o.knocked_over) emit(TaskEventKind::knocked_over, index, o.side, t);
      o.knocked_over = fallen;
    }
    const bool resting = !o.held && speed < config_.settle_speed;
    o.resting_for = resting ? o.resting_for + std::max(dt, 0.0) : 0.0;
    // Where it rests untouched is its support height (not while a gripper lifts it slowly).
    const bool touched = touching_[i] != 0;
    if (resting && !touched && o.resting_for >= config_.settle_time) o.rest_z = c[2];
    // Where it may count as placed: inside its target, and not fallen over there (a bottle
    // lying on a table or shelf target is not where the task wants it).
    const bool placeable = inside && !o.knocked_over;
    if (o.placed && (o.held || !placeable)) {
      o.placed = false;
    } else if (!o.placed && placeable && resting && o.resting_for >= config_.settle_time) {
      o.placed = true;
      emit(TaskEventKind::placed, index, o.side, t);
    }
    all_placed = all_placed && o.placed;
  }
  if (all_placed && !complete_) emit(TaskEventKind::task_complete, -1, core::Side::left, t);
  complete_ = all_placed;
}

}  // namespace bodyfollow::sim
