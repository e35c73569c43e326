#pragma once
// MuJoCo's no-slip solver, switched on only while a gripper pinches a cloth particle.
//
// MuJoCo's friction is a soft constraint: a cloth particle squeezed between the pads creeps
// under the weight of the cloth hanging from it, at a rate set by the constraint's impedance,
// and on a long carry it slides out past the pad tips (docs/simulation.md, "Creep on a long
// carry"). The no-slip solver (mjOption.noslip_iterations) is MuJoCo's remedy: after the main
// solve it re-solves the friction forces without the soft-constraint regularisation, so a
// grip that friction can hold does not slip. On every step it cost the study about 40 %; a
// participant holds the cloth for a minute of a trial of several, so it runs only on the steps
// after one where both fingers of a gripper touched the same particle. Not on a touch by one
// finger: a pad landing on the cloth as the pinch goes down must let the particle slide away
// beneath it, as it does without the solver (switched on by any touch, 4 of 48 study trials
// ended `gave_up:cloth grasp`). Nothing else in the scene changes.
#include <cstdint>
#include <vector>

#include <mujoco/mujoco.h>

namespace bodyfollow::sim {

class PinchNoslip {
 public:
  // Finds the four finger links of both grippers and the cloth particles (the scene's contype,
  // scene_mjcf.hpp). `iterations` 0 leaves the model's own setting (the scenes': 0) as it is;
  // a model's own setting is kept whenever nothing is pinched.
  PinchNoslip(const mjModel& m, int iterations);

  // After a step: sets m.opt.noslip_iterations for the next one from that step's contacts
  // (`m` is the model given to the constructor). Allocates nothing.
  void update(mjModel& m, const mjData& d);

  // Whether the last update() found a particle between the fingers of a gripper.
  [[nodiscard]] bool active() const { return active_; }

 private:
  std::vector<std::int8_t> finger_;        // per geom: its finger's index, -1 if none
  std::vector<int> particle_;              // per geom: its particle's index, -1 if none
  std::vector<unsigned char> touched_by_;  // per particle: the fingers touching it
  int model_iterations_ = 0;               // the model's own noslip_iterations
  int iterations_ = 0;                     // while pinched
  bool active_ = false;
};

}  // namespace bodyfollow::sim
