#include "bodyfollow/sim/contact_prefilter.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>

namespace bodyfollow::sim {
namespace {

// Pairs MuJoCo 2.2 sends to its general convex collider: anything with an ellipsoid or a
// cylinder, except a cylinder on a plane (which has its own routine). Meshes, height fields
// and planes are left alone (no box of their own here, or special routines).
bool goes_to_convex_collider(int type1, int type2) {
  const auto convex_only = [](int t) { return t == mjGEOM_ELLIPSOID || t == mjGEOM_CYLINDER; };
  const auto boxable = [](int t) {
    return t == mjGEOM_SPHERE || t == mjGEOM_CAPSULE || t == mjGEOM_ELLIPSOID ||
           t == mjGEOM_CYLINDER || t == mjGEOM_BOX;
  };
  return (convex_only(type1) || convex_only(type2)) && boxable(type1) && boxable(type2);
}

// Half-extents of the geom's box in its own frame (MuJoCo's size conventions per type).
void half_extents(const mjModel& m, int g, mjtNum h[3]) {
  const mjtNum* s = m.geom_size + 3 * g;
  switch (m.geom_type[g]) {
    case mjGEOM_SPHERE:
      h[0] = h[1] = h[2] = s[0];
      break;
    case mjGEOM_CAPSULE:  // radius, half-length of the segment, along z
      h[0] = h[1] = s[0];
      h[2] = s[1] + s[0];
      break;
    case mjGEOM_CYLINDER:  // radius, half-height, along z
      h[0] = h[1] = s[0];
      h[2] = s[1];
      break;
    default:  // box, ellipsoid: the three half-sizes
      h[0] = s[0];
      h[1] = s[1];
      h[2] = s[2];
      break;
  }
}

// Separating-axis test of two oriented boxes (centres c, row-major rotations R whose columns
// are the box axes, half-extents h), the second grown by `margin`: true if some axis separates
// them by more than the margin. The 15 axes: both boxes' faces, and their edges' cross products.
bool boxes_apart(const mjtNum c1[3], const mjtNum R1[9], const mjtNum h1[3], const mjtNum c2[3],
                 const mjtNum R2[9], const mjtNum h2[3], mjtNum margin) {
  // C = R1ᵀ R2 (box 2's axes in box 1's frame), t = R1ᵀ (c2 - c1).
  mjtNum C[3][3], A[3][3];
  const mjtNum d[3] = {c2[0] - c1[0], c2[1] - c1[1], c2[2] - c1[2]};
  mjtNum t[3];
  for (int i = 0; i < 3; ++i) {
    t[i] = R1[i] * d[0] + R1[3 + i] * d[1] + R1[6 + i] * d[2];
    for (int j = 0; j < 3; ++j) {
      C[i][j] = R1[i] * R2[j] + R1[3 + i] * R2[3 + j] + R1[6 + i] * R2[6 + j];
      // A small epsilon keeps near-parallel edge axes (cross products near zero) from
      // separating boxes that touch.
      A[i][j] = std::abs(C[i][j]) + 1e-9;
    }
  }
  const mjtNum e1[3] = {h1[0], h1[1], h1[2]};
  const mjtNum e2[3] = {h2[0] + margin, h2[1] + margin, h2[2] + margin};
  // Box 1's axes.
  for (int i = 0; i < 3; ++i) {
    const mjtNum r = e1[i] + e2[0] * A[i][0] + e2[1] * A[i][1] + e2[2] * A[i][2];
    if (std::abs(t[i]) > r) return true;
  }
  // Box 2's axes.
  for (int j = 0; j < 3; ++j) {
    const mjtNum r = e1[0] * A[0][j] + e1[1] * A[1][j] + e1[2] * A[2][j] + e2[j];
    const mjtNum s = t[0] * C[0][j] + t[1] * C[1][j] + t[2] * C[2][j];
    if (std::abs(s) > r) return true;
  }
  // Edge × edge: axis a_i × b_j.
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const mjtNum r =
          e1[i1] * A[i2][j] + e1[i2] * A[i1][j] + e2[j1] * A[i][j2] + e2[j2] * A[i][j1];
      const mjtNum s = t[i2] * C[i1][j] - t[i1] * C[i2][j];
      if (std::abs(s) > r) return true;
    }
  }
  return false;
}

}  // namespace

int builtin_contact_filter(const mjModel* m, int g1, int g2) {
  if (!(m->geom_contype[g1] & m->geom_conaffinity[g2]) &&
      !(m->geom_contype[g2] & m->geom_conaffinity[g1])) {
    return 1;
  }
  const int weld1 = m->body_weldid[m->geom_bodyid[g1]];
  const int weld2 = m->body_weldid[m->geom_bodyid[g2]];
  if (weld1 == weld2) return 1;
  const bool filter_parent = !(m->opt.disableflags & mjDSBL_FILTERPARENT) && weld1 && weld2;
  if (filter_parent) {
    const int parent1 = m->body_weldid[m->body_parentid[weld1]];
    const int parent2 = m->body_weldid[m->body_parentid[weld2]];
    if (weld1 == parent2 || weld2 == parent1) return 1;
  }
  return 0;
}

namespace {

// The table published on this thread (ScopedContactPairTable), or none.
thread_local const ContactPairTable* published_table = nullptr;

ContactPairRule rule_from_model(const mjModel* m, int g1, int g2) {
  if (builtin_contact_filter(m, g1, g2)) return ContactPairRule::skip;
  return goes_to_convex_collider(m->geom_type[g1], m->geom_type[g2]) ? ContactPairRule::box_test
                                                                     : ContactPairRule::collide;
}

// For a pair MuJoCo would send to its convex collider: 1 when the geoms' boxes, grown by the
// contact margin, are apart.
int boxes_apart_by_margin(const mjModel* m, const mjData* d, int g1, int g2) {
  // The margin MuJoCo will use for this pair (dynamic pairs: the larger geom margin; the
  // global override replaces it).
  mjtNum margin = std::max(m->geom_margin[g1], m->geom_margin[g2]);
  if (m->opt.enableflags & mjENBL_OVERRIDE) margin = m->opt.o_margin;
  // MuJoCo's own bounding-sphere test (the same expression, so the same answer) first: it is
  // cheaper, and rejects most pairs.
  const mjtNum* c1 = d->geom_xpos + 3 * g1;
  const mjtNum* c2 = d->geom_xpos + 3 * g2;
  if (mju_dist3(c1, c2) > m->geom_rbound[g1] + m->geom_rbound[g2] + margin) return 1;
  mjtNum h1[3], h2[3];
  half_extents(*m, g1, h1);
  half_extents(*m, g2, h2);
  return boxes_apart(c1, d->geom_xmat + 9 * g1, h1, c2, d->geom_xmat + 9 * g2, h2, margin) ? 1 : 0;
}

}  // namespace

ContactPairTable::ContactPairTable(const mjModel& m)
    : model_(&m),
      ngeom_(m.ngeom),
      disableflags_(m.opt.disableflags),
      rules_(static_cast<std::size_t>(m.ngeom) * static_cast<std::size_t>(m.ngeom)) {
  for (int g1 = 0; g1 < ngeom_; ++g1) {
    for (int g2 = 0; g2 < ngeom_; ++g2) {
      rules_[static_cast<std::size_t>(g1) * ngeom_ + g2] = rule_from_model(&m, g1, g2);
    }
  }
}

bool ContactPairTable::describes(const mjModel* m) const noexcept {
  return m == model_ && m->opt.disableflags == disableflags_;
}

ScopedContactPairTable::ScopedContactPairTable(const ContactPairTable& table) noexcept
    : previous_(published_table) {
  published_table = &table;
}

ScopedContactPairTable::~ScopedContactPairTable() {
  published_table = previous_;
}

int contact_prefilter(const mjModel* m, mjData* d, int g1, int g2) {
  const ContactPairTable* table = published_table;
  const ContactPairRule rule =
      table != nullptr && table->describes(m) ? table->rule(g1, g2) : rule_from_model(m, g1, g2);
  switch (rule) {
    case ContactPairRule::skip:
      return 1;
    case ContactPairRule::collide:
      return 0;
    case ContactPairRule::box_test:
      break;
  }
  return boxes_apart_by_margin(m, d, g1, g2);
}

void install_contact_prefilter() {
  static std::once_flag once;
  std::call_once(once, [] { mjcb_contactfilter = contact_prefilter; });
}

}  // namespace bodyfollow::sim
