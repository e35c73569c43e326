// `bodyfollow replay`, `bodyfollow metrics` and `bodyfollow log ...`: session logs after the
// fact — exact replay through the controller, the study's measures, CSV export, the field
// list, and a scripted demo session to try them on.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bodyfollow/config/app_config.hpp"
#include "bodyfollow/config/yaml_reader.hpp"
#include "bodyfollow/core/names.hpp"
#include "bodyfollow/eval/measures.hpp"
#include "bodyfollow/eval/replay.hpp"
#include "bodyfollow/eval/session_log.hpp"
#include "bodyfollow/eval/tick_table.hpp"
#include "bodyfollow/kinematics/robot_model.hpp"
#include "commands.hpp"
#include "data_paths.hpp"
#include "log_demo.hpp"
#include "replay_video.hpp"

namespace bodyfollow::app {
namespace {

namespace fs = std::filesystem;

// Output to a file (-o) or stdout.
class Output {
 public:
  explicit Output(const std::string& path) {
    if (path.empty() || path == "-") return;
    file_.open(path);
    if (!file_) throw std::runtime_error("cannot write '" + path + "'");
  }
  std::ostream& stream() { return file_.is_open() ? file_ : std::cout; }

 private:
  std::ofstream file_;
};

eval::Session read_reporting(const std::string& path) {
  eval::Session s = eval::read_session(path);
  std::fprintf(stderr, "%s: %s\n", path.c_str(), s.recovery_summary().c_str());
  return s;
}

// The URDF a log names, resolved like the configuration's robot.urdf; the default model when
// the log names none or it is not found.
fs::path urdf_for(const eval::SessionMeta& meta) {
  if (!meta.urdf.empty()) {
    const fs::path named(meta.urdf);
    if (named.is_absolute() && fs::exists(named)) return named;
    if (fs::exists(data_dir() / named)) return data_dir() / named;
  }
  return default_urdf();
}

// ---- replay ----

void add_replay(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "replay", "Replay a session log through the controller; check every result matches");
  cmd->footer(
      "Builds the controller from the configuration stored in the log's header (its YAML and\n"
      "hash), then for every tick applies the recorded channel modes and calls the same step\n"
      "with the recorded operator input, robot state, perception and time. Every StepResult\n"
      "(status, fault, commands, presses, explanation) must equal the recorded one bit for\n"
      "bit; that holds for the same build and configuration.\n"
      "Prints ticks, matches and the first mismatch (tick, time, field, both values).\n"
      "Exit code 0 when everything matches, 1 otherwise.\n"
      "With --video F.mp4 (a simulated session: its task is a scene), the recorded commands\n"
      "also drive the simulator again (same scene, same seed) and the operator view is\n"
      "rendered to F.mp4; the re-simulated robot is compared with the recorded states.\n"
      "Example: bodyfollow log demo /tmp/demo.bflog && bodyfollow replay /tmp/demo.bflog\n"
      "         bodyfollow demo && bodyfollow replay out/demo/session.bflog --video /tmp/r.mp4");
  auto path = std::make_shared<std::string>();
  auto video = std::make_shared<std::string>();
  auto fps = std::make_shared<double>(15.0);
  cmd->add_option("LOG", *path, "Session log (.bflog)")->required();
  cmd->add_option("--video", *video, "Re-render the operator view of a simulated session (MP4)");
  cmd->add_option("--fps", *fps, "Frames per second of --video")
      ->check(CLI::Range(1.0, 60.0))
      ->capture_default_str();
  cmd->callback([path, video, fps] {
    const eval::Session s = read_reporting(*path);
    const eval::ReplayReport report =
        eval::replay(eval::controller_config_from(s.meta, *path), s.ticks);
    std::printf("replay %s: %zu ticks, %zu match, %zu differ\n", path->c_str(), report.ticks,
                report.matches, report.ticks - report.matches);
    if (report.first_mismatch) {
      const eval::FieldMismatch& m = *report.first_mismatch;
      std::printf(
          "first mismatch: tick %zu (t = %.17g s), field %s\n  recorded: %s\n  replayed: %s\n",
          m.tick, m.t, m.field.c_str(), m.recorded.c_str(), m.replayed.c_str());
    }
    std::printf("%s\n", report.ok() ? "MATCH: every result reproduced bit for bit" : "MISMATCH");
    if (!video->empty()) {
      const ReplayVideoResult v = render_replay_video(s, *video, *fps);
      std::printf(
          "wrote %s (%ld frames); re-simulated robot vs the recorded states: joints within "
          "%.3g, base within %.3g m\n",
          video->c_str(), v.frames, v.max_joint_difference, v.max_base_difference);
    }
    if (!report.ok()) throw CLI::RuntimeError(1);
  });
}

// ---- metrics ----

struct MetricsOptions {
  std::vector<std::string> logs;
  bool csv = false;
  bool json = false;
  std::string out;
  std::string config;
};

nlohmann::json to_json(const std::string& file, const eval::SessionMeta& meta,
                       const eval::Measures& m) {
  nlohmann::json j;
  j["file"] = file;
  j["participant"] = meta.participant;
  j["task"] = meta.task;
  j["interface"] = meta.interface;
  nlohmann::json summary;
  for (const auto& [name, value] : eval::summary_columns(m)) summary[name] = value;
  j["summary"] = summary;
  nlohmann::json actions = nlohmann::json::array();
  for (const eval::ManipulationAction& a : m.actions) {
    const std::string object =
        a.object < meta.objects.size() ? meta.objects[a.object].name : std::to_string(a.object);
    auto num = [](double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); };
    actions.push_back({{"kind", a.kind == eval::TaskEventKind::grasp ? "grasp" : "place"},
                       {"arm", std::string(core::to_string(a.arm))},
                       {"object", object},
                       {"t_event_s", a.t_event},
                       {"t_enter_s", num(a.t_enter)},
                       {"duration_s", num(a.duration)}});
  }
  j["actions"] = actions;
  return j;
}

void run_metrics(const MetricsOptions& o) {
  const config::AppConfig app = config::load<config::AppConfig>(o.config);
  struct Row {
    std::string file;
    eval::SessionMeta meta;
    eval::Measures measures;
  };
  std::vector<Row> rows;
  std::unique_ptr<kinematics::RobotModel> model;
  std::unique_ptr<eval::ArmModel> arms;
  fs::path model_path;
  for (const std::string& file : o.logs) {
    eval::Session s = read_reporting(file);
    const fs::path urdf = urdf_for(s.meta);
    if (!arms || urdf != model_path) {
      model =
          std::make_unique<kinematics::RobotModel>(kinematics::RobotModel::from_urdf_file(urdf));
      arms = std::make_unique<eval::ArmModel>(*model);
      model_path = urdf;
    }
    eval::Measures m = eval::compute_measures(s.meta, s.ticks, app.measures, *arms);
    rows.push_back({file, std::move(s.meta), std::move(m)});
  }
  Output out(o.out);
  std::ostream& os = out.stream();
  if (o.json) {
    nlohmann::json all = nlohmann::json::array();
    for (const Row& r : rows) all.push_back(to_json(r.file, r.meta, r.measures));
    os << all.dump(2) << "\n";
    return;
  }
  if (o.csv) {  // one row per log
    os << "file,participant,task,interface";
    for (const auto& [name, value] : eval::summary_columns(rows.front().measures))
      os << ',' << name;
    os << '\n';
    auto quoted = [](const std::string& s) {
      std::string q = "\"";
      for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
      return q + "\"";
    };
    for (const Row& r : rows) {
      os << quoted(r.file) << ',' << quoted(r.meta.participant) << ',' << quoted(r.meta.task) << ','
         << quoted(r.meta.interface);
      for (const auto& [name, value] : eval::summary_columns(r.measures)) os << ',' << value;
      os << '\n';
    }
    return;
  }
  // A Markdown table: one row per measure, one column per log.
  os << "| measure |";
  for (const Row& r : rows) os << ' ' << fs::path(r.file).filename().string() << " |";
  os << "\n|---|";
  for (std::size_t i = 0; i < rows.size(); ++i) os << "---:|";
  os << '\n';
  const auto first = eval::summary_columns(rows.front().measures);
  std::vector<std::vector<std::pair<std::string, std::string>>> columns;
  for (const Row& r : rows) columns.push_back(eval::summary_columns(r.measures));
  for (std::size_t i = 0; i < first.size(); ++i) {
    os << "| " << first[i].first << " |";
    for (const auto& c : columns) os << ' ' << c[i].second << " |";
    os << '\n';
  }
  for (const Row& r : rows) {
    for (const eval::ManipulationAction& a : r.measures.actions) {
      const std::string object = a.object < r.meta.objects.size() ? r.meta.objects[a.object].name
                                                                  : std::to_string(a.object);
      std::string duration = "NaN (end effector not inside at the event)";
      if (!std::isnan(a.duration)) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.3f s (entered at %.3f s)", a.duration, a.t_enter);
        duration = buf;
      }
      os << "\n"
         << fs::path(r.file).filename().string() << ": "
         << (a.kind == eval::TaskEventKind::grasp ? "grasp" : "place") << " of " << object
         << " by the " << core::to_string(a.arm) << " arm at " << a.t_event << " s: " << duration;
    }
  }
  if (!rows.front().measures.actions.empty()) os << '\n';
}

void add_metrics(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("metrics", "The study's measures of session logs (table, CSV, JSON)");
  cmd->footer(
      "Measures (paper, Sec. IV; definitions in docs/measures.md), the same code for human and\n"
      "simulated sessions:\n"
      "  completion_time_s      first record to the task_complete event (NaN: not completed)\n"
      "  grasps, places, mean_*_time_s   object manipulation time per action: from the end\n"
      "                         effector entering measures.manipulation_region_radius (0.3 m)\n"
      "                         around the target (the object for a grasp, the target region's\n"
      "                         centre for a place) to the event\n"
      "  presses_*              controller presses per hand and button, and touchpad presses\n"
      "                         by body direction F, B, S (left pad), R, U, D (right pad)\n"
      "  *_joint_limit_events   rising edges of 'a joint within measures.joint_limit_margin'\n"
      "  *_singularity_events   rising edges of 'kappa above measures.singularity_condition'\n"
      "  coupled_X_s, touchpad_X_s   seconds coupled control / the touchpad drove direction X\n"
      "Thresholds come from the measures section of --config (the same for every log).\n"
      "Default output: a Markdown table, one column per log, then the per-action times.\n"
      "Examples:\n"
      "  bodyfollow metrics logs/*.bflog --csv -o measures.csv\n"
      "  bodyfollow metrics session.bflog --json");
  auto o = std::make_shared<MetricsOptions>();
  o->config = default_config().string();
  cmd->add_option("LOG", o->logs, "Session log(s)")->required();
  auto* csv = cmd->add_flag("--csv", o->csv, "CSV: one row per log");
  cmd->add_flag("--json", o->json, "JSON: summary and every action per log")->excludes(csv);
  cmd->add_option("-o,--output", o->out, "Write to this file instead of stdout");
  cmd->add_option("-c,--config", o->config, "Configuration with the measures thresholds")
      ->capture_default_str();
  cmd->callback([o] { run_metrics(*o); });
}

// ---- log csv / info / schema / demo ----

void add_log_group(CLI::App& app) {
  auto* group = app.add_subcommand("log", "Session logs: CSV export, info, field list, demo");
  group->require_subcommand(1);

  auto* csv = group->add_subcommand("csv", "Export a session log as CSV: one row per tick");
  csv->footer(
      "One column per field of the tick record, named by its dotted path (e.g. t,\n"
      "input.hands.left.touchpad.y, result.commands.base.vx, result.explanation.base_vx.rule,\n"
      "scene.p_W_EE.left.x), in payload order; `bodyfollow log schema` lists them with types.\n"
      "Doubles print with 17 significant digits (exact), NaN/Inf/-Inf as such, bools 0/1,\n"
      "enums by name. Reads in pandas (pd.read_csv) and R (read.csv) as is.\n"
      "Example: bodyfollow log csv session.bflog -o session.csv");
  auto csv_in = std::make_shared<std::string>();
  auto csv_out = std::make_shared<std::string>();
  csv->add_option("LOG", *csv_in, "Session log")->required();
  csv->add_option("-o,--output", *csv_out, "CSV file (default: stdout)");
  csv->callback([csv_in, csv_out] {
    const eval::Session s = read_reporting(*csv_in);
    Output out(*csv_out);
    eval::write_csv(out.stream(), s.ticks);
  });

  auto* info = group->add_subcommand("info", "Print a log's metadata and recovery report");
  info->footer("Example: bodyfollow log info session.bflog");
  auto info_in = std::make_shared<std::string>();
  info->add_option("LOG", *info_in, "Session log")->required();
  info->callback([info_in] {
    const eval::Session s = eval::read_session(*info_in);
    const eval::SessionMeta& m = s.meta;
    std::printf("%s\n  %s\n", info_in->c_str(), s.recovery_summary().c_str());
    std::printf("  participant %s, task %s, interface %s, seed %llu\n", m.participant.c_str(),
                m.task.c_str(), m.interface.c_str(), static_cast<unsigned long long>(m.seed));
    std::printf("  modes: torso %s, base rotation %s, base forward/backward %s, sideways %s\n",
                std::string(core::to_string(m.modes.torso)).c_str(),
                std::string(core::to_string(m.modes.base_rotation)).c_str(),
                std::string(core::to_string(m.modes.base_forward_backward)).c_str(),
                std::string(core::to_string(m.modes.base_sideways)).c_str());
    std::printf("  software %s, config hash %s, urdf %s\n", m.software_version.c_str(),
                m.config_hash.c_str(), m.urdf.c_str());
    if (!s.ticks.empty()) {
      std::printf("  t from %.3f s to %.3f s\n", s.ticks.front().t, s.ticks.back().t);
    }
    for (const eval::SceneObject& o : m.objects) {
      std::printf("  object %s: target centre (%.3f, %.3f, %.3f) m, size (%.3f, %.3f, %.3f) m\n",
                  o.name.c_str(), o.target_centre.x, o.target_centre.y, o.target_centre.z,
                  o.target_size.x, o.target_size.y, o.target_size.z);
    }
  });

  auto* schema = group->add_subcommand("schema", "List the tick record's fields (the CSV columns)");
  schema->footer(
      "Byte offset in the tick payload (after its 2-byte version), type and dotted name of\n"
      "every field, in order. Types: f64 (IEEE-754 double, little-endian), bool (1 byte, 0/1),\n"
      "u8, i32 (little-endian), enum (1 byte; the names list values 0, 1, ...).\n"
      "docs/log_schema.md is the --markdown output:\n"
      "  bodyfollow log schema --markdown > docs/log_schema.md");
  auto markdown = std::make_shared<bool>(false);
  schema->add_flag("--markdown", *markdown, "Print a Markdown table");
  schema->callback([markdown] {
    if (*markdown) {
      std::fputs(eval::tick_schema_markdown().c_str(), stdout);
      return;
    }
    const auto fields = eval::tick_schema();
    for (const eval::FieldInfo& f : fields) {
      std::printf("%6zu  %-6s %s\n", f.offset,
                  f.type.rfind("enum", 0) == 0 ? "enum" : f.type.c_str(), f.name.c_str());
    }
    std::printf("%zu fields, %zu payload bytes (tick payload version %u)\n", fields.size(),
                eval::tick_payload_bytes(), static_cast<unsigned>(eval::kTickPayloadVersion));
  });

  auto* demo = group->add_subcommand("demo", "Record a scripted demo session (to try the tools)");
  demo->footer(
      "12 s at 100 Hz through the real controller and session writer, every channel in mode\n"
      "both: the left hand reaches a cup ahead (the base follows, eq. 5), grasps it, carries\n"
      "it left and places it; the head turns left (eq. 3) on the way and the right touchpad\n"
      "overrides the torso for a step up. The robot is ideal\n"
      "(the end effector is where its target is; no IK, so the arm joints stay at home).\n"
      "Example: bodyfollow log demo /tmp/demo.bflog && bodyfollow metrics /tmp/demo.bflog");
  auto demo_out = std::make_shared<std::string>();
  auto demo_config = std::make_shared<std::string>(default_config().string());
  demo->add_option("OUT", *demo_out, "Log file to create (must not exist)")->required();
  demo->add_option("-c,--config", *demo_config, "Configuration")->capture_default_str();
  demo->callback([demo_out, demo_config] {
    const config::AppConfig loaded = config::load<config::AppConfig>(*demo_config);
    const DemoSummary s = record_demo_session(*demo_out, loaded, loaded.robot.urdf);
    std::printf("%s: %zu ticks recorded, %zu dropped\n", demo_out->c_str(), s.ticks, s.dropped);
  });
  group->footer(
      "Session logs are written by the session loop (docs/measures.md, \"Log format\").\n"
      "Run `bodyfollow log <command> --help` for each command.");
}

}  // namespace

void add_log_commands(CLI::App& app) {
  add_replay(app);
  add_metrics(app);
  add_log_group(app);
}

}  // namespace bodyfollow::app
