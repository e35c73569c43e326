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

# The software version written into every session log: `git describe` at configure time
# when the source tree is a git checkout, else the project version.
find_package(Git QUIET)
set(BODYFOLLOW_SOFTWARE_VERSION "${PROJECT_VERSION}")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --tags
                  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                  OUTPUT_VARIABLE bodyfollow_git_describe
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE bodyfollow_git_rc)
  if(bodyfollow_git_rc EQUAL 0 AND bodyfollow_git_describe)
    set(BODYFOLLOW_SOFTWARE_VERSION "${PROJECT_VERSION}+${bodyfollow_git_describe}")
  endif()
endif()
set_source_files_properties(src/session_meta.cpp PROPERTIES COMPILE_DEFINITIONS
                            "BODYFOLLOW_SOFTWARE_VERSION=\"${BODYFOLLOW_SOFTWARE_VERSION}\"")
