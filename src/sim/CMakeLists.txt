# MuJoCo simulation of the robot and the study's scenes, behind core::RobotPort; offscreen
# camera (EGL surfaceless or OSMesa, picked at run time) and ray-cast base lasers.
find_package(ZLIB REQUIRED)
# EGL and OSMesa are opened at run time (gl_context.cpp); only their headers are needed here.
bodyfollow_module(sim
  SOURCES
    src/base_laser.cpp
    src/coherent_sort.cpp
    src/contact_prefilter.cpp
    src/gl_context.cpp
    src/gripper_fingers.cpp
    src/head_camera.cpp
    src/mujoco_errors.cpp
    src/mujoco_model.cpp
    src/mujoco_robot.cpp
    src/pinch_noslip.cpp
    src/png_writer.cpp
    src/realtime_pacer.cpp
    src/robot_mjcf.cpp
    src/safety_world_builder.cpp
    src/scene_description.cpp
    src/scene_mjcf.cpp
    src/task_monitor.cpp
  DEPENDS bodyfollow::core bodyfollow::kinematics Eigen3::Eigen mujoco::mujoco
  PRIVATE_DEPENDS yaml-cpp ZLIB::ZLIB ${CMAKE_DL_LIBS})
