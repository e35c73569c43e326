#pragma once
// The operator display on its own thread, fed by the control loop without blocking it.
//
// publish() copies the snapshot into a triple buffer and bumps an atomic counter: no lock,
// no wait, no allocation (once the slots' camera buffers have the capacity given at
// construction). The render thread wakes on the counter, renders only the newest snapshot
// (intermediate ones are dropped) at most frames_per_second times a second, and hands the
// frame to the sink (JPEG stream, MP4, PNG snapshots) on its own thread.
#include <atomic>
#include <cstdint>
#include <functional>
#include <thread>

#include "bodyfollow/gui/display_renderer.hpp"
#include "bodyfollow/gui/triple_buffer.hpp"

namespace bodyfollow::gui {

struct DisplayThreadOptions {
  DisplayLayout layout;
  double frames_per_second = 30.0;                        // upper bound on renders per second
  std::size_t camera_capacity_bytes = 1280U * 720U * 3U;  // reserved in every slot
};

class DisplayThread {
 public:
  // Called on the render thread with each rendered frame and the snapshot drawn.
  using FrameSink = std::function<void(const FrameView&, const DisplaySnapshot&)>;

  DisplayThread(const DisplayThreadOptions& options, FrameSink sink);
  ~DisplayThread();  // stops and joins
  DisplayThread(const DisplayThread&) = delete;
  DisplayThread& operator=(const DisplayThread&) = delete;

  // Control loop side: wait-free; allocation-free while the camera image fits the capacity.
  void publish(const DisplaySnapshot& snapshot);

  // Stops the render thread after its current frame (idempotent).
  void stop();

  [[nodiscard]] std::uint64_t frames_rendered() const {
    return frames_rendered_.load(std::memory_order_acquire);
  }

 private:
  void run();

  DisplayThreadOptions options_;
  FrameSink sink_;
  TripleBuffer<DisplaySnapshot> mailbox_;
  std::atomic<std::uint64_t> published_{0};
  std::atomic<std::uint64_t> frames_rendered_{0};
  std::atomic<bool> running_{true};
  std::thread thread_;
};

}  // namespace bodyfollow::gui
