#pragma once
// What the controller accepts as input (anything else: rejected with a status, safe hold).
namespace bodyfollow::core {

struct InputCheckConfig {
  double quaternion_tolerance = 1e-3;
  double max_magnitude = 1e6;
  double max_time_step = 0.1;
  friend bool operator==(const InputCheckConfig&, const InputCheckConfig&) = default;

  template <class V>
  void describe(V& v) {
    v.number("quaternion_tolerance", quaternion_tolerance, "", 1e-9, 0.1,
             "A quaternion is rejected when |norm - 1| exceeds this. XR runtimes deliver "
             "floats normalised to about 1e-7; 1e-3 admits round-off, not corruption.");
    v.number("max_magnitude", max_magnitude, "", 1.0, 1e12,
             "Largest |value| accepted in any position, angle or touchpad field (time "
             "excepted): far beyond anything physical, small enough that no sum overflows.");
    v.number("max_time_step", max_time_step, "s", 0.001, 10.0,
             "Longest time step integrated at once (torso target, head filter); a longer "
             "gap, e.g. after a stall, is integrated as this and reported.");
  }
};

}  // namespace bodyfollow::core
