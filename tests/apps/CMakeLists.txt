# The program itself, run as a user runs it (these need ffmpeg/ffprobe and an EGL or OSMesa
# GL, like the demo).
add_test(NAME demo_replay_video
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/demo_replay_video.sh $<TARGET_FILE:bodyfollow>)
set_tests_properties(demo_replay_video PROPERTIES TIMEOUT 300)
# Mesa's GL (EGL or OSMesa) leaves allocations behind at exit that LeakSanitizer reports;
# they are not ours (tests/sim/head_camera_test.cpp explains), so leak detection is off for
# this program-level run. AddressSanitizer's other checks stay on.
set_tests_properties(demo_replay_video PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")

# A study killed mid-trial and resumed equals an uninterrupted one (issue 9).
add_test(NAME study_resume
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/study_resume.sh $<TARGET_FILE:bodyfollow>)
set_tests_properties(study_resume PROPERTIES TIMEOUT 900)

# `sim --mode` runs the controller guarded by the safety layer unless told otherwise.
add_test(NAME sim_guarded
         COMMAND bodyfollow sim --scene training --mode coupled --seconds 1)
set_tests_properties(sim_guarded PROPERTIES PASS_REGULAR_EXPRESSION "scripted operator, guarded:")
add_test(NAME sim_unguarded
         COMMAND bodyfollow sim --scene training --mode coupled --seconds 1 --unguarded)
set_tests_properties(sim_unguarded PROPERTIES PASS_REGULAR_EXPRESSION
                     "scripted operator, unguarded:")

# The version in session logs and study records is the commit built, not the one configured.
add_test(NAME software_version
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/software_version.sh $<TARGET_FILE:bodyfollow>
                 ${BODYFOLLOW_SOURCE_DIR} ${PROJECT_VERSION})
