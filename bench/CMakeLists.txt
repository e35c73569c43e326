# Benchmarks, run as `bodyfollow bench <name> [--json]`. Each compares ours with the named
# reference in the same run; see docs/benchmarks.md.
# The KDL comparison, shared by benchmarks and tests.
add_library(bodyfollow_kdl_reference kdl/kdl_reference.cpp)
target_include_directories(bodyfollow_kdl_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bodyfollow_kdl_reference PUBLIC bodyfollow::kinematics bodyfollow_kdl)
bodyfollow_apply_flags(bodyfollow_kdl_reference)

add_library(bodyfollow_bench
  bench_registry.cpp
  bench_kinematics.cpp
  bench_sim.cpp
  bench_ik.cpp
  bench_log.cpp
  bench_controller.cpp
  bench_display.cpp
  bench_study.cpp)
target_include_directories(bodyfollow_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bodyfollow_bench
  PUBLIC CLI11::CLI11
  PRIVATE bodyfollow::core bodyfollow::config bodyfollow::kinematics bodyfollow::eval bodyfollow::gui bodyfollow::sim bodyfollow_kdl_reference bodyfollow_data_paths
          nlohmann_json::nlohmann_json)
bodyfollow_apply_flags(bodyfollow_bench)
