#include "bodyfollow/eval/replay.hpp"

#include <stdexcept>

#include "bodyfollow/config/app_config.hpp"
#include "bodyfollow/config/yaml_reader.hpp"
#include "bodyfollow/eval/tick_table.hpp"

namespace bodyfollow::eval {

const core::StepResult& Replayer::step(const TickRecord& record) {
  controller_.set_modes(record.result.explanation.modes);
  last_ = controller_.step(record.input, record.robot, record.perception, record.t);
  return last_;
}

bool Replayer::matches(const TickRecord& record) const {
  TickRecord replayed = record;
  replayed.result = last_;
  return same_bits(record, replayed);
}

std::optional<FieldMismatch> Replayer::first_difference(const TickRecord& record,
                                                        std::size_t tick) const {
  if (matches(record)) return std::nullopt;
  const auto recorded = named_values(record.result);
  const auto replayed = named_values(last_);
  for (std::size_t i = 0; i < recorded.size(); ++i) {
    if (recorded[i].second != replayed[i].second) {
      return FieldMismatch{tick, record.t, recorded[i].first, recorded[i].second,
                           replayed[i].second};
    }
  }
  // Same text, different bits: two NaNs with different payloads.
  return FieldMismatch{tick, record.t, "result (a NaN bit pattern)", "NaN", "NaN"};
}

ReplayReport replay(const core::ControllerConfig& config, std::span<const TickRecord> records) {
  Replayer replayer(config);
  ReplayReport report;
  for (const TickRecord& record : records) {
    (void)replayer.step(record);
    if (replayer.matches(record)) {
      ++report.matches;
    } else if (!report.first_mismatch) {
      report.first_mismatch = replayer.first_difference(record, report.ticks);
    }
    ++report.ticks;
  }
  return report;
}

core::ControllerConfig controller_config_from(const SessionMeta& meta, std::string_view source) {
  if (meta.config_yaml.empty()) {
    throw std::runtime_error(std::string(source) + ": the header holds no configuration");
  }
  if (!meta.config_hash.empty() && config_hash(meta.config_yaml) != meta.config_hash) {
    throw std::runtime_error(std::string(source) + ": the stored configuration's hash " +
                             config_hash(meta.config_yaml) + " is not the recorded " +
                             meta.config_hash);
  }
  try {
    return config::parse<config::AppConfig>(meta.config_yaml,
                                            std::string(source) + " (header config_yaml)")
        .controller;
  } catch (const config::ConfigError& e) {
    std::string msg = std::string(source) + ": the stored configuration does not load:";
    for (const config::Problem& p : e.problems())
      msg += "\n  " + config::format_problem(e.source(), p);
    throw std::runtime_error(msg);
  }
}

}  // namespace bodyfollow::eval
