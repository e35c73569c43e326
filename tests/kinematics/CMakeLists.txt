bodyfollow_test(kinematics_tests
  SOURCES
    robot_model_test.cpp
    fk_facts_test.cpp
    jacobian_test.cpp
    kdl_agreement_test.cpp
    allocation_test.cpp
    ik_random_test.cpp ik_pose_error_test.cpp ik_solver_test.cpp ik_teleop_test.cpp ik_allocation_test.cpp
    ik_track_lookahead_test.cpp ik_track_elbow_test.cpp
  DEPENDS bodyfollow::kinematics bodyfollow_kdl_reference)
target_sources(kinematics_tests PRIVATE ik_sqp_test.cpp)

# Its own executable: it replaces glibc's malloc family to count C allocations too.
bodyfollow_test(kinematics_malloc_tests
  SOURCES ik_malloc_test.cpp
  DEPENDS bodyfollow::kinematics)
