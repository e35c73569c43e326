# Pure real-time layer: value types, config structs, hybrid mapping, coupling, safety rules,
# session step. Eigen only (checked at the top level).
bodyfollow_module(core
  SOURCES
    src/arm_clutch.cpp
    src/base_channel.cpp
    src/controller.cpp
    src/coupling_choice.cpp
    src/head_mapping.cpp
    src/input_check.cpp
    src/manipulation_coupling.cpp
    src/mapping_table.cpp
    src/names.cpp
    src/perception_coupling.cpp
    src/safety_arms.cpp
    src/safety_base.cpp
    src/safety_geometry.cpp
    src/safety_joints.cpp
    src/safety_layer.cpp
    src/torso_channel.cpp
    src/touchpad.cpp
  DEPENDS Eigen3::Eigen)
