bodyfollow_test(eval_tests
  SOURCES
    log_test.cpp
    tick_record_test.cpp
    session_log_test.cpp
    replay_test.cpp
    measures_test.cpp
    study_protocol_test.cpp
    participant_profile_test.cpp
    human_min_jerk_test.cpp
    human_fitts_test.cpp
    human_reach_test.cpp
    human_tremor_test.cpp
    human_reaction_test.cpp
    human_head_turn_test.cpp
    human_reclutch_test.cpp
    human_touchpad_test.cpp
    human_mode_chooser_test.cpp
    human_allocation_test.cpp
    participant_side_test.cpp
    participant_body_test.cpp
    participant_regrasp_test.cpp
    base_stall_test.cpp
    torso_progress_test.cpp
  DEPENDS bodyfollow::eval)

# Not a test: runs simulated-participant trials over seeds and prints the completion table
# (docs in the report of issue 9).
# The app's data folder lookup ($BODYFOLLOW_DATA_DIR, else the source tree): bodyfollow_data_paths.
add_executable(trial_completion trial_completion_main.cpp)
target_link_libraries(trial_completion PRIVATE bodyfollow::eval bodyfollow_data_paths)
bodyfollow_apply_flags(trial_completion)

add_executable(trial_trace trial_trace_main.cpp)
target_link_libraries(trial_trace PRIVATE bodyfollow::eval bodyfollow_data_paths)
bodyfollow_apply_flags(trial_trace)

# Trials on the MuJoCo scenes: slow, labelled `trial` to run alone (`ctest -L trial`).
add_executable(trial_runner_test trial_runner_test.cpp)
target_link_libraries(trial_runner_test PRIVATE bodyfollow::eval GTest::gtest GTest::gtest_main)
target_compile_definitions(trial_runner_test PRIVATE BODYFOLLOW_SOURCE_DIR="${BODYFOLLOW_SOURCE_DIR}")
bodyfollow_apply_flags(trial_runner_test)
gtest_discover_tests(trial_runner_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS trial TIMEOUT 600)
add_executable(pinch_reach pinch_reach_main.cpp)
target_link_libraries(pinch_reach PRIVATE bodyfollow::eval)
target_compile_definitions(pinch_reach PRIVATE BODYFOLLOW_SOURCE_DIR="${BODYFOLLOW_SOURCE_DIR}")
bodyfollow_apply_flags(pinch_reach)
add_executable(carry_reach carry_reach_main.cpp)
target_link_libraries(carry_reach PRIVATE bodyfollow::eval)
target_compile_definitions(carry_reach PRIVATE BODYFOLLOW_SOURCE_DIR="${BODYFOLLOW_SOURCE_DIR}")
bodyfollow_apply_flags(carry_reach)
