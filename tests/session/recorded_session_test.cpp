// A simulated session recorded to a session log (the demo's path: Session on MuJoCo, the
// scripted operator, the task monitor, SessionWriter) reads back whole, carries the task's
// grasp event, and replays through the controller bit for bit.
#include <gtest/gtest.h>

#include <filesystem>

#include "bodyfollow/eval/replay.hpp"
#include "bodyfollow/eval/session_log.hpp"
#include "bodyfollow/eval/sim_recording.hpp"
#include "bodyfollow/session/scripted_operator.hpp"
#include "bodyfollow/sim/task_monitor.hpp"
#include "session_rig.hpp"

namespace bodyfollow::session {
namespace {

using testing::SessionRig;

std::filesystem::path temp_log(const char* name) {
  const auto path =
      std::filesystem::temp_directory_path() /
      (std::string("bodyfollow_") + name + "_" + std::to_string(::getpid()) + ".bflog");
  std::filesystem::remove(path);
  return path;
}

TEST(RecordedSession, ASimulatedSessionReplaysThroughTheControllerBitForBit) {
  SessionRig rig;
  const sim::SceneObject& bottle = rig.scene.objects[0];
  ScriptedOperatorConfig operator_config;
  operator_config.hand = core::Side::left;  // the bottle stands to the robot's left
  operator_config.retreat_distance = 0.0;
  operator_config.lift_height = 0.10;
  ScriptedOperator op(operator_config, {bottle.position[0], bottle.position[1], bottle.position[2]},
                      {0.67, -0.27, 0.55});
  sim::TaskMonitor monitor(rig.robot->model(), rig.scene);
  const auto path = temp_log("recorded_session");
  const eval::SessionMeta meta =
      eval::sim_session_meta(rig.scene, rig.config, "test", "coupled", 1);
  int grasps = 0;
  {
    eval::SessionWriter log(path, meta);
    eval::TickRecord record;
    const int body = mj_name2id(&rig.robot->model(), mjOBJ_BODY, bottle.name.c_str());
    for (int k = 0; k < 1000; ++k) {  // 10 s: look, reach, grasp, lift
      OperatorView view;
      view.t = rig.loop->time();
      view.robot = rig.loop->observe();
      const mjtNum* p = rig.robot->data().xpos + 3 * body;
      view.p_W_object = {p[0], p[1], p[2]};
      const SessionTick& tick = rig.loop->tick(op.act(view), core::Perception{});
      monitor.update(rig.robot->data(), rig.robot->time());
      eval::fill_tick_record(tick, monitor, record);
      for (const eval::TaskEvent& e : record.scene.event_view()) {
        grasps += e.kind == eval::TaskEventKind::grasp ? 1 : 0;
      }
      ASSERT_TRUE(log.write(record)) << "tick " << k;
    }
    log.flush();
    EXPECT_EQ(log.stats().dropped, 0u);
  }
  EXPECT_EQ(grasps, 1) << "the scripted operator should have lifted the bottle within 10 s";

  const eval::Session session = eval::read_session(path);
  ASSERT_EQ(session.ticks.size(), 1000u) << session.recovery_summary();
  const eval::ReplayReport report =
      eval::replay(eval::controller_config_from(session.meta, path.string()), session.ticks);
  EXPECT_TRUE(report.ok()) << report.matches << " of " << report.ticks << " match; first: "
                           << (report.first_mismatch ? report.first_mismatch->field : "");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace bodyfollow::session
