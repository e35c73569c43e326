// PinchNoslip: MuJoCo's no-slip solver on only while both fingers of a gripper touch a cloth
// particle (not one finger), found from the real cleaning scene's contacts; off with 0
// iterations; no allocation.
#include "bodyfollow/sim/pinch_noslip.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>

#include "allocation_counter.hpp"
#include "bodyfollow/sim/mujoco_model.hpp"
#include "bodyfollow/sim/scene_description.hpp"
#include "sim_test_support.hpp"

namespace bodyfollow::sim {
namespace {

struct CleaningScene {
  CleaningScene()
      : model(load_model_file(scene_mjcf_path(testing::source_dir(), "cleaning"))),
        data(make_data(*model)) {
    mj_forward(model.get(), data.get());
  }

  [[nodiscard]] int id(mjtObj type, const char* name) const {
    const int i = mj_name2id(model.get(), type, name);
    EXPECT_GE(i, 0) << name;
    return i;
  }
  // World position of the first geom of a body (a finger's pad).
  [[nodiscard]] Eigen::Vector3d pad(const char* body) const {
    const int g = model->body_geomadr[id(mjOBJ_BODY, body)];
    return Eigen::Vector3d(data->geom_xpos + 3 * g);
  }
  // Moves the cloth so that its centre particle is at p, and recomputes the contacts.
  void cloth_at(const Eigen::Vector3d& p) {
    const int q = model->jnt_qposadr[id(mjOBJ_JOINT, "cloth_free")];
    for (int k = 0; k < 3; ++k) data->qpos[q + k] = p[k];
    mj_forward(model.get(), data.get());
  }
  // Each finger of the right gripper `opening` from the middle (the model's zero: closed).
  void right_fingers(double opening) {
    for (const char* joint :
         {"gripper_right_left_finger_joint", "gripper_right_right_finger_joint"}) {
      data->qpos[model->jnt_qposadr[id(mjOBJ_JOINT, joint)]] = opening;
    }
    mj_forward(model.get(), data.get());
  }
  // The right gripper's fingers closed on the centre particle: both pads overlap it.
  void pinch_cloth() {
    right_fingers(0.0);
    cloth_at(0.5 *
             (pad("gripper_right_left_finger_link") + pad("gripper_right_right_finger_link")));
  }

  ModelPtr model;
  DataPtr data;
};

// Updates `pinch` from the scene's contacts and checks what it decided.
void expect_update(CleaningScene& s, PinchNoslip& pinch, bool active, int iterations) {
  pinch.update(*s.model, *s.data);
  EXPECT_EQ(pinch.active(), active);
  EXPECT_EQ(s.model->opt.noslip_iterations, iterations);
}

TEST(PinchNoslip, StaysOffWhileTheClothOnlyRestsOnItsTable) {
  CleaningScene s;
  PinchNoslip pinch(*s.model, 4);
  s.model->opt.noslip_iterations = 7;  // update() decides, whatever was set since
  expect_update(s, pinch, false, 0);
}

TEST(PinchNoslip, KeepsAModelsOwnSettingWhenNothingIsPinched) {
  CleaningScene s;
  s.model->opt.noslip_iterations = 2;  // as an MJCF <option noslip_iterations="2"/> would
  PinchNoslip pinch(*s.model, 4);
  expect_update(s, pinch, false, 2);
  s.pinch_cloth();
  expect_update(s, pinch, true, 4);
}

TEST(PinchNoslip, StaysOffWhenOneFingerTouchesAParticle) {
  // As when a pad lands on the cloth on the way down to the pinch.
  CleaningScene s;
  PinchNoslip pinch(*s.model, 4);
  s.right_fingers(0.044);  // open, as at home: 9 cm between the pads
  s.cloth_at(s.pad("gripper_right_left_finger_link"));
  bool touching = false;
  for (int c = 0; c < s.data->ncon; ++c) {
    for (const int g : {s.data->contact[c].geom1, s.data->contact[c].geom2}) {
      touching |= s.model->geom_bodyid[g] == s.id(mjOBJ_BODY, "gripper_right_left_finger_link");
    }
  }
  ASSERT_TRUE(touching);  // the finger does touch the cloth
  expect_update(s, pinch, false, 0);
}

TEST(PinchNoslip, SwitchesOnWhileAGripperPinchesAParticleAndOffAfterUnlessZero) {
  CleaningScene s;
  PinchNoslip pinch(*s.model, 4);
  PinchNoslip off(*s.model, 0);  // 0 iterations: never on
  s.pinch_cloth();
  expect_update(s, off, false, 0);
  expect_update(s, pinch, true, 4);

  mj_resetData(s.model.get(), s.data.get());  // the cloth back on its table, the hand open
  mj_forward(s.model.get(), s.data.get());
  expect_update(s, pinch, false, 0);
}

TEST(PinchNoslip, UpdateAllocatesNothing) {
  CleaningScene s;
  PinchNoslip pinch(*s.model, 4);
  s.pinch_cloth();
  const testing::AllocationScope scope;
  pinch.update(*s.model, *s.data);
  EXPECT_EQ(scope.allocations(), 0U);
  EXPECT_TRUE(pinch.active());
}

}  // namespace
}  // namespace bodyfollow::sim
