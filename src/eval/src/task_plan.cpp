#include "bodyfollow/eval/task_plan.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bodyfollow::eval {
namespace {

constexpr double kPlaceInset = 0.12;  // m inside the target region's edge
// m: the cloth is let go this far inside: it hangs 0.24 m from the pinched edge and falls
// folded around where it hung, so farther in is safer (the scripted drops 0.3 m inside all
// stayed on the table, 0.2 m inside 5 of 20 left a particle over the edge: docs/simulation.md,
// "Cloth: the pinch grasp"), but 0.3 m inside is out of the level hand's reach from a stand
// outside the base's damping zone.
constexpr double kClothPlaceInset = 0.20;

double place_inset(const ObjectTask& task) {
  return task.kind == sim::ObjectKind::cloth ? kClothPlaceInset : kPlaceInset;
}

// A board within half a metre above the point (x, y, z): the object sits under it.
bool covered_at(const sim::SceneDescription& scene, double x, double y, double z) {
  for (const sim::FurnitureBox& box : scene.furniture) {
    const bool over = std::abs(x - box.center[0]) < 0.5 * box.size[0] &&
                      std::abs(y - box.center[1]) < 0.5 * box.size[1];
    if (over && box.bottom > z && box.bottom < z + 0.5) return true;
  }
  return false;
}

// The footprint of the furniture whose top is where the object stands (the floor: a small
// square around it).
std::array<double, 4> support_under(const sim::SceneDescription& scene, const sim::Vec3& p) {
  for (const sim::FurnitureBox& box : scene.furniture) {
    const bool over = std::abs(p[0] - box.center[0]) <= 0.5 * box.size[0] &&
                      std::abs(p[1] - box.center[1]) <= 0.5 * box.size[1];
    const bool on = std::abs(p[2] - box.top) < 0.03 || (p[2] > box.bottom && p[2] < box.top);
    if (over && on) {
      return {box.center[0] - 0.5 * box.size[0], box.center[1] - 0.5 * box.size[1],
              box.center[0] + 0.5 * box.size[0], box.center[1] + 0.5 * box.size[1]};
    }
  }
  return {p[0] - 0.1, p[1] - 0.1, p[0] + 0.1, p[1] + 0.1};
}

}  // namespace

std::vector<Footprint> furniture_footprints(const sim::SceneDescription& scene) {
  std::vector<Footprint> out;
  for (const sim::FurnitureBox& box : scene.furniture) {
    out.push_back({box.center[0] - 0.5 * box.size[0], box.center[1] - 0.5 * box.size[1],
                   box.center[0] + 0.5 * box.size[0], box.center[1] + 0.5 * box.size[1]});
  }
  return out;
}

double distance_to(const Footprint& area, double x, double y) {
  const double dx = std::max({area[0] - x, 0.0, x - area[2]});
  const double dy = std::max({area[1] - y, 0.0, y - area[3]});
  return std::hypot(dx, dy);
}

bool base_fits(const std::vector<Footprint>& furniture, const std::array<double, 3>& pose,
               double half_length, double half_width, double margin) {
  const double c = std::cos(pose[2]), s = std::sin(pose[2]);
  // Sample the base rectangle's outline and inside (every 5 cm) against each footprint.
  const double l = half_length + margin, w = half_width + margin;
  for (double u = -l; u <= l + 1e-9; u += 0.05) {
    for (double v = -w; v <= w + 1e-9; v += 0.05) {
      const double x = pose[0] + u * c - v * s, y = pose[1] + u * s + v * c;
      for (const Footprint& f : furniture) {
        if (x > f[0] && x < f[2] && y > f[1] && y < f[3]) return false;
      }
    }
  }
  return true;
}

std::array<double, 3> stand_pose(const Footprint& area, const core::Vec3& p, int edge, double reach,
                                 double lateral) {
  // Facing into the area across the edge (x_min: +x, y_min: +y, x_max: -x, y_max: -y).
  constexpr double kYaw[4] = {0.0, 1.5707963267948966, 3.141592653589793, -1.5707963267948966};
  const double yaw = kYaw[edge];
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double edge_distance = edge == 0   ? p.x - area[0]
                               : edge == 1 ? p.y - area[1]
                               : edge == 2 ? area[2] - p.x
                                           : area[3] - p.y;
  // The base's front (0.36 m ahead of its centre) 0.24 m from the edge: outside the safety
  // layer's stop distance (safety.base.stop_distance 0.15 m) by enough that the damped
  // approach (linear from the 0.5 m slow distance) still arrives in seconds; nearer, the base
  // creeps toward the stop for tens of seconds.
  const double ahead = std::max(reach, edge_distance + 0.36 + 0.24);
  // p = base + ahead * forward + lateral * left, left = (-s, c).
  return {p.x - ahead * c + lateral * s, p.y - ahead * s - lateral * c, yaw};
}

core::Vec3 place_point(const ObjectTask& task, int edge, const std::array<double, 2>& from) {
  const Footprint& a = task.place_area;
  double lo[2], hi[2];
  for (int k = 0; k < 2; ++k) {
    const double size = a[k + 2] - a[k];
    const double inset = std::min(place_inset(task), 0.5 * size);
    lo[k] = a[k] + inset;
    hi[k] = a[k + 2] - inset;
  }
  double x = std::clamp(from[0], lo[0], hi[0]);
  double y = std::clamp(from[1], lo[1], hi[1]);
  if (edge == 0) x = lo[0];
  if (edge == 1) y = lo[1];
  if (edge == 2) x = hi[0];
  if (edge == 3) y = hi[1];
  return {x, y, task.release_z};
}

std::vector<ObjectTask> scene_tasks(const sim::SceneDescription& scene, const mjModel& model) {
  std::vector<ObjectTask> tasks;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const sim::SceneObject& object = scene.objects[i];
    ObjectTask task;
    task.object = object.name;
    task.index = i;
    task.kind = object.kind;
    task.p_W_start = {object.position[0], object.position[1], object.position[2]};
    for (const sim::TargetRegion& region : scene.targets) {
      if (region.name == object.target) task.target = region;
    }
    if (task.target.name.empty()) {
      throw std::runtime_error("scene " + scene.name + ": object " + object.name +
                               " has no target region '" + object.target + "'");
    }
    // Where a person would put it: the point of the region's floor nearest the robot's start,
    // a little inside its edge (not the far centre of a deep table).
    double xy[2];
    for (std::size_t k = 0; k < 2; ++k) {
      const double inset = std::min(kPlaceInset, 0.5 * task.target.size[k]);
      const double lo = task.target.center[k] - 0.5 * task.target.size[k] + inset;
      const double hi = task.target.center[k] + 0.5 * task.target.size[k] - inset;
      xy[k] = std::clamp(scene.robot_start[k], lo, hi);
    }
    task.p_W_place = {xy[0], xy[1], task.target.center[2] - 0.5 * task.target.size[2]};
    task.support = support_under(scene, object.position);
    task.place_area = {task.target.center[0] - 0.5 * task.target.size[0],
                       task.target.center[1] - 0.5 * task.target.size[1],
                       task.target.center[0] + 0.5 * task.target.size[0],
                       task.target.center[1] + 0.5 * task.target.size[1]};
    const sim::FurnitureBox* container = sim::container_named(scene, object.target);
    task.release_z = container != nullptr ? container->top + 0.03 : task.p_W_place.z;
    task.height = sim::object_shape(object.kind).height;
    task.covered = covered_at(scene, object.position[0], object.position[1], object.position[2]);
    task.place_covered = covered_at(scene, xy[0], xy[1], task.p_W_place.z);
    if (object.kind != sim::ObjectKind::cloth) {
      task.body = mj_name2id(&model, mjOBJ_BODY, object.name.c_str());
      if (task.body < 0) {
        throw std::runtime_error("scene " + scene.name + ": no MuJoCo body named " + object.name);
      }
    }
    tasks.push_back(task);
  }
  if (tasks.empty()) throw std::runtime_error("scene " + scene.name + " has no object to move");
  const auto distance = [&](const ObjectTask& t) {
    return std::hypot(t.p_W_start.x - scene.robot_start[0], t.p_W_start.y - scene.robot_start[1]);
  };
  std::stable_sort(tasks.begin(), tasks.end(), [&](const ObjectTask& a, const ObjectTask& b) {
    return distance(a) < distance(b);
  });
  return tasks;
}

core::Vec3 bottom_from_centre(const ObjectTask& task, const sim::Vec3& centre) {
  return {centre[0], centre[1], centre[2] - 0.5 * task.height};
}

core::Vec3 object_position(const ObjectTask& task, const mjData& data) {
  if (task.body < 0) return task.p_W_start;
  const mjtNum* p = data.xpos + 3 * task.body;
  return {p[0], p[1], p[2]};
}

bool in_target(const ObjectTask& task, const core::Vec3& p_W_bottom) {
  const sim::TargetRegion& region = task.target;
  const double q[3] = {p_W_bottom.x, p_W_bottom.y, p_W_bottom.z + 0.5 * task.height};
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (std::abs(q[i] - region.center[k]) > 0.5 * region.size[k]) return false;
  }
  return true;
}

session::ScriptedOperatorConfig scripted_operator_config(const ObjectTask& task,
                                                         const std::array<double, 3>& robot,
                                                         const core::ControllerConfig& controller) {
  session::ScriptedOperatorConfig c;
  const core::ManipulationCouplingConfig& region = controller.manipulation_coupling;
  c.region_x_min = region.x_min;
  c.region_x_max = region.x_max;
  c.region_y_min = region.y_min;
  c.region_y_max = region.y_max;
  c.region_z_min = region.z_min;
  c.region_z_max = region.z_max;
  const double bearing =
      std::atan2(task.p_W_start.y - robot[1], task.p_W_start.x - robot[0]) - robot[2];
  c.hand = std::sin(bearing) >= 0.0 ? core::Side::left : core::Side::right;
  c.retreat_distance = task.covered ? 0.12 : 0.0;
  c.lift_height = task.covered ? 0.04 : 0.10;
  return c;
}

}  // namespace bodyfollow::eval
