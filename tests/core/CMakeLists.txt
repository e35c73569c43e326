# Tests of bodyfollow::core: one test per equation and per Table I row, Algorithm 1, modes,
# input rejection, configuration, allocation, the scripted sequence; properties separately.
bodyfollow_test(core_tests
  SOURCES
    threshold_test.cpp
    perception_coupling_test.cpp
    manipulation_coupling_test.cpp
    coupling_choice_test.cpp
    table1_test.cpp
    algorithm1_test.cpp
    channel_modes_test.cpp
    input_rejection_test.cpp
    controller_config_test.cpp
    allocation_test.cpp
    mapping_table_test.cpp
    scripted_sequence_test.cpp
    transport_types_test.cpp
  DEPENDS bodyfollow::core)

bodyfollow_test(core_property_tests
  SOURCES controller_properties_test.cpp
  DEPENDS bodyfollow::core rapidcheck_gtest)

# The configuration through the application's YAML loader (core alone links only Eigen).
if(TARGET bodyfollow::config)
  bodyfollow_test(core_config_yaml_tests
    SOURCES controller_config_yaml_test.cpp
    DEPENDS bodyfollow::core bodyfollow::config)
endif()

# The safety layer (issue 7): one test file per rule group, allocation, and properties over
# the fuzz driver's seeded streams (tests/fuzz).
bodyfollow_test(core_safety_tests
  SOURCES
    safety_watchdog_test.cpp
    safety_base_test.cpp
    safety_arm_test.cpp
    safety_joints_test.cpp
    safety_input_test.cpp
    safety_allocation_test.cpp
    safety_config_test.cpp
  DEPENDS bodyfollow::core)

bodyfollow_test(core_safety_property_tests
  SOURCES safety_properties_test.cpp
  DEPENDS bodyfollow::core)
target_include_directories(core_safety_property_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../fuzz)
