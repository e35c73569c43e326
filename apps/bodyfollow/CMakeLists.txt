# The one command-line program. Each subcommand group lives in its own cmd_<group>.cpp.
add_executable(bodyfollow
  main.cpp
  data_paths.cpp
  cmd_demo.cpp
  cmd_robot.cpp
  cmd_config.cpp
  cmd_sim.cpp
  desktop_operator.cpp
  cmd_display.cpp
  cmd_explain.cpp
  cmd_study.cpp
  cmd_analyze.cpp
  cmd_log.cpp
  log_demo.cpp
  replay_video.cpp)
target_link_libraries(bodyfollow PRIVATE
  bodyfollow::core bodyfollow::config bodyfollow::kinematics bodyfollow::session bodyfollow::gui
  bodyfollow::sim bodyfollow::stats bodyfollow::report bodyfollow::eval bodyfollow_bench
  CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(bodyfollow PRIVATE BODYFOLLOW_SOURCE_DIR="${BODYFOLLOW_SOURCE_DIR}")
bodyfollow_apply_flags(bodyfollow)
