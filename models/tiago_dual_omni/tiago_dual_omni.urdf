<?xml version="1.0"?>
<!--
  TIAGo++ (tiago_dual) with the omnidirectional base, primitive-geometry description for bodyfollow.
  Written for this project from the numbers in the project's TIAGo facts sheet; see README.md in
  this folder for conventions, sources per section, inertia computation and simplifications.
  Joint and link names follow PAL's ROS 2 description. Units: metres, radians, kilograms.
  Plain URDF (no xacro). Root link: base_footprint (floor level, between the wheels).
-->
<robot name="tiago_dual_omni">

  <material name="tiago_white"><color rgba="0.9 0.9 0.9 1"/></material>
  <material name="tiago_grey"><color rgba="0.55 0.55 0.58 1"/></material>
  <material name="tiago_dark"><color rgba="0.2 0.2 0.22 1"/></material>
  <material name="tiago_black"><color rgba="0.05 0.05 0.05 1"/></material>

  <!-- =================== Omni base (facts 1.1, 2.1, 2.2, 3.1) =================== -->
  <link name="base_footprint"/>
  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.0762"/>
  </joint>
  <link name="base_link">
    <!-- inertia: solid box 0.717 0.497 0.2815 (bounding box of the three collision boxes) -->
    <inertial>
      <origin xyz="0.0026742 0.00027459 0.086363"/>
      <mass value="34.047"/>
      <inertia ixx="0.925656" ixy="0" ixz="0" iyy="1.68343" iyz="0" izz="2.15943"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.18925"/>
      <geometry><box size="0.717 0.497 0.0845"/></geometry>
      <material name="tiago_white"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.132"/>
      <geometry><box size="0.58 0.39 0.03"/></geometry>
      <material name="tiago_white"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.0335"/>
      <geometry><box size="0.705 0.48 0.167"/></geometry>
      <material name="tiago_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.18925"/>
      <geometry><box size="0.717 0.497 0.0845"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.132"/>
      <geometry><box size="0.58 0.39 0.03"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.0335"/>
      <geometry><box size="0.705 0.48 0.167"/></geometry>
    </collision>
  </link>
  <!-- suspension and mecanum wheel, front right -->
  <joint name="suspension_front_right_joint" type="fixed">
    <parent link="base_link"/>
    <child link="suspension_front_right_link"/>
    <origin xyz="0.244 -0.1725 0" rpy="0 0 -1.5707963267948966"/>
  </joint>
  <link name="suspension_front_right_link">
    <!-- no geometry in the facts; inertia of a nominal solid box 0.13 0.05 0.06 -->
    <inertial>
      <origin xyz="-0.058182 0.0043908 -0.0057695"/>
      <mass value="1.2879"/>
      <inertia ixx="0.000654683" ixy="0" ixz="0" iyy="0.00220016" iyz="0" izz="0.00208211"/>
    </inertial>
  </link>
  <joint name="wheel_front_right_joint" type="continuous">
    <parent link="suspension_front_right_link"/>
    <child link="wheel_front_right_link"/>
    <origin xyz="0.050675 0 0" rpy="-1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit effort="6" velocity="13.123359580052492"/>
  </joint>
  <link name="wheel_front_right_link">
    <inertial>
      <origin xyz="0 0 -0.011144"/>
      <mass value="0.70767"/>
      <inertia ixx="0.00117469" ixy="0" ixz="0" iyy="0.00117469" iyz="0" izz="0.00205452"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.0762" length="0.05"/></geometry>
      <material name="tiago_black"/>
    </visual>
    <collision>
      <geometry><cylinder radius="0.0762" length="0.05"/></geometry>
    </collision>
  </link>
  <!-- suspension and mecanum wheel, front left -->
  <joint name="suspension_front_left_joint" type="fixed">
    <parent link="base_link"/>
    <child link="suspension_front_left_link"/>
    <origin xyz="0.244 0.1725 0" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="suspension_front_left_link">
    <!-- no geometry in the facts; inertia of a nominal solid box 0.13 0.05 0.06 -->
    <inertial>
      <origin xyz="-0.058182 -0.0043908 -0.0057695"/>
      <mass value="1.2879"/>
      <inertia ixx="0.000654683" ixy="0" ixz="0" iyy="0.00220016" iyz="0" izz="0.00208211"/>
    </inertial>
  </link>
  <joint name="wheel_front_left_joint" type="continuous">
    <parent link="suspension_front_left_link"/>
    <child link="wheel_front_left_link"/>
    <origin xyz="0.050675 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit effort="6" velocity="13.123359580052492"/>
  </joint>
  <link name="wheel_front_left_link">
    <inertial>
      <origin xyz="0 0 0.011144"/>
      <mass value="0.70767"/>
      <inertia ixx="0.00117469" ixy="0" ixz="0" iyy="0.00117469" iyz="0" izz="0.00205452"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.0762" length="0.05"/></geometry>
      <material name="tiago_black"/>
    </visual>
    <collision>
      <geometry><cylinder radius="0.0762" length="0.05"/></geometry>
    </collision>
  </link>
  <!-- suspension and mecanum wheel, rear right -->
  <joint name="suspension_rear_right_joint" type="fixed">
    <parent link="base_link"/>
    <child link="suspension_rear_right_link"/>
    <origin xyz="-0.244 -0.1725 0" rpy="0 0 -1.5707963267948966"/>
  </joint>
  <link name="suspension_rear_right_link">
    <!-- no geometry in the facts; inertia of a nominal solid box 0.13 0.05 0.06 -->
    <inertial>
      <origin xyz="-0.058182 0.0043908 -0.0057695"/>
      <mass value="1.2879"/>
      <inertia ixx="0.000654683" ixy="0" ixz="0" iyy="0.00220016" iyz="0" izz="0.00208211"/>
    </inertial>
  </link>
  <joint name="wheel_rear_right_joint" type="continuous">
    <parent link="suspension_rear_right_link"/>
    <child link="wheel_rear_right_link"/>
    <origin xyz="0.050675 0 0" rpy="-1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit effort="6" velocity="13.123359580052492"/>
  </joint>
  <link name="wheel_rear_right_link">
    <inertial>
      <origin xyz="0 0 -0.011144"/>
      <mass value="0.70767"/>
      <inertia ixx="0.00117469" ixy="0" ixz="0" iyy="0.00117469" iyz="0" izz="0.00205452"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.0762" length="0.05"/></geometry>
      <material name="tiago_black"/>
    </visual>
    <collision>
      <geometry><cylinder radius="0.0762" length="0.05"/></geometry>
    </collision>
  </link>
  <!-- suspension and mecanum wheel, rear left -->
  <joint name="suspension_rear_left_joint" type="fixed">
    <parent link="base_link"/>
    <child link="suspension_rear_left_link"/>
    <origin xyz="-0.244 0.1725 0" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="suspension_rear_left_link">
    <!-- no geometry in the facts; inertia of a nominal solid box 0.13 0.05 0.06 -->
    <inertial>
      <origin xyz="-0.058182 -0.0043908 -0.0057695"/>
      <mass value="1.2879"/>
      <inertia ixx="0.000654683" ixy="0" ixz="0" iyy="0.00220016" iyz="0" izz="0.00208211"/>
    </inertial>
  </link>
  <joint name="wheel_rear_left_joint" type="continuous">
    <parent link="suspension_rear_left_link"/>
    <child link="wheel_rear_left_link"/>
    <origin xyz="0.050675 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit effort="6" velocity="13.123359580052492"/>
  </joint>
  <link name="wheel_rear_left_link">
    <inertial>
      <origin xyz="0 0 0.011144"/>
      <mass value="0.70767"/>
      <inertia ixx="0.00117469" ixy="0" ixz="0" iyy="0.00117469" iyz="0" izz="0.00205452"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.0762" length="0.05"/></geometry>
      <material name="tiago_black"/>
    </visual>
    <collision>
      <geometry><cylinder radius="0.0762" length="0.05"/></geometry>
    </collision>
  </link>
  <!-- base sensors and frames -->
  <joint name="base_imu_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_imu_link"/>
    <origin xyz="-0.287 0 0.092163" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="base_imu_link">
    <!-- nominal 0.02 x 0.02 x 0.01 box for inertia -->
    <inertial>
      <mass value="0.01"/>
      <inertia ixx="4.16667e-07" ixy="0" ixz="0" iyy="4.16667e-07" iyz="0" izz="6.66667e-07"/>
    </inertial>
  </link>
  <joint name="base_dock_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_dock_link"/>
    <origin xyz="0.3535 0 0.0596"/>
  </joint>
  <link name="base_dock_link">
    <!-- nominal 0.02 x 0.1 x 0.04 box for inertia -->
    <inertial>
      <mass value="0.032242"/>
      <inertia ixx="3.11673e-05" ixy="0" ixz="0" iyy="5.37367e-06" iyz="0" izz="2.79431e-05"/>
    </inertial>
  </link>
  <joint name="base_antenna_right_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_antenna_right_link"/>
    <origin xyz="-0.2015 -0.13 0.2165"/>
  </joint>
  <link name="base_antenna_right_link">
    <!-- nominal cylinder r 0.006, l 0.1 for inertia -->
    <inertial>
      <mass value="0.02311"/>
      <inertia ixx="1.94663e-05" ixy="0" ixz="0" iyy="1.94663e-05" iyz="0" izz="4.1598e-07"/>
    </inertial>
  </link>
  <joint name="base_antenna_left_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_antenna_left_link"/>
    <origin xyz="-0.2015 0.13 0.2165"/>
  </joint>
  <link name="base_antenna_left_link">
    <!-- nominal cylinder r 0.006, l 0.1 for inertia -->
    <inertial>
      <mass value="0.02311"/>
      <inertia ixx="1.94663e-05" ixy="0" ixz="0" iyy="1.94663e-05" iyz="0" izz="4.1598e-07"/>
    </inertial>
  </link>
  <joint name="base_front_laser_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_front_laser_link"/>
    <origin xyz="0.27512 -0.18297 0.13244" rpy="3.141592653589793 0 -0.7853981633974483"/>
  </joint>
  <link name="base_front_laser_link">
    <!-- SICK TiM; visual and inertia from a nominal cylinder r 0.03, l 0.086 (no collision) -->
    <inertial>
      <mass value="0.28922"/>
      <inertia ixx="0.00024333" ixy="0" ixz="0" iyy="0.00024333" iyz="0" izz="0.000130149"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.03" length="0.086"/></geometry>
      <material name="tiago_dark"/>
    </visual>
  </link>
  <joint name="base_rear_laser_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_rear_laser_link"/>
    <origin xyz="-0.27512 0.18297 0.13244" rpy="3.141592653589793 0 2.356194490192345"/>
  </joint>
  <link name="base_rear_laser_link">
    <!-- SICK TiM; visual and inertia from a nominal cylinder r 0.03, l 0.086 (no collision) -->
    <inertial>
      <mass value="0.28922"/>
      <inertia ixx="0.00024333" ixy="0" ixz="0" iyy="0.00024333" iyz="0" izz="0.000130149"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.03" length="0.086"/></geometry>
      <material name="tiago_dark"/>
    </visual>
  </link>
  <joint name="virtual_base_laser_joint" type="fixed">
    <parent link="base_link"/>
    <child link="virtual_base_laser_link"/>
    <origin xyz="0 0 0.13244"/>
  </joint>
  <link name="virtual_base_laser_link"/>

  <!-- =================== Torso (facts 1.2, 2.1, 2.2, 2.3) =================== -->
  <joint name="torso_fixed_joint" type="fixed">
    <parent link="base_link"/>
    <child link="torso_fixed_link"/>
    <origin xyz="-0.062 0 0.193"/>
  </joint>
  <link name="torso_fixed_link">
    <!-- inertia: solid box 0.41 0.265 0.5105 (bbox of this link's boxes and the column box) -->
    <inertial>
      <origin xyz="0.02435 -0.00464 0.159"/>
      <mass value="14.0136"/>
      <inertia ixx="0.386349" ixy="0" ixz="0" iyy="0.500648" iyz="0" izz="0.278316"/>
    </inertial>
    <visual>
      <origin xyz="0.085 0 0.02"/>
      <geometry><box size="0.4 0.265 0.057"/></geometry>
      <material name="tiago_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.05"/>
      <geometry><box size="0.25 0.265 0.052"/></geometry>
      <material name="tiago_grey"/>
    </visual>
    <collision>
      <origin xyz="0.085 0 0.02"/>
      <geometry><box size="0.4 0.265 0.057"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.05"/>
      <geometry><box size="0.25 0.265 0.052"/></geometry>
    </collision>
  </link>
  <joint name="torso_fixed_column_joint" type="fixed">
    <parent link="base_link"/>
    <child link="torso_fixed_column_link"/>
    <origin xyz="-0.062 0 0.195"/>
  </joint>
  <link name="torso_fixed_column_link">
    <inertial>
      <mass value="0.01"/>
      <inertia ixx="0.000225083" ixy="0" ixz="0" iyy="0.000213603" iyz="0" izz="0.000101187"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.275"/>
      <geometry><box size="0.18 0.2 0.55"/></geometry>
      <material name="tiago_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.275"/>
      <geometry><box size="0.232 0.26 0.45"/></geometry>
    </collision>
  </link>
  <joint name="torso_lift_joint" type="prismatic">
    <parent link="torso_fixed_link"/>
    <child link="torso_lift_link"/>
    <origin xyz="0 0 0.597"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.35" effort="2000" velocity="0.07"/>
    <dynamics damping="1000"/>
  </joint>
  <link name="torso_lift_link">
    <!-- inertia: solid box 0.403 0.479 0.467 (bbox of the collision boxes) -->
    <inertial>
      <origin xyz="0.04361 -0.00116 -0.17334"/>
      <mass value="9.594213"/>
      <inertia ixx="0.357808" ixy="0" ixz="0" iyy="0.304215" iyz="0" izz="0.313291"/>
    </inertial>
    <visual>
      <origin xyz="-0.023 0 -0.233"/>
      <geometry><box size="0.28 0.335 0.467"/></geometry>
      <material name="tiago_white"/>
    </visual>
    <visual>
      <origin xyz="0.16 0 -0.061"/>
      <geometry><box size="0.16 0.131 0.122"/></geometry>
      <material name="tiago_white"/>
    </visual>
    <visual>
      <origin xyz="0.023 0.18 -0.23756"/>
      <geometry><box size="0.11 0.119 0.095"/></geometry>
      <material name="tiago_white"/>
    </visual>
    <visual>
      <origin xyz="0.023 -0.18 -0.23756"/>
      <geometry><box size="0.11 0.119 0.095"/></geometry>
      <material name="tiago_white"/>
    </visual>
    <collision>
      <origin xyz="-0.023 0 -0.233"/>
      <geometry><box size="0.28 0.335 0.467"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.16 0 -0.061"/>
      <geometry><box size="0.16 0.131 0.122"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.023 0.18 -0.23756"/>
      <geometry><box size="0.11 0.119 0.095"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.023 -0.18 -0.23756"/>
      <geometry><box size="0.11 0.119 0.095"/></geometry>
    </collision>
  </link>

  <!-- =================== Head and head camera (facts 1.3, 2.1, 2.3, 4) =================== -->
  <joint name="head_1_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="head_1_link"/>
    <origin xyz="0.182 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.3089969389957472" upper="1.3089969389957472" effort="5.197" velocity="3"/>
    <dynamics damping="0.5" friction="1"/>
  </joint>
  <link name="head_1_link">
    <inertial>
      <origin xyz="-0.00508 0.00237 0.07229"/>
      <mass value="0.6222"/>
      <inertia ixx="0.00186437" ixy="0" ixz="0" iyy="0.00280825" iyz="0" izz="0.00171084"/>
    </inertial>
    <visual>
      <origin xyz="0.01 0 0.088"/>
      <geometry><box size="0.16 0.086 0.169"/></geometry>
      <material name="tiago_white"/>
    </visual>
    <collision>
      <origin xyz="0.01 0 0.088"/>
      <geometry><box size="0.16 0.086 0.169"/></geometry>
    </collision>
  </link>
  <joint name="head_2_joint" type="revolute">
    <parent link="head_1_link"/>
    <child link="head_2_link"/>
    <origin xyz="0.005 0 0.098" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0471975511965976" upper="0.7853981633974483" effort="2.77" velocity="3"/>
    <dynamics damping="0.5" friction="1"/>
  </joint>
  <link name="head_2_link">
    <!-- head_2 +y is up at zero tilt -->
    <inertial>
      <origin xyz="0.047 0.05542 0.00022"/>
      <mass value="0.66123"/>
      <inertia ixx="0.00537409" ixy="0" ixz="0" iyy="0.00575623" iyz="0" izz="0.00368046"/>
    </inertial>
    <visual>
      <origin xyz="0.012 0.038 0"/>
      <geometry><box size="0.192 0.173 0.26"/></geometry>
      <material name="tiago_white"/>
    </visual>
    <collision>
      <origin xyz="0.012 0.038 0"/>
      <geometry><box size="0.192 0.173 0.26"/></geometry>
    </collision>
  </link>
  <joint name="head_front_camera_joint" type="fixed">
    <parent link="head_2_link"/>
    <child link="head_front_camera_link"/>
    <origin xyz="0.0908 0.08 0" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="head_front_camera_link">
    <!-- Orbbec Astra; nominal 0.04 x 0.165 x 0.03 box (visual, inertia); inside the head_2 collision box -->
    <inertial>
      <origin xyz="-0.00936 -3e-05 -0.00273"/>
      <mass value="0.2197"/>
      <inertia ixx="0.000514922" ixy="0" ixz="0" iyy="4.57708e-05" iyz="0" izz="0.000527738"/>
    </inertial>
    <visual>
      <origin xyz="-0.01 0.02 0"/>
      <geometry><box size="0.04 0.165 0.03"/></geometry>
      <material name="tiago_black"/>
    </visual>
  </link>
  <joint name="head_front_camera_optical_joint" type="fixed">
    <parent link="head_front_camera_link"/>
    <child link="head_front_camera_optical_frame"/>
    <origin rpy="-1.5707963267948966 0 -1.5707963267948966"/>
  </joint>
  <link name="head_front_camera_optical_frame"/>
  <joint name="head_front_camera_orbbec_aux_joint" type="fixed">
    <parent link="head_front_camera_link"/>
    <child link="head_front_camera_orbbec_aux_joint_frame"/>
  </joint>
  <link name="head_front_camera_orbbec_aux_joint_frame"/>
  <joint name="head_front_camera_rgb_joint" type="fixed">
    <parent link="head_front_camera_orbbec_aux_joint_frame"/>
    <child link="head_front_camera_rgb_frame"/>
    <origin xyz="0 0.022 0"/>
  </joint>
  <link name="head_front_camera_rgb_frame"/>
  <joint name="head_front_camera_rgb_optical_joint" type="fixed">
    <parent link="head_front_camera_rgb_frame"/>
    <child link="head_front_camera_rgb_optical_frame"/>
    <origin rpy="-1.5707963267948966 0 -1.5707963267948966"/>
  </joint>
  <link name="head_front_camera_rgb_optical_frame"/>
  <joint name="head_front_camera_depth_joint" type="fixed">
    <parent link="head_front_camera_rgb_frame"/>
    <child link="head_front_camera_depth_frame"/>
    <origin xyz="0 0.025 0"/>
  </joint>
  <link name="head_front_camera_depth_frame"/>
  <joint name="head_front_camera_depth_optical_joint" type="fixed">
    <parent link="head_front_camera_depth_frame"/>
    <child link="head_front_camera_depth_optical_frame"/>
    <origin rpy="-1.5707963267948966 0 -1.5707963267948966"/>
  </joint>
  <link name="head_front_camera_depth_optical_frame"/>

  <!-- =================== Right arm, reflect +1 (facts 1.4, 2.1, 2.3) =================== -->
  <joint name="arm_right_1_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="arm_right_1_link"/>
    <origin xyz="0.02556 -0.19 -0.171" rpy="0 0 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.1780972450961724" upper="1.5707963267948966" effort="43" velocity="1.95"/>
    <dynamics damping="40" friction="1"/>
  </joint>
  <link name="arm_right_1_link">
    <!-- inertia: solid capsule r 0.055, straight length 0.118 -->
    <inertial>
      <origin xyz="0.061191 -0.022397 -0.012835"/>
      <mass value="1.563428"/>
      <inertia ixx="0.00218342" ixy="0" ixz="0" iyy="0.00611729" iyz="0" izz="0.00611729"/>
    </inertial>
    <visual>
      <origin xyz="0.062 -0.018 -0.022" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.055" length="0.118"/></geometry>
      <material name="tiago_white"/>
    </visual>
    <visual>
      <origin xyz="0.003 -0.018 -0.022"/>
      <geometry><sphere radius="0.055"/></geometry>
      <material name="tiago_white"/>
    </visual>
    <visual>
      <origin xyz="0.121 -0.018 -0.022"/>
      <geometry><sphere radius="0.055"/></geometry>
      <material name="tiago_white"/>
    </visual>
    <collision>
      <origin xyz="0.062 -0.018 -0.022" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.055" length="0.118"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.003 -0.018 -0.022"/>
      <geometry><sphere radius="0.055"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.121 -0.018 -0.022"/>
      <geometry><sphere radius="0.055"/></geometry>
    </collision>
  </link>
  <joint name="arm_right_2_joint" type="revolute">
    <parent link="arm_right_1_link"/>
    <child link="arm_right_2_link"/>
    <origin xyz="0.125 -0.0195 -0.031" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.1780972450961724" upper="1.5707963267948966" effort="43" velocity="1.95"/>
    <dynamics damping="40" friction="1"/>
  </joint>
  <link name="arm_right_2_link">
    <!-- inertia: solid box 0.134 0.104 0.108 (bbox of the collision primitives) -->
    <inertial>
      <origin xyz="0.030432 0.000229 -0.005942"/>
      <mass value="1.800397"/>
      <inertia ixx="0.00337274" ixy="0" ixz="0" iyy="0.00444398" iyz="0" izz="0.00431675"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.002"/>
      <geometry><cylinder radius="0.052" length="0.108"/></geometry>
      <material name="tiago_grey"/>
    </visual>
    <visual>
      <origin xyz="0.056 0 0.002"/>
      <geometry><box size="0.052 0.09 0.108"/></geometry>
      <material name="tiago_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.002"/>
      <geometry><cylinder radius="0.052" length="0.108"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.056 0 0.002"/>
      <geometry><box size="0.052 0.09 0.108"/></geometry>
    </collision>
  </link>
  <joint name="arm_right_3_joint" type="revolute">
    <parent link="arm_right_2_link"/>
    <child link="arm_right_3_link"/>
    <origin xyz="0.0895 0 -0.0015" rpy="-1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7853981633974483" upper="3.9269908169872414" effort="26" velocity="2.35"/>
    <dynamics damping="40" friction="1"/>
  </joint>
  <link name="arm_right_3_link">
    <!-- inertia: solid capsule r 0.055, straight length 0.173 -->
    <inertial>
      <origin xyz="0.007418 -0.004361 -0.134194"/>
      <mass value="1.8"/>
      <inertia ixx="0.0106787" ixy="0" ixz="0" iyy="0.0106787" iyz="0" izz="0.0025604"/>
    </inertial>
    <visual>
      <origin xyz="-0.012 0.004 -0.132"/>
      <geometry><cylinder radius="0.055" length="0.173"/></geometry>
      <material name="tiago_white"/>
    </visual>
    <visual>
      <origin xyz="-0.012 0.004 -0.0455"/>
      <geometry><sphere radius="0.055"/></geometry>
      <material name="tiago_white"/>
    </visual>
    <visual>
      <origin xyz="-0.012 0.004 -0.2185"/>
      <geometry><sphere radius="0.055"/></geometry>
      <material name="tiago_white"/>
    </visual>
    <collision>
      <origin xyz="-0.012 0.004 -0.132"/>
      <geometry><cylinder radius="0.055" length="0.173"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.012 0.004 -0.0455"/>
      <geometry><sphere radius="0.055"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.012 0.004 -0.2185"/>
      <geometry><sphere radius="0.055"/></geometry>
    </collision>
  </link>
  <joint name="arm_right_4_joint" type="revolute">
    <parent link="arm_right_3_link"/>
    <child link="arm_right_4_link"/>
    <origin xyz="-0.02 -0.027 -0.222" rpy="-1.5707963267948966 -1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.39269908169872414" upper="2.356194490192345" effort="26" velocity="2.35"/>
    <dynamics damping="40" friction="1"/>
  </joint>
  <link name="arm_right_4_link">
    <!-- inertia: solid capsule r 0.055, straight length 0.133 -->
    <inertial>
      <origin xyz="-0.095658 0.014666 0.018133"/>
      <mass value="1.432697"/>
      <inertia ixx="0.00201292" ixy="0" ixz="0" iyy="0.00632443" iyz="0" izz="0.00632443"/>
    </inertial>
    <visual>
      <origin xyz="-0.07 0.009 0.023" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.055" length="0.133"/></geometry>
      <material name="tiago_grey"/>
    </visual>
    <visual>
      <origin xyz="-0.0035 0.009 0.023"/>
      <geometry><sphere radius="0.055"/></geometry>
      <material name="tiago_grey"/>
    </visual>
    <visual>
      <origin xyz="-0.1365 0.009 0.023"/>
      <geometry><sphere radius="0.055"/></geometry>
      <material name="tiago_grey"/>
    </visual>
    <collision>
      <origin xyz="-0.07 0.009 0.023" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.055" length="0.133"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.0035 0.009 0.023"/>
      <geometry><sphere radius="0.055"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.1365 0.009 0.023"/>
      <geometry><sphere radius="0.055"/></geometry>
    </collision>
  </link>
  <joint name="arm_right_5_joint" type="revolute">
    <parent link="arm_right_4_link"/>
    <child link="arm_right_5_link"/>
    <origin xyz="-0.162 0.02 0.027" rpy="1.5707963267948966 -1.5707963267948966 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="3" velocity="1.95"/>
    <dynamics damping="1" friction="1"/>
  </joint>
  <link name="arm_right_5_link">
    <!-- inertia: solid cylinder r 0.055, l 0.181 (the mesh bbox length) -->
    <inertial>
      <origin xyz="0.001078 -0.000151 -0.077173"/>
      <mass value="1.655819"/>
      <inertia ixx="0.00577274" ixy="0" ixz="0" iyy="0.00577274" iyz="0" izz="0.00250443"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.057"/>
      <geometry><cylinder radius="0.055" length="0.096"/></geometry>
      <material name="tiago_white"/>
    </visual>
    <visual>
      <origin xyz="0 0.04475 0.15" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.045" length="0.0425"/></geometry>
      <material name="tiago_white"/>
    </visual>
    <visual>
      <origin xyz="0 -0.04475 0.15" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.045" length="0.0425"/></geometry>
      <material name="tiago_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.057"/>
      <geometry><cylinder radius="0.055" length="0.096"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.04475 0.15" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.045" length="0.0425"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.04475 0.15" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.045" length="0.0425"/></geometry>
    </collision>
  </link>
  <joint name="arm_right_6_joint" type="revolute">
    <parent link="arm_right_5_link"/>
    <child link="arm_right_6_link"/>
    <origin xyz="0 0 0.15" rpy="0 -1.5707963267948966 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.413716694115407" upper="1.413716694115407" effort="6.6" velocity="1.76"/>
    <dynamics damping="1" friction="1"/>
  </joint>
  <link name="arm_right_6_link">
    <!-- inertia: solid sphere r 0.042 -->
    <inertial>
      <origin xyz="-0.000153 -0.003122 0.000183"/>
      <mass value="0.370063"/>
      <inertia ixx="0.000261116" ixy="0" ixz="0" iyy="0.000261116" iyz="0" izz="0.000261116"/>
    </inertial>
    <visual>
      <origin xyz="0.003 0 0"/>
      <geometry><sphere radius="0.042"/></geometry>
      <material name="tiago_grey"/>
    </visual>
    <collision>
      <origin xyz="0.003 0 0"/>
      <geometry><sphere radius="0.042"/></geometry>
    </collision>
  </link>
  <joint name="arm_right_7_joint" type="revolute">
    <parent link="arm_right_6_link"/>
    <child link="arm_right_7_link"/>
    <origin rpy="1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="6.6" velocity="1.76"/>
    <dynamics damping="1" friction="1"/>
  </joint>
  <link name="arm_right_7_link">
    <!-- inertia: no collision; nominal solid cylinder r 0.0225, l 0.046 -->
    <inertial>
      <origin xyz="1e-05 -3e-06 -0.007774"/>
      <mass value="0.234252"/>
      <inertia ixx="7.0954e-05" ixy="0" ixz="0" iyy="7.0954e-05" iyz="0" izz="5.9295e-05"/>
    </inertial>
  </link>
  <joint name="arm_right_tool_joint" type="fixed">
    <parent link="arm_right_7_link"/>
    <child link="arm_right_tool_link"/>
    <origin xyz="0 0 0.046" rpy="1.5707963267948966 -1.5707963267948966 3.141592653589793"/>
  </joint>
  <link name="arm_right_tool_link">
    <!-- x points along the arm (away from arm_7) -->
    <inertial>
      <mass value="0.1"/>
      <inertia ixx="1.25e-06" ixy="0" ixz="0" iyy="8.33333e-07" iyz="0" izz="8.33333e-07"/>
    </inertial>
    <visual>
      <origin rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.005" length="0.005"/></geometry>
      <material name="tiago_dark"/>
    </visual>
    <collision>
      <origin rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.005" length="0.005"/></geometry>
    </collision>
  </link>
  <!-- right wrist F/T sensor and gripper (facts 1.5, 2.1, 2.2, 2.3) -->
  <joint name="wrist_right_ft_joint" type="fixed">
    <parent link="arm_right_tool_link"/>
    <child link="wrist_right_ft_link"/>
    <origin xyz="0.00785 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
  </joint>
  <link name="wrist_right_ft_link">
    <!-- F/T sensor body; z along the arm -->
    <inertial>
      <mass value="0.1"/>
      <inertia ixx="1.47103e-05" ixy="0" ixz="0" iyy="1.47103e-05" iyz="0" izz="2.53125e-05"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.0225" length="0.0157"/></geometry>
      <material name="tiago_dark"/>
    </visual>
    <collision>
      <geometry><cylinder radius="0.0225" length="0.0157"/></geometry>
    </collision>
  </link>
  <joint name="wrist_right_tool_joint" type="fixed">
    <parent link="wrist_right_ft_link"/>
    <child link="wrist_right_ft_tool_link"/>
    <origin xyz="0 0 0.012725" rpy="-1.5707963267948966 -1.5707963267948966 0"/>
  </joint>
  <link name="wrist_right_ft_tool_link">
    <!-- tool flange; x along the arm, so the flange disc is turned onto x -->
    <inertial>
      <mass value="0.1"/>
      <inertia ixx="3.125e-05" ixy="0" ixz="0" iyy="1.64172e-05" iyz="0" izz="1.64172e-05"/>
    </inertial>
    <visual>
      <origin rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.025" length="0.00975"/></geometry>
      <material name="tiago_dark"/>
    </visual>
    <collision>
      <origin rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.025" length="0.00975"/></geometry>
    </collision>
  </link>
  <joint name="gripper_right_tool_joint" type="fixed">
    <parent link="wrist_right_ft_tool_link"/>
    <child link="gripper_right_tool_link"/>
    <origin xyz="0.01 0 0" rpy="1.5707963267948966 1.5707963267948966 -1.5707963267948966"/>
  </joint>
  <link name="gripper_right_tool_link"/>
  <joint name="gripper_right_joint" type="fixed">
    <parent link="wrist_right_ft_tool_link"/>
    <child link="gripper_right_link"/>
    <origin xyz="0.01 0 0" rpy="1.5707963267948966 1.5707963267948966 -1.5707963267948966"/>
  </joint>
  <link name="gripper_right_link">
    <!-- parallel gripper body; -z points from the wrist towards the fingertips -->
    <inertial>
      <origin xyz="-0.000294 0.000291 -0.033086"/>
      <mass value="0.60266"/>
      <inertia ixx="0.000981331" ixy="0" ixz="0" iyy="0.00120858" iyz="0" izz="0.00083835"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.04"/>
      <geometry><box size="0.103 0.078 0.116"/></geometry>
      <material name="tiago_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.04"/>
      <geometry><box size="0.103 0.078 0.116"/></geometry>
    </collision>
  </link>
  <joint name="gripper_right_right_finger_joint" type="prismatic">
    <parent link="gripper_right_link"/>
    <child link="gripper_right_right_finger_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.045" effort="16" velocity="0.05"/>
    <dynamics damping="80" friction="2"/>
  </joint>
  <link name="gripper_right_right_finger_link">
    <inertial>
      <origin xyz="0.00447 -0.010766 -0.121013"/>
      <mass value="0.10998"/>
      <inertia ixx="0.000133809" ixy="0" ixz="0" iyy="0.000111813" iyz="0" izz="2.3829e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.005 0 -0.165"/>
      <geometry><box size="0.01 0.05 0.11"/></geometry>
      <material name="tiago_dark"/>
    </visual>
    <collision>
      <origin xyz="0.005 0 -0.165"/>
      <geometry><box size="0.01 0.05 0.11"/></geometry>
    </collision>
  </link>
  <joint name="gripper_right_left_finger_joint" type="prismatic">
    <parent link="gripper_right_link"/>
    <child link="gripper_right_left_finger_link"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.045" effort="16" velocity="0.05"/>
    <dynamics damping="80" friction="2"/>
  </joint>
  <link name="gripper_right_left_finger_link">
    <inertial>
      <origin xyz="-0.00447 0.010766 -0.121013"/>
      <mass value="0.10998"/>
      <inertia ixx="0.000133809" ixy="0" ixz="0" iyy="0.000111813" iyz="0" izz="2.3829e-05"/>
    </inertial>
    <visual>
      <origin xyz="-0.005 0 -0.165"/>
      <geometry><box size="0.01 0.05 0.11"/></geometry>
      <material name="tiago_dark"/>
    </visual>
    <collision>
      <origin xyz="-0.005 0 -0.165"/>
      <geometry><box size="0.01 0.05 0.11"/></geometry>
    </collision>
  </link>
  <joint name="gripper_right_grasping_frame_joint" type="fixed">
    <parent link="gripper_right_link"/>
    <child link="gripper_right_grasping_frame"/>
    <origin xyz="0 0 -0.12" rpy="-1.5707963267948966 1.5707963267948966 0"/>
  </joint>
  <link name="gripper_right_grasping_frame"/>

  <!-- =================== Left arm, reflect -1 (facts 1.4, 2.1, 2.3) =================== -->
  <joint name="arm_left_1_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="arm_left_1_link"/>
    <origin xyz="0.02556 0.19 -0.171" rpy="3.141592653589793 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.1780972450961724" upper="1.5707963267948966" effort="43" velocity="1.95"/>
    <dynamics damping="40" friction="1"/>
  </joint>
  <link name="arm_left_1_link">
    <!-- inertia: solid capsule r 0.055, straight length 0.118 -->
    <inertial>
      <origin xyz="0.061191 -0.022397 0.012835"/>
      <mass value="1.563428"/>
      <inertia ixx="0.00218342" ixy="0" ixz="0" iyy="0.00611729" iyz="0" izz="0.00611729"/>
    </inertial>
    <visual>
      <origin xyz="0.062 -0.018 0.022" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.055" length="0.118"/></geometry>
      <material name="tiago_white"/>
    </visual>
    <visual>
      <origin xyz="0.003 -0.018 0.022"/>
      <geometry><sphere radius="0.055"/></geometry>
      <material name="tiago_white"/>
    </visual>
    <visual>
      <origin xyz="0.121 -0.018 0.022"/>
      <geometry><sphere radius="0.055"/></geometry>
      <material name="tiago_white"/>
    </visual>
    <collision>
      <origin xyz="0.062 -0.018 0.022" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.055" length="0.118"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.003 -0.018 0.022"/>
      <geometry><sphere radius="0.055"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.121 -0.018 0.022"/>
      <geometry><sphere radius="0.055"/></geometry>
    </collision>
  </link>
  <joint name="arm_left_2_joint" type="revolute">
    <parent link="arm_left_1_link"/>
    <child link="arm_left_2_link"/>
    <origin xyz="0.125 -0.0195 0.031" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.1780972450961724" upper="1.5707963267948966" effort="43" velocity="1.95"/>
    <dynamics damping="40" friction="1"/>
  </joint>
  <link name="arm_left_2_link">
    <!-- inertia: solid box 0.134 0.104 0.108 (bbox of the collision primitives) -->
    <inertial>
      <origin xyz="0.030432 0.000229 0.005942"/>
      <mass value="1.800397"/>
      <inertia ixx="0.00337274" ixy="0" ixz="0" iyy="0.00444398" iyz="0" izz="0.00431675"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.002"/>
      <geometry><cylinder radius="0.052" length="0.108"/></geometry>
      <material name="tiago_grey"/>
    </visual>
    <visual>
      <origin xyz="0.056 0 -0.002"/>
      <geometry><box size="0.052 0.09 0.108"/></geometry>
      <material name="tiago_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.002"/>
      <geometry><cylinder radius="0.052" length="0.108"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.056 0 -0.002"/>
      <geometry><box size="0.052 0.09 0.108"/></geometry>
    </collision>
  </link>
  <joint name="arm_left_3_joint" type="revolute">
    <parent link="arm_left_2_link"/>
    <child link="arm_left_3_link"/>
    <origin xyz="0.0895 0 -0.0015" rpy="-1.5707963267948966 3.141592653589793 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7853981633974483" upper="3.9269908169872414" effort="26" velocity="2.35"/>
    <dynamics damping="40" friction="1"/>
  </joint>
  <link name="arm_left_3_link">
    <!-- inertia: solid capsule r 0.055, straight length 0.173 -->
    <inertial>
      <origin xyz="0.007418 -0.004361 0.134194"/>
      <mass value="1.8"/>
      <inertia ixx="0.0106787" ixy="0" ixz="0" iyy="0.0106787" iyz="0" izz="0.0025604"/>
    </inertial>
    <visual>
      <origin xyz="-0.012 0.004 0.132"/>
      <geometry><cylinder radius="0.055" length="0.173"/></geometry>
      <material name="tiago_white"/>
    </visual>
    <visual>
      <origin xyz="-0.012 0.004 0.0455"/>
      <geometry><sphere radius="0.055"/></geometry>
      <material name="tiago_white"/>
    </visual>
    <visual>
      <origin xyz="-0.012 0.004 0.2185"/>
      <geometry><sphere radius="0.055"/></geometry>
      <material name="tiago_white"/>
    </visual>
    <collision>
      <origin xyz="-0.012 0.004 0.132"/>
      <geometry><cylinder radius="0.055" length="0.173"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.012 0.004 0.0455"/>
      <geometry><sphere radius="0.055"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.012 0.004 0.2185"/>
      <geometry><sphere radius="0.055"/></geometry>
    </collision>
  </link>
  <joint name="arm_left_4_joint" type="revolute">
    <parent link="arm_left_3_link"/>
    <child link="arm_left_4_link"/>
    <origin xyz="-0.02 -0.027 0.222" rpy="1.5707963267948966 -1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.39269908169872414" upper="2.356194490192345" effort="26" velocity="2.35"/>
    <dynamics damping="40" friction="1"/>
  </joint>
  <link name="arm_left_4_link">
    <!-- inertia: solid capsule r 0.055, straight length 0.133 -->
    <inertial>
      <origin xyz="0.095658 -0.014666 -0.018133"/>
      <mass value="1.432697"/>
      <inertia ixx="0.00201292" ixy="0" ixz="0" iyy="0.00632443" iyz="0" izz="0.00632443"/>
    </inertial>
    <visual>
      <origin xyz="0.07 -0.009 -0.023" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.055" length="0.133"/></geometry>
      <material name="tiago_grey"/>
    </visual>
    <visual>
      <origin xyz="0.0035 -0.009 -0.023"/>
      <geometry><sphere radius="0.055"/></geometry>
      <material name="tiago_grey"/>
    </visual>
    <visual>
      <origin xyz="0.1365 -0.009 -0.023"/>
      <geometry><sphere radius="0.055"/></geometry>
      <material name="tiago_grey"/>
    </visual>
    <collision>
      <origin xyz="0.07 -0.009 -0.023" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.055" length="0.133"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0035 -0.009 -0.023"/>
      <geometry><sphere radius="0.055"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.1365 -0.009 -0.023"/>
      <geometry><sphere radius="0.055"/></geometry>
    </collision>
  </link>
  <joint name="arm_left_5_joint" type="revolute">
    <parent link="arm_left_4_link"/>
    <child link="arm_left_5_link"/>
    <origin xyz="0.162 -0.02 -0.027" rpy="1.5707963267948966 -1.5707963267948966 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="3" velocity="1.95"/>
    <dynamics damping="1" friction="1"/>
  </joint>
  <link name="arm_left_5_link">
    <!-- inertia: solid cylinder r 0.055, l 0.181 (the mesh bbox length) -->
    <inertial>
      <origin xyz="0.001078 -0.000151 0.077173"/>
      <mass value="1.655819"/>
      <inertia ixx="0.00577274" ixy="0" ixz="0" iyy="0.00577274" iyz="0" izz="0.00250443"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.057"/>
      <geometry><cylinder radius="0.055" length="0.096"/></geometry>
      <material name="tiago_white"/>
    </visual>
    <visual>
      <origin xyz="0 0.04475 -0.15" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.045" length="0.0425"/></geometry>
      <material name="tiago_white"/>
    </visual>
    <visual>
      <origin xyz="0 -0.04475 -0.15" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.045" length="0.0425"/></geometry>
      <material name="tiago_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.057"/>
      <geometry><cylinder radius="0.055" length="0.096"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.04475 -0.15" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.045" length="0.0425"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.04475 -0.15" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.045" length="0.0425"/></geometry>
    </collision>
  </link>
  <joint name="arm_left_6_joint" type="revolute">
    <parent link="arm_left_5_link"/>
    <child link="arm_left_6_link"/>
    <origin xyz="0 0 -0.15" rpy="0 -1.5707963267948966 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.413716694115407" upper="1.413716694115407" effort="6.6" velocity="1.76"/>
    <dynamics damping="1" friction="1"/>
  </joint>
  <link name="arm_left_6_link">
    <!-- inertia: solid sphere r 0.042 -->
    <inertial>
      <origin xyz="-0.000153 -0.003122 0.000183"/>
      <mass value="0.370063"/>
      <inertia ixx="0.000261116" ixy="0" ixz="0" iyy="0.000261116" iyz="0" izz="0.000261116"/>
    </inertial>
    <visual>
      <origin xyz="-0.003 0 0"/>
      <geometry><sphere radius="0.042"/></geometry>
      <material name="tiago_grey"/>
    </visual>
    <collision>
      <origin xyz="-0.003 0 0"/>
      <geometry><sphere radius="0.042"/></geometry>
    </collision>
  </link>
  <joint name="arm_left_7_joint" type="revolute">
    <parent link="arm_left_6_link"/>
    <child link="arm_left_7_link"/>
    <origin rpy="1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="6.6" velocity="1.76"/>
    <dynamics damping="1" friction="1"/>
  </joint>
  <link name="arm_left_7_link">
    <!-- inertia: no collision; nominal solid cylinder r 0.0225, l 0.046 -->
    <inertial>
      <origin xyz="1e-05 -3e-06 -0.007774"/>
      <mass value="0.234252"/>
      <inertia ixx="7.0954e-05" ixy="0" ixz="0" iyy="7.0954e-05" iyz="0" izz="5.9295e-05"/>
    </inertial>
  </link>
  <joint name="arm_left_tool_joint" type="fixed">
    <parent link="arm_left_7_link"/>
    <child link="arm_left_tool_link"/>
    <origin xyz="0 0 -0.046" rpy="1.5707963267948966 1.5707963267948966 3.141592653589793"/>
  </joint>
  <link name="arm_left_tool_link">
    <!-- x points along the arm (away from arm_7) -->
    <inertial>
      <mass value="0.1"/>
      <inertia ixx="1.25e-06" ixy="0" ixz="0" iyy="8.33333e-07" iyz="0" izz="8.33333e-07"/>
    </inertial>
    <visual>
      <origin rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.005" length="0.005"/></geometry>
      <material name="tiago_dark"/>
    </visual>
    <collision>
      <origin rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.005" length="0.005"/></geometry>
    </collision>
  </link>
  <!-- left wrist F/T sensor and gripper (facts 1.5, 2.1, 2.2, 2.3) -->
  <joint name="wrist_left_ft_joint" type="fixed">
    <parent link="arm_left_tool_link"/>
    <child link="wrist_left_ft_link"/>
    <origin xyz="0.00785 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
  </joint>
  <link name="wrist_left_ft_link">
    <!-- F/T sensor body; z along the arm -->
    <inertial>
      <mass value="0.1"/>
      <inertia ixx="1.47103e-05" ixy="0" ixz="0" iyy="1.47103e-05" iyz="0" izz="2.53125e-05"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.0225" length="0.0157"/></geometry>
      <material name="tiago_dark"/>
    </visual>
    <collision>
      <geometry><cylinder radius="0.0225" length="0.0157"/></geometry>
    </collision>
  </link>
  <joint name="wrist_left_tool_joint" type="fixed">
    <parent link="wrist_left_ft_link"/>
    <child link="wrist_left_ft_tool_link"/>
    <origin xyz="0 0 0.012725" rpy="-1.5707963267948966 -1.5707963267948966 0"/>
  </joint>
  <link name="wrist_left_ft_tool_link">
    <!-- tool flange; x along the arm, so the flange disc is turned onto x -->
    <inertial>
      <mass value="0.1"/>
      <inertia ixx="3.125e-05" ixy="0" ixz="0" iyy="1.64172e-05" iyz="0" izz="1.64172e-05"/>
    </inertial>
    <visual>
      <origin rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.025" length="0.00975"/></geometry>
      <material name="tiago_dark"/>
    </visual>
    <collision>
      <origin rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.025" length="0.00975"/></geometry>
    </collision>
  </link>
  <joint name="gripper_left_tool_joint" type="fixed">
    <parent link="wrist_left_ft_tool_link"/>
    <child link="gripper_left_tool_link"/>
    <origin xyz="0.01 0 0" rpy="1.5707963267948966 1.5707963267948966 -1.5707963267948966"/>
  </joint>
  <link name="gripper_left_tool_link"/>
  <joint name="gripper_left_joint" type="fixed">
    <parent link="wrist_left_ft_tool_link"/>
    <child link="gripper_left_link"/>
    <origin xyz="0.01 0 0" rpy="1.5707963267948966 1.5707963267948966 -1.5707963267948966"/>
  </joint>
  <link name="gripper_left_link">
    <!-- parallel gripper body; -z points from the wrist towards the fingertips -->
    <inertial>
      <origin xyz="-0.000294 0.000291 -0.033086"/>
      <mass value="0.60266"/>
      <inertia ixx="0.000981331" ixy="0" ixz="0" iyy="0.00120858" iyz="0" izz="0.00083835"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.04"/>
      <geometry><box size="0.103 0.078 0.116"/></geometry>
      <material name="tiago_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.04"/>
      <geometry><box size="0.103 0.078 0.116"/></geometry>
    </collision>
  </link>
  <joint name="gripper_left_right_finger_joint" type="prismatic">
    <parent link="gripper_left_link"/>
    <child link="gripper_left_right_finger_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.045" effort="16" velocity="0.05"/>
    <dynamics damping="80" friction="2"/>
  </joint>
  <link name="gripper_left_right_finger_link">
    <inertial>
      <origin xyz="0.00447 -0.010766 -0.121013"/>
      <mass value="0.10998"/>
      <inertia ixx="0.000133809" ixy="0" ixz="0" iyy="0.000111813" iyz="0" izz="2.3829e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.005 0 -0.165"/>
      <geometry><box size="0.01 0.05 0.11"/></geometry>
      <material name="tiago_dark"/>
    </visual>
    <collision>
      <origin xyz="0.005 0 -0.165"/>
      <geometry><box size="0.01 0.05 0.11"/></geometry>
    </collision>
  </link>
  <joint name="gripper_left_left_finger_joint" type="prismatic">
    <parent link="gripper_left_link"/>
    <child link="gripper_left_left_finger_link"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.045" effort="16" velocity="0.05"/>
    <dynamics damping="80" friction="2"/>
  </joint>
  <link name="gripper_left_left_finger_link">
    <inertial>
      <origin xyz="-0.00447 0.010766 -0.121013"/>
      <mass value="0.10998"/>
      <inertia ixx="0.000133809" ixy="0" ixz="0" iyy="0.000111813" iyz="0" izz="2.3829e-05"/>
    </inertial>
    <visual>
      <origin xyz="-0.005 0 -0.165"/>
      <geometry><box size="0.01 0.05 0.11"/></geometry>
      <material name="tiago_dark"/>
    </visual>
    <collision>
      <origin xyz="-0.005 0 -0.165"/>
      <geometry><box size="0.01 0.05 0.11"/></geometry>
    </collision>
  </link>
  <joint name="gripper_left_grasping_frame_joint" type="fixed">
    <parent link="gripper_left_link"/>
    <child link="gripper_left_grasping_frame"/>
    <origin xyz="0 0 -0.12" rpy="-1.5707963267948966 1.5707963267948966 0"/>
  </joint>
  <link name="gripper_left_grasping_frame"/>

</robot>
