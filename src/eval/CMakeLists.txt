# Session logs, measures, replay, (later) synthetic operator, study runner, statistics.
find_package(ZLIB REQUIRED)
bodyfollow_module(eval
  SOURCES
    src/crc32.cpp
    src/log_file.cpp
    src/log_reader.cpp
    src/async_log_writer.cpp
    src/safety_summary.cpp
    src/tick_codec.cpp
    src/tick_table.cpp
    src/session_meta.cpp
    src/session_log.cpp
    src/replay.cpp
    src/measures.cpp
    src/sim_recording.cpp
    src/study_protocol.cpp
    src/study_table.cpp
    src/study_runner.cpp
    src/progress_line.cpp
    src/task_plan.cpp
    src/participant.cpp
    src/participant_hand.cpp
    src/participant_body.cpp
    src/trial_runner.cpp
    src/participant_profile.cpp
    src/human_min_jerk.cpp
    src/human_fitts.cpp
    src/human_reaction.cpp
    src/human_reach.cpp
    src/human_tremor.cpp
    src/human_head_turn.cpp
    src/human_reclutch.cpp
    src/human_touchpad.cpp
    src/human_mode_chooser.cpp
  DEPENDS bodyfollow::core bodyfollow::config bodyfollow::kinematics bodyfollow::session
          bodyfollow::sim Threads::Threads
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json ZLIB::ZLIB)

# The software version written into every session log and study record: `git describe` of the
# checkout when the binary is built (a target that runs on every build and rewrites the header
# only when the version changed), else the project version. At configure time it went stale
# with every commit after it in an incremental build.
find_package(Git QUIET)
set(bodyfollow_version_header ${CMAKE_CURRENT_BINARY_DIR}/generated/bodyfollow_software_version.hpp)
add_custom_target(bodyfollow_software_version
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${BODYFOLLOW_SOURCE_DIR}
                          -DPROJECT_VERSION=${PROJECT_VERSION} -DGIT_EXECUTABLE=${GIT_EXECUTABLE}
                          -DOUT=${bodyfollow_version_header}
                          -P ${BODYFOLLOW_SOURCE_DIR}/cmake/WriteSoftwareVersion.cmake
                  BYPRODUCTS ${bodyfollow_version_header}
                  COMMENT "Software version from git describe" VERBATIM)
add_dependencies(bodyfollow_eval bodyfollow_software_version)
target_include_directories(bodyfollow_eval PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
