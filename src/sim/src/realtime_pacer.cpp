#include "bodyfollow/sim/realtime_pacer.hpp"

#include <thread>

namespace bodyfollow::sim {

double RealtimePacer::wait_until(double sim_time) {
  const auto due = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                std::chrono::duration<double>(sim_time));
  const auto now = std::chrono::steady_clock::now();
  if (now >= due) return std::chrono::duration<double>(now - due).count();
  std::this_thread::sleep_until(due);
  return 0.0;
}

}  // namespace bodyfollow::sim
