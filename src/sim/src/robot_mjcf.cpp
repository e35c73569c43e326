#include "bodyfollow/sim/robot_mjcf.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "bodyfollow/core/robot_port.hpp"
#include "bodyfollow/kinematics/robot_model.hpp"
#include "bodyfollow/sim/mujoco_model.hpp"

namespace bodyfollow::sim {
namespace {

constexpr double kPi = 3.141592653589793;

// Servo design per joint group: closed-loop bandwidth (Hz) and the rotor inertia reflected
// through the gearbox (armature, kg·m² or kg). The armature keeps light distal links stable
// at a 2 ms step and stands in for the real drives' reflected inertia.
struct ServoDesign {
  double bandwidth_hz;
  double armature;
};

ServoDesign servo_design(std::string_view joint) {
  if (joint == "torso_lift_joint") return {4.0, 0.0};
  if (joint.starts_with("head_")) return {8.0, 0.02};
  if (joint.starts_with("gripper_")) return {10.0, 0.5};
  const char index = joint.size() > 10 ? joint[joint.size() - 7] : '0';  // arm_<s>_<k>_joint
  if (index >= '1' && index <= '4') return {6.0, 0.1};
  return {6.0, 0.02};
}

// Full double precision, so the generated tree reproduces the URDF frames exactly.
std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}
std::string nums(const double* v, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) {
    if (i > 0) out += ' ';
    out += num(v[i]);
  }
  return out;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Asks MuJoCo's URDF importer to keep every link as a body: frames such as the grasping
// frames and the camera optical frames then survive as bodies with their URDF names.
std::string with_unfused_links(std::string urdf, const std::filesystem::path& path) {
  const std::size_t robot = urdf.find("<robot");
  const std::size_t close = robot == std::string::npos ? robot : urdf.find('>', robot);
  if (close == std::string::npos) throw std::runtime_error(path.string() + ": no <robot> element");
  urdf.insert(close + 1,
              "<mujoco><compiler fusestatic=\"false\" discardvisual=\"true\"/></mujoco>");
  return urdf;
}

const char* geom_type_name(int type) {
  switch (type) {
    case mjGEOM_SPHERE:
      return "sphere";
    case mjGEOM_CAPSULE:
      return "capsule";
    case mjGEOM_CYLINDER:
      return "cylinder";
    case mjGEOM_BOX:
      return "box";
    case mjGEOM_ELLIPSOID:
      return "ellipsoid";
    default:
      return nullptr;
  }
}
int geom_size_count(int type) {
  switch (type) {
    case mjGEOM_SPHERE:
      return 1;
    case mjGEOM_CAPSULE:
    case mjGEOM_CYLINDER:
      return 2;
    default:
      return 3;
  }
}

class Writer {
 public:
  Writer(const mjModel& m, std::ostringstream& out) : m_(m), out_(out) {}

  void body(int b, int depth) {
    const std::string indent(static_cast<std::size_t>(2 * depth), ' ');
    out_ << indent << "<body name=\"" << mj_id2name(&m_, mjOBJ_BODY, b) << "\" pos=\""
         << nums(m_.body_pos + 3 * b, 3) << "\" quat=\"" << nums(m_.body_quat + 4 * b, 4)
         << "\">\n";
    if (depth == 2) {
      // The root link: the omni base moves on planar joints in odom (no roller model).
      out_ << indent << "  <joint name=\"" << kBaseJointX
           << "\" type=\"slide\" axis=\"1 0 0\" limited=\"false\"/>\n"
           << indent << "  <joint name=\"" << kBaseJointY
           << "\" type=\"slide\" axis=\"0 1 0\" limited=\"false\"/>\n"
           << indent << "  <joint name=\"" << kBaseJointYaw
           << "\" type=\"hinge\" axis=\"0 0 1\" limited=\"false\"/>\n";
    }
    if (m_.body_mass[b] > 0.0) {
      out_ << indent << "  <inertial pos=\"" << nums(m_.body_ipos + 3 * b, 3) << "\" quat=\""
           << nums(m_.body_iquat + 4 * b, 4) << "\" mass=\"" << num(m_.body_mass[b])
           << "\" diaginertia=\"" << nums(m_.body_inertia + 3 * b, 3) << "\"/>\n";
    }
    for (int j = 0; j < m_.njnt; ++j) {
      if (m_.jnt_bodyid[j] == b) joint(j, indent + "  ");
    }
    for (int g = 0; g < m_.ngeom; ++g) {
      if (m_.geom_bodyid[g] == b) geom(g, indent + "  ");
    }
    if (std::string_view(mj_id2name(&m_, mjOBJ_BODY, b)) == kHeadCameraBody) {
      // A MuJoCo camera looks along its −z with +y up; the optical frame looks along +z with
      // +y down: turn by π about x. MuJoCo takes the vertical field of view, in degrees.
      const double fovy = 2.0 * std::atan(std::tan(kHeadCameraHorizontalFov / 2.0) *
                                          kHeadCameraHeight / kHeadCameraWidth);
      out_ << indent << "  <camera name=\"" << kHeadCameraName
           << "\" pos=\"0 0 0\" quat=\"0 1 0 0\" fovy=\"" << num(fovy * 180.0 / kPi) << "\"/>\n";
    }
    for (int child = b + 1; child < m_.nbody; ++child) {
      if (m_.body_parentid[child] == b) body(child, depth + 1);
    }
    out_ << indent << "</body>\n";
  }

 private:
  void joint(int j, const std::string& indent) {
    const char* name = mj_id2name(&m_, mjOBJ_JOINT, j);
    const int dof = m_.jnt_dofadr[j];
    const ServoDesign design = servo_design(name);
    out_ << indent << "<joint name=\"" << name << "\" type=\""
         << (m_.jnt_type[j] == mjJNT_SLIDE ? "slide" : "hinge") << "\" pos=\""
         << nums(m_.jnt_pos + 3 * j, 3) << "\" axis=\"" << nums(m_.jnt_axis + 3 * j, 3) << "\"";
    if (m_.jnt_limited[j] != 0) {
      out_ << " limited=\"true\" range=\"" << nums(m_.jnt_range + 2 * j, 2) << "\"";
    } else {
      out_ << " limited=\"false\"";
    }
    const bool wheel = std::string_view(name).starts_with("wheel_");
    out_ << " damping=\"" << num(m_.dof_damping[dof]) << "\" frictionloss=\""
         << num(m_.dof_frictionloss[dof]) << "\" armature=\"" << num(wheel ? 0.0 : design.armature)
         << "\"/>\n";
  }

  void geom(int g, const std::string& indent) {
    const char* type = geom_type_name(m_.geom_type[g]);
    if (type == nullptr) throw std::runtime_error("robot_mjcf: unsupported URDF geometry type");
    out_ << indent << "<geom type=\"" << type << "\" size=\""
         << nums(m_.geom_size + 3 * g, geom_size_count(m_.geom_type[g])) << "\" pos=\""
         << nums(m_.geom_pos + 3 * g, 3) << "\" quat=\"" << nums(m_.geom_quat + 4 * g, 4)
         << "\" rgba=\"" << m_.geom_rgba[4 * g] << ' ' << m_.geom_rgba[4 * g + 1] << ' '
         << m_.geom_rgba[4 * g + 2] << ' ' << m_.geom_rgba[4 * g + 3] << "\" group=\""
         << kRobotGeomGroup << "\" contype=\"" << kRobotCollisionBits << "\" conaffinity=\""
         << kRobotCollisionBits << "\" class=\"robot\"/>\n";
  }

  const mjModel& m_;
  std::ostringstream& out_;
};

// Joint-space inertia at PAL's home pose, for sizing each servo.
std::vector<double> home_inertia_diagonal(mjModel& m) {
  auto d = make_data(m);
  auto set = [&](const char* joint, double value) {
    const int j = mj_name2id(&m, mjOBJ_JOINT, joint);
    if (j >= 0) d->qpos[m.jnt_qposadr[j]] = value;
  };
  constexpr double home[7] = {-1.1, 1.4679, 2.714, 1.7095, -1.5708, 1.3898, 0.0};
  for (int k = 0; k < 7; ++k) {
    set(("arm_left_" + std::to_string(k + 1) + "_joint").c_str(), home[k]);
    set(("arm_right_" + std::to_string(k + 1) + "_joint").c_str(), home[k]);
  }
  set("torso_lift_joint", 0.15);
  for (int j = 0; j < m.njnt; ++j) {
    m.dof_armature[m.jnt_dofadr[j]] = servo_design(mj_id2name(&m, mjOBJ_JOINT, j)).armature;
  }
  mj_forward(&m, d.get());
  std::vector<double> diagonal(static_cast<std::size_t>(m.nv));
  for (int i = 0; i < m.nv; ++i) diagonal[static_cast<std::size_t>(i)] = d->qM[m.dof_Madr[i]];
  return diagonal;
}

void write_actuators(mjModel& m, const kinematics::RobotModel& urdf, std::ostringstream& out) {
  const std::vector<double> inertia = home_inertia_diagonal(m);
  out << "  <actuator>\n";
  // Base: velocity servos on the planar joints. The port ramps their targets within the
  // base's velocity and acceleration limits; the force bound keeps collisions physical.
  out << "    <velocity name=\"" << kBaseJointX << "\" joint=\"" << kBaseJointX
      << "\" kv=\"20000\" forcelimited=\"true\" forcerange=\"-2000 2000\"/>\n"
      << "    <velocity name=\"" << kBaseJointY << "\" joint=\"" << kBaseJointY
      << "\" kv=\"20000\" forcelimited=\"true\" forcerange=\"-2000 2000\"/>\n"
      << "    <velocity name=\"" << kBaseJointYaw << "\" joint=\"" << kBaseJointYaw
      << "\" kv=\"2000\" forcelimited=\"true\" forcerange=\"-1000 1000\"/>\n";
  for (std::string_view name : core::kPortJointNames) {
    const std::string key(name);
    const auto index = urdf.joint_index(name);
    const int j = mj_name2id(&m, mjOBJ_JOINT, key.c_str());
    if (!index || j < 0) throw std::runtime_error("robot_mjcf: the URDF has no joint " + key);
    const kinematics::JointLimits& limits = urdf.joints()[static_cast<std::size_t>(*index)].limits;
    const int dof = m.jnt_dofadr[j];
    const ServoDesign design = servo_design(name);
    const double omega = 2.0 * kPi * design.bandwidth_hz;
    const double i_eff = inertia[static_cast<std::size_t>(dof)];
    const double kp = i_eff * omega * omega;
    // Critical damping, less what the joint's own damping already provides.
    const double kd = std::max(0.0, 2.0 * i_eff * omega - m.dof_damping[dof]);
    out << "    <general name=\"" << key << "\" joint=\"" << key
        << "\" ctrllimited=\"true\" ctrlrange=\"" << num(limits.lower) << ' ' << num(limits.upper)
        << "\" forcelimited=\"true\" forcerange=\"" << num(-limits.effort) << ' '
        << num(limits.effort) << "\" gaintype=\"fixed\" gainprm=\"" << num(kp)
        << "\" biastype=\"affine\" biasprm=\"0 " << num(-kp) << ' ' << num(-kd) << "\"/>\n";
  }
  out << "  </actuator>\n";
  // MJCF has no joint velocity limit: carry the URDF's for the port's setpoint rate limit.
  out << "  <custom>\n";
  for (std::string_view name : core::kPortJointNames) {
    const auto index = urdf.joint_index(name);
    out << "    <numeric name=\"" << kVelocityLimitPrefix << name << "\" data=\""
        << num(urdf.joints()[static_cast<std::size_t>(*index)].limits.velocity) << "\"/>\n";
  }
  out << "  </custom>\n";
}

// Pairs whose primitive boxes overlap where the real robot does not touch
// (models/tiago_dual_omni/README.md, "Known self-contacts").
void write_contact_exclusions(std::ostringstream& out) {
  constexpr std::pair<const char*, const char*> pairs[] = {
      {"torso_lift_link", "arm_left_2_link"},
      {"torso_lift_link", "arm_right_2_link"},
      {"torso_lift_link", "head_2_link"},
      {"torso_fixed_column_link", "arm_left_1_link"},
      {"torso_fixed_column_link", "arm_right_1_link"},
      {"gripper_left_right_finger_link", "gripper_left_left_finger_link"},
      {"gripper_right_right_finger_link", "gripper_right_left_finger_link"},
  };
  out << "  <contact>\n";
  for (const auto& [a, b] : pairs) {
    out << "    <exclude body1=\"" << a << "\" body2=\"" << b << "\"/>\n";
  }
  out << "  </contact>\n";
}

}  // namespace

std::string generate_robot_mjcf(const std::filesystem::path& urdf_path) {
  const std::string urdf_text = read_text(urdf_path);
  const ModelPtr compiled =
      load_model_string(with_unfused_links(urdf_text, urdf_path), urdf_path.filename().string());
  const kinematics::RobotModel urdf =
      kinematics::RobotModel::from_urdf_string(urdf_text, urdf_path.string());
  mjModel& m = *compiled;

  std::ostringstream out;
  out << "<!-- Generated by `bodyfollow sim --write-robot-mjcf` from "
      << urdf_path.filename().string()
      << " (do not edit: regenerate; see docs/simulation.md). -->\n"
      << "<mujoco model=\"" << urdf.name() << "\">\n"
      << "  <compiler angle=\"radian\" inertiafromgeom=\"auto\"/>\n"
      // Sparse constraint Jacobians: MuJoCo's "auto" picked dense ones for the cleaning scene,
      // which cost it a third of its step (docs/simulation.md, "Benchmark"). The Newton
      // solver stops at a relative improvement of 1e-6 instead of MuJoCo's 1e-8: a tenth
      // less CPU per simulated second in a cleaning trial, the same study outcomes and the
      // same scripted grasps (docs/simulation.md, "Solver tolerance"). impratio 30 (was 10):
      // MuJoCo's ratio of frictional to normal constraint impedance; the harder friction lets a
      // held object creep less under a steady load (with 10, the pinched cloth particle slid out
      // of the pads within seconds of the whole cloth hanging from it; docs/simulation.md,
      // "Cloth: the pinch grasp").
      << "  <option timestep=\"0.002\" integrator=\"Euler\" cone=\"elliptic\" "
         "impratio=\"30\" jacobian=\"sparse\" tolerance=\"1e-6\"/>\n"
      << "  <size njmax=\"1500\" nconmax=\"300\"/>\n"
      << "  <visual>\n"
      << "    <global offwidth=\"" << kHeadCameraWidth << "\" offheight=\"" << kHeadCameraHeight
      << "\"/>\n"
      << "    <quality shadowsize=\"2048\" offsamples=\"0\"/>\n"
      << "  </visual>\n"
      << "  <default>\n"
      << "    <default class=\"robot\">\n"
      << "      <geom friction=\"1 0.005 0.0001\" condim=\"4\"/>\n"
      << "    </default>\n"
      << "  </default>\n"
      << "  <worldbody>\n";
  Writer writer(m, out);
  for (int b = 1; b < m.nbody; ++b) {
    if (m.body_parentid[b] == 0) writer.body(b, 2);
  }
  out << "  </worldbody>\n";
  write_contact_exclusions(out);
  write_actuators(m, urdf, out);
  out << "</mujoco>\n";
  return out.str();
}

std::filesystem::path robot_urdf_path(const std::filesystem::path& source_dir) {
  return source_dir / "models" / "tiago_dual_omni" / "tiago_dual_omni.urdf";
}

std::filesystem::path robot_mjcf_path(const std::filesystem::path& source_dir) {
  return source_dir / "models" / "tiago_dual_omni" / "tiago_dual_omni.xml";
}

}  // namespace bodyfollow::sim
