#pragma once
// One control tick as the session log keeps it: what came in (operator, robot, perception, t),
// what the controller made of it (the whole StepResult: status, commands, presses, the
// explanation with the channel modes in force), what was actually sent on (IK outcome, joint
// targets, base twist) and what the scene looked like (poses and task events).
//
// Plain values and fixed sizes only, so the session loop fills one in place each tick and
// encode_tick() serialises it into a preallocated buffer without allocating. The payload is
// written field by field, little-endian (never a memcpy of the struct: padding and ABI would
// leak into the file); docs/measures.md, "Log format", documents it and `bodyfollow log
// schema` prints every field in order.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "bodyfollow/core/commands.hpp"
#include "bodyfollow/core/controller.hpp"
#include "bodyfollow/core/geometry.hpp"
#include "bodyfollow/core/robot_port.hpp"

namespace bodyfollow::eval {

// Record type of a tick in the framed log (log_format.hpp); other ids are reserved.
inline constexpr std::uint16_t kTickRecordType = 1;
// Version of the tick payload layout. Version 2 will append a safety-report block after the
// scene block (the safety layer is written in parallel); readers accept every version they
// know and name the one they do not.
inline constexpr std::uint16_t kTickPayloadVersion = 1;

inline constexpr std::size_t kMaxObjects = 8;     // objects tracked in the scene block
inline constexpr std::size_t kMaxTaskEvents = 4;  // task events in one tick

// Outcome of one arm's inverse kinematics this tick, as plain numbers: whether IK ran, and
// then the kinematics module's IkStatus (ik_result.hpp) as its underlying value and the
// solver's iteration count.
struct ArmIkOutcome {
  bool ran = false;
  std::uint8_t status = 0;
  std::int32_t iterations = 0;
  friend bool operator==(const ArmIkOutcome&, const ArmIkOutcome&) = default;
};

enum class TaskEventKind : std::uint8_t {
  none = 0,
  grasp = 1,          // `object` is now held by `arm`
  release = 2,        // `arm` let go of `object` (anywhere)
  place = 3,          // `object` was released inside its target region
  task_complete = 4,  // the task's completion condition holds (object unused)
};
inline constexpr std::uint8_t kNoObject = 0xFF;

struct TaskEvent {
  TaskEventKind kind = TaskEventKind::none;
  core::Side arm = core::Side::left;
  std::uint8_t object = kNoObject;  // index into the metadata's object list
  friend bool operator==(const TaskEvent&, const TaskEvent&) = default;
};

// Where things were in the world frame W this tick (the simulator or a tracker fills it).
struct SceneTelemetry {
  core::Pose X_W_B;                                   // base_footprint in W
  std::array<core::Vec3, core::kSideCount> p_W_EE{};  // grasp frame of each arm in W
  std::array<core::Vec3, kMaxObjects> p_W_O{};        // object positions, first object_count
  std::uint8_t object_count = 0;
  std::array<TaskEvent, kMaxTaskEvents> events{};  // first event_count are this tick's
  std::uint8_t event_count = 0;

  // Adds an event; returns false (and keeps the first kMaxTaskEvents) when full.
  bool push(const TaskEvent& e) noexcept {
    if (event_count >= kMaxTaskEvents) return false;
    events[event_count++] = e;
    return true;
  }
  [[nodiscard]] std::span<const TaskEvent> event_view() const noexcept {
    return {events.data(), event_count};
  }
  friend bool operator==(const SceneTelemetry&, const SceneTelemetry&) = default;
};

struct TickRecord {
  double t = 0.0;  // s, the time handed to Controller::step
  core::OperatorInput input;
  core::RobotState robot;
  core::Perception perception;
  core::StepResult result;
  std::array<ArmIkOutcome, core::kSideCount> ik{};
  core::PortJointArray joint_targets{};  // position targets sent (kPortJointNames order)
  core::BaseTwist base_twist;            // twist sent to the base
  SceneTelemetry scene;
};

// Bytes of a version-1 tick payload (every payload of this version has exactly this size).
[[nodiscard]] std::size_t tick_payload_bytes() noexcept;

// Serialises `record` into `out`; returns the bytes written, 0 when `out` is too small.
// Allocates nothing.
[[nodiscard]] std::size_t encode_tick(const TickRecord& record,
                                      std::span<std::uint8_t> out) noexcept;

enum class DecodeError : std::uint8_t {
  none = 0,
  unknown_version,  // payload version this build does not know
  wrong_size,       // too short or too long for its version
  bad_value,        // a bool or enum byte out of range
};
struct DecodeResult {
  DecodeError error = DecodeError::none;
  std::uint16_t version = 0;  // the payload's version field
  std::size_t offset = 0;     // byte offset in the payload where decoding failed
};
// Parses a tick payload into `out`.
[[nodiscard]] DecodeResult decode_tick(std::span<const std::uint8_t> payload,
                                       TickRecord& out) noexcept;
[[nodiscard]] const char* to_string(DecodeError error) noexcept;

// Bitwise equality of two records (the encoded bytes compare equal): distinguishes -0.0 from
// 0.0 and treats equal NaN bit patterns as equal, as a replay check must.
[[nodiscard]] bool same_bits(const TickRecord& a, const TickRecord& b) noexcept;

}  // namespace bodyfollow::eval
