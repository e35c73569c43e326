// The render thread never blocks the control loop: publish() is allocation-free and returns
// while the render thread is stuck in its sink; the newest snapshot wins.
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "allocation_counter.hpp"
#include "bodyfollow/gui/display_thread.hpp"
#include "bodyfollow/gui/example_states.hpp"
#include "display_fixture.hpp"

namespace bodyfollow::gui {
namespace {

TEST(TripleBuffer, ConsumerSeesOnlyTheNewestValue) {
  TripleBuffer<int> box(0);
  EXPECT_EQ(box.take(), nullptr);
  box.publish(1);
  box.publish(2);
  box.publish(3);
  const int* latest = box.take();
  ASSERT_NE(latest, nullptr);
  EXPECT_EQ(*latest, 3);
  EXPECT_EQ(box.take(), nullptr);  // nothing new since
  EXPECT_EQ(box.current(), 3);
  box.publish(4);
  ASSERT_NE(box.take(), nullptr);
  EXPECT_EQ(box.current(), 4);
}

TEST(TripleBuffer, ConcurrentValuesArriveWholeAndInOrder) {
  // Each value is a pair whose halves must match: a torn read would show up as a mismatch.
  struct Pair {
    std::uint64_t a = 0, b = 0;
  };
  TripleBuffer<Pair> box;
  constexpr std::uint64_t kCount = 200000;
  std::thread producer([&] {
    for (std::uint64_t i = 1; i <= kCount; ++i) box.publish({i, i});
  });
  std::uint64_t last = 0;
  while (last < kCount) {
    if (const Pair* p = box.take()) {
      ASSERT_EQ(p->a, p->b);
      ASSERT_GT(p->a, last);  // never older than what was already seen
      last = p->a;
    }
  }
  producer.join();
  EXPECT_EQ(last, kCount);
}

TEST(DisplayThread, PublishNeitherBlocksNorAllocatesWhileTheRendererIsBusy) {
  std::mutex m;
  std::condition_variable cv;
  bool release = false;
  std::uint64_t last_rendered = 0;
  DisplayThreadOptions options;
  options.layout.width = 320;  // small: the test is about threading, not drawing
  options.layout.height = 180;
  options.frames_per_second = 1000.0;
  options.camera_capacity_bytes = 640U * 480U * 3U;
  DisplayThread display(options, [&](const FrameView& frame, const DisplaySnapshot& s) {
    EXPECT_EQ(frame.width, 320);
    std::unique_lock lock(m);
    cv.wait(lock, [&] { return release; });  // the renderer is stuck until released
    last_rendered = s.sequence;
    cv.notify_all();
  });

  DisplaySnapshot snapshot =
      example_snapshot(ExampleState::coupled_boundary, testing::marker_kinematics());
  constexpr std::uint64_t kPublishes = 500;
  std::size_t allocations = 0;
  {
    const bodyfollow::testing::AllocationScope scope;
    for (std::uint64_t i = 1; i <= kPublishes; ++i) {
      snapshot.sequence = i;
      display.publish(snapshot);  // would deadlock here if publish waited for the sink
    }
    allocations = scope.allocations();
  }
  EXPECT_EQ(allocations, 0U);
  {
    std::unique_lock lock(m);
    release = true;
    cv.notify_all();
    // The newest snapshot is rendered in the end (intermediate ones may be dropped).
    ASSERT_TRUE(
        cv.wait_for(lock, std::chrono::seconds(30), [&] { return last_rendered == kPublishes; }))
        << "last rendered " << last_rendered;
  }
  display.stop();
  EXPECT_GE(display.frames_rendered(), 1U);
  EXPECT_LT(display.frames_rendered(), kPublishes);  // most snapshots were superseded
}

}  // namespace
}  // namespace bodyfollow::gui
