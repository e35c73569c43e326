# One control tick end to end: robot state from a RobotPort, the controller step, arm IK,
# commands back to the port. Above core and kinematics (the core cannot run IK).
bodyfollow_module(session
  SOURCES
    src/robot_reader.cpp
    src/arm_ik.cpp
    src/port_commands.cpp
    src/session.cpp
    src/scripted_operator.cpp
  DEPENDS bodyfollow::core bodyfollow::kinematics bodyfollow::config Eigen3::Eigen)
