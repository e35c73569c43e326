#pragma once
// A cheaper way to the same contacts: MuJoCo 2.2's general convex collider (MPR, through
// libccd) runs for every pair of geoms it has no special routine for (on this robot: each arm
// link's cylinder against a box, a bottle's capsule, a cloth particle or another cylinder) as
// soon as their bounding spheres overlap; the sphere of a 0.6 x 0.9 m table reaches 0.66 m from
// its centre, so an arm working above a table sends most of its links to MPR, which then finds
// nothing. This filter keeps MuJoCo's own rules and adds, for those pairs only, a separating-
// axis test of the two geoms' bounding boxes grown by the contact margin: boxes apart by more
// than the margin mean geoms apart by more than the margin, which MPR would answer with no
// contact. So the contacts, their order, and the simulation are bit for bit those without it
// (tested on the study's scenes).
//
// It is MuJoCo's process-wide contact filter callback (mjcb_contactfilter): installed once per
// process, a pure function of the model and the positions, so every model in the process
// gets the same contacts it would get without it.
#include <mujoco/mujoco.h>

#include <cstdint>
#include <vector>

namespace bodyfollow::sim {

// Idempotent and thread-safe. Called by MujocoRobot's constructor.
void install_contact_prefilter();

// The filter itself (1: skip the pair, 0: collide it), as MuJoCo calls it; public for tests.
int contact_prefilter(const mjModel* m, mjData* d, int g1, int g2);

// MuJoCo's built-in filter alone (contype/conaffinity, same welded body, welded parent), as
// MuJoCo 2.2 applies it when no callback is installed.
int builtin_contact_filter(const mjModel* m, int g1, int g2);

// What the filter does with a pair of geoms before looking at their positions: MuJoCo's rules
// skip it, it goes on to MuJoCo's collider, or the box test decides.
enum class ContactPairRule : std::uint8_t { skip, collide, box_test };

// The rule of every pair of one model's geoms, worked out once. The filter works it out again
// from the model for each pair MuJoCo's broadphase hands it, several hundred a step on the
// study's scenes; with the table published it is one lookup. Built from the model's geoms,
// bodies and its parent-filter flag; geoms, bodies and contype/conaffinity cannot change after
// compilation, and the flag is checked on each lookup.
class ContactPairTable {
 public:
  explicit ContactPairTable(const mjModel& m);
  // True when this table was built for `m` and its parent-filter flag still holds.
  [[nodiscard]] bool describes(const mjModel* m) const noexcept;
  [[nodiscard]] ContactPairRule rule(int g1, int g2) const noexcept {
    return rules_[static_cast<std::size_t>(g1) * static_cast<std::size_t>(ngeom_) +
                  static_cast<std::size_t>(g2)];
  }

 private:
  const mjModel* model_;
  int ngeom_;
  int disableflags_;
  std::vector<ContactPairRule> rules_;  // ngeom x ngeom, row-major
};

// While alive, the filter on this thread looks up the pairs of the table's model in it (other
// models are filtered as without it). MujocoRobot publishes its own table around its steps, so
// a table is used only while its model is alive and stepping on that thread.
class ScopedContactPairTable {
 public:
  explicit ScopedContactPairTable(const ContactPairTable& table) noexcept;
  ~ScopedContactPairTable();
  ScopedContactPairTable(const ScopedContactPairTable&) = delete;
  ScopedContactPairTable& operator=(const ScopedContactPairTable&) = delete;

 private:
  const ContactPairTable* previous_;
};

}  // namespace bodyfollow::sim
