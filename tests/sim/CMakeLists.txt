bodyfollow_test(sim_tests
  SOURCES
    coherent_sort_test.cpp
    contact_prefilter_test.cpp
    mujoco_errors_test.cpp
    mujoco_robot_test.cpp
    pinch_noslip_test.cpp
    robot_mjcf_test.cpp
    scene_test.cpp
    task_monitor_test.cpp
  DEPENDS bodyfollow::sim mujoco::mujoco)

# The scripted reach-grasp-lift-place of every study object (20 seeded trials each; about
# 40 s of CPU per object in a release build, ~5 min in all). BODYFOLLOW_GRASP_TRIALS=N runs
# N trials instead.
bodyfollow_test(sim_grasp_tests SOURCES scripted_grasp_test.cpp
                DEPENDS bodyfollow::sim bodyfollow::kinematics mujoco::mujoco)

# The head camera, once per GL back end (each process can hold only one of them).
bodyfollow_test(sim_camera_tests SOURCES head_camera_test.cpp DEPENDS bodyfollow::sim)
add_executable(sim_camera_osmesa_tests head_camera_test.cpp)
target_link_libraries(sim_camera_osmesa_tests PRIVATE bodyfollow_test_support bodyfollow::sim
                                                      GTest::gtest GTest::gtest_main)
target_compile_definitions(sim_camera_osmesa_tests PRIVATE
                           BODYFOLLOW_SOURCE_DIR="${BODYFOLLOW_SOURCE_DIR}")
bodyfollow_apply_flags(sim_camera_osmesa_tests)
gtest_discover_tests(sim_camera_osmesa_tests TEST_SUFFIX .osmesa DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT BODYFOLLOW_GL=osmesa)

# Not a test: CPU time per physics step of scene files, with MuJoCo's timers (the profile in
# docs/simulation.md, "Benchmark").
add_executable(sim_step_profile step_profile.cpp)
target_link_libraries(sim_step_profile PRIVATE bodyfollow::sim mujoco::mujoco)
bodyfollow_apply_flags(sim_step_profile)
