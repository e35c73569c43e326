// Fuzz driver for controller + safety layer: N seeded random and malformed ticks, every
// output checked against the safety invariants (safety_fuzz_driver.hpp).
//   safety_fuzz [--inputs N] [--seed S] [--json]
// Exit status 0 when no invariant was violated and every rule was exercised, 1 otherwise.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "safety_fuzz_driver.hpp"

int main(int argc, char** argv) {
  std::uint64_t inputs = 1000000;
  std::uint64_t seed = 1;
  bool json = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--inputs") == 0 && i + 1 < argc) {
      inputs = std::strtoull(argv[++i], nullptr, 10);
    } else if (std::strcmp(argv[i], "--seed") == 0 && i + 1 < argc) {
      seed = std::strtoull(argv[++i], nullptr, 10);
    } else if (std::strcmp(argv[i], "--json") == 0) {
      json = true;
    } else {
      std::fprintf(stderr, "usage: %s [--inputs N] [--seed S] [--json]\n", argv[0]);
      return 2;
    }
  }
  bodyfollow::fuzz::FuzzStats s;
  bodyfollow::fuzz::SafetyFuzzer fuzzer(seed);
  fuzzer.run(inputs, s);
  const auto u = [](std::uint64_t x) { return static_cast<unsigned long long>(x); };
  if (json) {
    std::printf(
        "{\"inputs\": %llu, \"seed\": %llu, \"violations\": %llu, \"non_finite\": %llu, "
        "\"joint_limit\": %llu, \"joint_step\": %llu, \"held_moved\": %llu, \"base_speed\": %llu, "
        "\"base_toward\": %llu, \"stale_moving\": %llu, \"end_effector\": %llu}\n",
        u(s.inputs), u(seed), u(s.violations()), u(s.non_finite), u(s.joint_limit), u(s.joint_step),
        u(s.held_moved), u(s.base_speed), u(s.base_toward), u(s.stale_moving), u(s.end_effector));
  } else {
    std::printf("safety_fuzz: %llu inputs, seed %llu\n", u(s.inputs), u(seed));
    std::printf(
        "  violations: non-finite %llu, joint limit %llu, joint step %llu, held arm moved "
        "%llu, base speed %llu, base toward obstacle %llu, stale but moving %llu, "
        "end effector toward furniture %llu\n",
        u(s.non_finite), u(s.joint_limit), u(s.joint_step), u(s.held_moved), u(s.base_speed),
        u(s.base_toward), u(s.stale_moving), u(s.end_effector));
    std::printf(
        "  exercised: rejected %llu, stale %llu, world invalid %llu, damped %llu, "
        "stopped %llu, elbow holds %llu, end effector filtered %llu, joint clamped "
        "%llu, velocity cut %llu, singular %llu\n",
        u(s.rejected), u(s.stale), u(s.world_invalid), u(s.damped), u(s.stopped), u(s.elbow_holds),
        u(s.ee_filtered), u(s.position_clamped), u(s.velocity_cut), u(s.singular));
  }
  const bool exercised = s.rejected > 0 && s.stale > 0 && s.world_invalid > 0 && s.damped > 0 &&
                         s.stopped > 0 && s.elbow_holds > 0 && s.ee_filtered > 0 &&
                         s.position_clamped > 0 && s.velocity_cut > 0 && s.singular > 0;
  if (!exercised && inputs >= 100000) {
    std::fprintf(stderr, "safety_fuzz: some rule was never exercised\n");
    return 1;
  }
  return s.violations() == 0 ? 0 : 1;
}
