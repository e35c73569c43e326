#include "bodyfollow/sim/scene_mjcf.hpp"

#include <cstdio>
#include <sstream>

#include "bodyfollow/sim/robot_mjcf.hpp"

namespace bodyfollow::sim {
namespace {

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}
std::string vec(std::initializer_list<double> v) {
  std::ostringstream out;
  bool first = true;
  for (double x : v) {
    if (!first) out << ' ';
    out << num(x);
    first = false;
  }
  return out.str();
}

const char* kCollision = " contype=\"3\" conaffinity=\"3\"";
const char* kSupportFriction = " friction=\"1.2 0.01 0.0002\" condim=\"3\"";
// Cloth particles touch everything but each other (the composite's tendons keep them apart),
// which keeps the cloth cheap (kClothParticleContype).
static_assert(kClothParticleContype == 4);
const char* kClothCollision = " contype=\"4\" conaffinity=\"3\"";
// Stiffer contacts for the cloth particles than MuJoCo's default (time constant 0.02 s,
// solimp 0.9 0.95): a contact's stiffness scales with the effective mass, and a 5.6 g
// particle squeezed by the finger pads sank 2-4.5 mm into them (of its 6 mm radius) and slid
// out of the pinch when lifted. 0.004 s is the smallest time constant MuJoCo allows at the
// 2 ms step (2 steps); solmix 100 makes the particle's values win over the pad's and table's
// defaults in the mix. A pinch now presses in about 0.4 mm (docs/simulation.md, "Cloth").
// solimp 0.99 0.999 (was 0.95 0.99): a soft friction constraint lets a squeezed particle creep
// under the hanging cloth's weight; at 0.95 0.99 it crept 2.3 mm in 23 s of carrying and then
// slid out of the pads (a simulated participant's carry to the low table takes 40-70 s); the
// tenfold impedance margin slows the creep to about 0.05 mm/s.
const char* kClothContact = " solref=\"0.004 1\" solimp=\"0.99 0.999 0.001\" solmix=\"100\"";

void box_geom(std::ostringstream& out, const std::string& name, double cx, double cy, double bottom,
              double top, double sx, double sy, const std::array<double, 4>& rgba) {
  out << "      <geom name=\"" << name << "\" type=\"box\" pos=\""
      << vec({cx, cy, (bottom + top) / 2}) << "\" size=\""
      << vec({sx / 2, sy / 2, (top - bottom) / 2}) << "\" rgba=\""
      << vec({rgba[0], rgba[1], rgba[2], rgba[3]}) << "\"" << kCollision << "/>\n";
}

void furniture_geoms(std::ostringstream& out, const FurnitureBox& f) {
  if (f.kind == FurnitureKind::box) {
    box_geom(out, f.name, f.center[0], f.center[1], f.bottom, f.top, f.size[0], f.size[1], f.rgba);
    return;
  }
  // Container: a floor and four walls.
  const double w = f.wall;
  const double x = f.center[0], y = f.center[1], sx = f.size[0], sy = f.size[1];
  box_geom(out, f.name + "_floor", x, y, f.bottom, f.bottom + w, sx, sy, f.rgba);
  box_geom(out, f.name + "_wall_px", x + (sx - w) / 2, y, f.bottom, f.top, w, sy, f.rgba);
  box_geom(out, f.name + "_wall_nx", x - (sx - w) / 2, y, f.bottom, f.top, w, sy, f.rgba);
  box_geom(out, f.name + "_wall_py", x, y + (sy - w) / 2, f.bottom, f.top, sx - 2 * w, w, f.rgba);
  box_geom(out, f.name + "_wall_ny", x, y - (sy - w) / 2, f.bottom, f.top, sx - 2 * w, w, f.rgba);
}

// Each piece of furniture is a body of its own, fixed to the world (no joint), with its geoms
// in world coordinates. MuJoCo 2.2 collides every geom of the world body with every body of
// the scene (the sweep-and-prune broad phase leaves the world body out); as bodies of their
// own the tables, shelves and containers are pruned like the rest, so a cloth particle on the
// low table is no longer tested against the shelf's boards.
void furniture(std::ostringstream& out, const FurnitureBox& f) {
  out << "    <body name=\"" << f.name << "\">\n";
  furniture_geoms(out, f);
  out << "    </body>\n";
}

void object(std::ostringstream& out, const SceneObject& o) {
  const ObjectShape s = object_shape(o.kind);
  const auto& p = o.position;
  // condim 4 (torsional friction) where fingers grip; condim 3 where objects only rest.
  const char* friction = " friction=\"1.2 0.01 0.0002\" condim=\"4\"";
  if (o.kind == ObjectKind::cloth) {
    // A deformable cloth: a 3×3 grid of small spheres on MuJoCo's cloth composite (hinged
    // bodies in a tree from the centre one). 3×3, not 5×5: the 5×5 cloth cost more than the
    // rest of the cleaning scene together (docs/simulation.md, "Benchmark"). The centre body
    // carries a free joint, so the whole cloth can be picked up and moved.
    constexpr int kCount = 3;
    const double spacing = 2 * s.radius / (kCount - 1);
    // The particles are as thick as the cloth. 10 mm, not 6 mm: a pinch reaches a particle
    // lying on a table only with the pad tips (2 mm above the table), and a 6 mm particle had
    // 4 mm of pad below its equator: carried level, it crept out past the tips within a
    // minute (traced in a study trial). At 10 mm it has 8 mm: a folded cloth's edge, pinched.
    const double particle = s.height / 2;
    // MuJoCo 2.2 names the composite's centre body <prefix>B<i>_<j>.
    out << "    <body name=\"" << o.name << "_B" << kCount / 2 << '_' << kCount / 2 << "\" pos=\""
        << vec({p[0], p[1], p[2] + particle}) << "\">\n"
        << "      <joint name=\"" << o.name << "_free\" type=\"free\"/>\n"
        << "      <composite prefix=\"" << o.name << "_\" type=\"cloth\" count=\"" << kCount << ' '
        << kCount << " 1\" spacing=\"" << num(spacing) << "\" flatinertia=\"0.01\">\n"
        << "        <joint kind=\"main\" damping=\"0.001\"/>\n"
        << "        <skin rgba=\"0.2 0.5 0.8 1\" inflate=\"" << num(particle)
        << "\" subgrid=\"3\"/>\n"
        << "        <geom type=\"sphere\" size=\"" << num(particle) << "\" mass=\""
        << num(s.mass / (kCount * kCount)) << "\" rgba=\"0.2 0.5 0.8 1\" group=\"3\""
        << kClothCollision << kSupportFriction << kClothContact << "/>\n"
        << "      </composite>\n"
        << "    </body>\n";
    return;
  }
  const char* rgba = o.kind == ObjectKind::bottle ? "0.1 0.6 0.2 1" : "0.9 0.9 0.95 1";
  // The body is a capsule: its contacts with the finger pads and the furniture boxes come
  // from MuJoCo's exact capsule colliders (a pad touching the side gives a two-point line
  // contact), where MuJoCo 2.2 collides a cylinder with the general convex (MPR) collider,
  // one point per pair. A capsule cannot stand, so it ends kFootClearance above a flat square
  // foot (exact box-box contacts) that stands the object upright.
  constexpr double kFootClearance = 0.004;
  constexpr double kFootHalfHeight = 0.005;
  constexpr double kFootMass = 0.02;
  const double foot = 0.75 * s.radius;  // half-side of the foot, inside the circle
  out << "    <body name=\"" << o.name << "\" pos=\"" << vec({p[0], p[1], p[2]}) << "\">\n"
      << "      <joint name=\"" << o.name << "_free\" type=\"free\"/>\n"
      << "      <geom name=\"" << o.name << "\" type=\"capsule\" fromto=\""
      << vec({0, 0, kFootClearance + s.radius, 0, 0, s.height - s.radius}) << "\" size=\""
      << num(s.radius) << "\" mass=\"" << num(s.mass - kFootMass) << "\" rgba=\"" << rgba << "\""
      << kCollision << friction << "/>\n"
      << "      <geom name=\"" << o.name << "_foot\" type=\"box\" size=\""
      << vec({foot, foot, kFootHalfHeight}) << "\" pos=\"" << vec({0, 0, kFootHalfHeight})
      << "\" mass=\"" << num(kFootMass) << "\" rgba=\"" << rgba << "\"" << kCollision
      << kSupportFriction << "/>\n";
  if (o.kind == ObjectKind::spray_bottle) {
    out << "      <geom name=\"" << o.name
        << "_nozzle\" type=\"box\" size=\"0.03 0.012 0.02\" pos=\""
        << vec({0.015, 0, s.height + 0.02}) << "\" mass=\"0.02\" rgba=\"0.9 0.2 0.2 1\""
        << kCollision << friction << "/>\n";
  }
  out << "    </body>\n";
}

}  // namespace

std::string generate_scene_mjcf(const SceneDescription& scene) {
  std::ostringstream out;
  out << "<!-- Generated by `bodyfollow sim --write-scenes` from " << scene.name
      << ".yaml (do not edit: regenerate; see docs/simulation.md). -->\n"
      << "<mujoco model=\"" << scene.name << "\">\n"
      << "  <include file=\"../tiago_dual_omni/tiago_dual_omni.xml\"/>\n"
      << "  <asset>\n"
      << "    <texture name=\"floor\" type=\"2d\" builtin=\"checker\" rgb1=\"0.75 0.72 0.68\" "
         "rgb2=\"0.62 0.6 0.56\" width=\"256\" height=\"256\"/>\n"
      << "    <material name=\"floor\" texture=\"floor\" texrepeat=\"8 8\"/>\n"
      << "    <texture name=\"sky\" type=\"skybox\" builtin=\"gradient\" rgb1=\"0.9 0.92 0.95\" "
         "rgb2=\"0.7 0.75 0.8\" width=\"64\" height=\"64\"/>\n"
      << "  </asset>\n"
      << "  <worldbody>\n"
      << "    <light name=\"ceiling\" pos=\"0 0 3\" dir=\"0 0 -1\" directional=\"true\" "
         "diffuse=\"0.6 0.6 0.6\" castshadow=\"false\"/>\n"
      << "    <light name=\"lamp\" pos=\"1 0.5 2.5\" dir=\"-0.3 -0.2 -1\" diffuse=\"0.4 0.4 "
         "0.4\"/>\n"
      << "    <geom name=\"floor\" type=\"plane\" size=\"6 6 0.1\" material=\"floor\" contype=\""
      << kFloorCollisionBits << "\" conaffinity=\"" << kFloorCollisionBits << "\"/>\n";
  for (const FurnitureBox& f : scene.furniture) furniture(out, f);
  for (const SceneObject& o : scene.objects) object(out, o);
  out << "  </worldbody>\n"
      << "</mujoco>\n";
  return out.str();
}

}  // namespace bodyfollow::sim
