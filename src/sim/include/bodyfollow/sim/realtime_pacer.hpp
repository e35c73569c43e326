#pragma once
// Paces a simulation loop to the wall clock for `--realtime`: the only place in the sim module
// that reads a clock. The simulation itself never does (its time advances in advance()).
#include <chrono>

namespace bodyfollow::sim {

class RealtimePacer {
 public:
  RealtimePacer() : start_(std::chrono::steady_clock::now()) {}

  // Sleeps until `sim_time` seconds have passed on the wall clock since construction.
  // Returns how far behind real time the loop is (s, 0 when on time).
  double wait_until(double sim_time);

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace bodyfollow::sim
