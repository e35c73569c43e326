# Where the shipped data is ($BODYFOLLOW_DATA_DIR, else the source tree): the program's
# commands and its benchmarks read models/ and config/ from the same place.
add_library(bodyfollow_data_paths data_paths.cpp)
target_include_directories(bodyfollow_data_paths PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(bodyfollow_data_paths PRIVATE BODYFOLLOW_SOURCE_DIR="${BODYFOLLOW_SOURCE_DIR}")
bodyfollow_apply_flags(bodyfollow_data_paths)

# The one command-line program. Each subcommand group lives in its own cmd_<group>.cpp.
add_executable(bodyfollow
  main.cpp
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
  bodyfollow::sim bodyfollow::stats bodyfollow::report bodyfollow::eval bodyfollow_bench bodyfollow_data_paths
  CLI11::CLI11 nlohmann_json::nlohmann_json)
bodyfollow_apply_flags(bodyfollow)
