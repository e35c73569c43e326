#pragma once
// Replaying a session through the controller: every recorded (input, robot, perception, t)
// goes through the same Controller::step, with the tick's recorded channel modes applied
// first, and the new StepResult must equal the recorded one bit for bit (same build, same
// configuration). The per-tick Replayer is what a session loop reuses (e.g. to re-render the
// operator view while checking); replay() runs it over a whole log.
#include <cstddef>
#include <optional>
#include <span>
#include <string>

#include "bodyfollow/core/controller.hpp"
#include "bodyfollow/eval/session_meta.hpp"
#include "bodyfollow/eval/tick_record.hpp"

namespace bodyfollow::eval {

struct FieldMismatch {
  std::size_t tick = 0;  // index of the record
  double t = 0.0;
  std::string field;  // dotted path, e.g. "result.commands.base.vx"
  std::string recorded;
  std::string replayed;
};

class Replayer {
 public:
  explicit Replayer(const core::ControllerConfig& config) : controller_(config) {}
  // Steps the controller with the record's inputs and its recorded modes; returns the result.
  [[nodiscard]] const core::StepResult& step(const TickRecord& record);
  // Whether the last step() reproduced `record.result` exactly.
  [[nodiscard]] bool matches(const TickRecord& record) const;
  // The first differing field of the last step() against `record` (none when it matches).
  [[nodiscard]] std::optional<FieldMismatch> first_difference(const TickRecord& record,
                                                              std::size_t tick) const;
  [[nodiscard]] core::Controller& controller() { return controller_; }

 private:
  core::Controller controller_;
  core::StepResult last_;
};

struct ReplayReport {
  std::size_t ticks = 0;
  std::size_t matches = 0;
  std::optional<FieldMismatch> first_mismatch;
  [[nodiscard]] bool ok() const { return matches == ticks; }
};

[[nodiscard]] ReplayReport replay(const core::ControllerConfig& config,
                                  std::span<const TickRecord> records);

// The controller configuration stored in the log's header (its config_yaml, checked against
// config_hash). Throws std::runtime_error naming `source` when it does not load.
[[nodiscard]] core::ControllerConfig controller_config_from(const SessionMeta& meta,
                                                            std::string_view source);

}  // namespace bodyfollow::eval
