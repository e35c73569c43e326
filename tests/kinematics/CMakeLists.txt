bodyfollow_test(kinematics_tests
  SOURCES
    robot_model_test.cpp
    fk_facts_test.cpp
    jacobian_test.cpp
    kdl_agreement_test.cpp
    allocation_test.cpp
  DEPENDS bodyfollow::kinematics bodyfollow_kdl_reference)
