#include "bodyfollow/gui/display_thread.hpp"

#include <chrono>

namespace bodyfollow::gui {

DisplayThread::DisplayThread(const DisplayThreadOptions& options, FrameSink sink)
    : options_(options), sink_(std::move(sink)) {
  mailbox_.reserve_each(
      [&](DisplaySnapshot& slot) { slot.camera.rgb.reserve(options_.camera_capacity_bytes); });
  thread_ = std::thread([this] { run(); });
}

DisplayThread::~DisplayThread() {
  stop();
}

void DisplayThread::publish(const DisplaySnapshot& snapshot) {
  mailbox_.publish(snapshot);
  published_.fetch_add(1, std::memory_order_acq_rel);
  published_.notify_one();
}

void DisplayThread::stop() {
  if (!thread_.joinable()) return;
  running_.store(false, std::memory_order_release);
  published_.fetch_add(1, std::memory_order_acq_rel);
  published_.notify_one();
  thread_.join();
}

void DisplayThread::run() {
  // The renderer lives on this thread: Cairo state is never shared.
  DisplayRenderer renderer(options_.layout);
  using Clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / options_.frames_per_second));
  std::uint64_t seen = 0;
  auto next_frame = Clock::now();
  while (true) {
    published_.wait(seen, std::memory_order_acquire);
    seen = published_.load(std::memory_order_acquire);
    if (!running_.load(std::memory_order_acquire)) break;
    const DisplaySnapshot* snapshot = mailbox_.take();
    if (snapshot == nullptr) continue;
    const FrameView frame = renderer.render(*snapshot);
    if (sink_) sink_(frame, *snapshot);
    frames_rendered_.fetch_add(1, std::memory_order_acq_rel);
    // Cap the frame rate; snapshots published meanwhile wait in the mailbox (latest wins).
    next_frame += period;
    const auto now = Clock::now();
    if (next_frame < now) next_frame = now;
    std::this_thread::sleep_until(next_frame);
  }
}

}  // namespace bodyfollow::gui
