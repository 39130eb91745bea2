<?xml version="1.0"?>
<!--
  Toyota HSR-B (HSR model 4S) for jamb.

  Kinematics: the same joint names, types, axes, origins and limits as Toyota's
  hsrb_description (hsrb4s), so forward kinematics agree exactly.
  Collision geometry: boxes, cylinders and spheres sized from the robot's published
  dimensions (base 430 mm diameter, height 1005 mm with the lift down, arm lift stroke
  690 mm, torso stroke 345 mm, arm segments 345 mm, hand about 130 mm long).
  In front of base_footprint are the three virtual planar base joints odom_x, odom_y,
  odom_t that the omni-base controller exposes, rooted at the fixed `odom` frame.
-->
<robot name="hsrb">

  <!-- ===================== virtual omni base ===================== -->
  <link name="odom"/>
  <joint name="odom_x" type="prismatic">
    <parent link="odom"/>
    <child link="odom_x_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-10.0" upper="10.0" effort="100.0" velocity="0.3"/>
  </joint>
  <link name="odom_x_link"/>
  <joint name="odom_y" type="prismatic">
    <parent link="odom_x_link"/>
    <child link="odom_y_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-10.0" upper="10.0" effort="100.0" velocity="0.3"/>
  </joint>
  <link name="odom_y_link"/>
  <joint name="odom_t" type="continuous">
    <parent link="odom_y_link"/>
    <child link="base_footprint"/>
    <axis xyz="0 0 1"/>
    <limit effort="100.0" velocity="1.0"/>
  </joint>

  <!-- ===================== base ===================== -->
  <link name="base_footprint"/>
  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
  </joint>
  <link name="base_link">
    <!-- base body: 430 mm diameter, top plate at 0.30 m -->
    <collision>
      <origin xyz="0 0 0.16" rpy="0 0 0"/>
      <geometry><cylinder radius="0.215" length="0.28"/></geometry>
    </collision>
    <!-- rear column carrying the arm lift rail, up to the torso -->
    <collision>
      <origin xyz="-0.085 0 0.50" rpy="0 0 0"/>
      <geometry><box size="0.13 0.20 0.40"/></geometry>
    </collision>
  </link>

  <joint name="base_roll_joint" type="continuous">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit effort="34.46" velocity="2.5"/>
    <parent link="base_link"/>
    <child link="base_roll_link"/>
  </joint>
  <link name="base_roll_link"/>

  <joint name="base_r_drive_wheel_joint" type="continuous">
    <origin xyz="-0.11 -0.133 0.04" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="11.067" velocity="20.8"/>
    <parent link="base_roll_link"/>
    <child link="base_r_drive_wheel_link"/>
  </joint>
  <link name="base_r_drive_wheel_link">
    <collision>
      <origin xyz="0 0 0" rpy="1.57079632679 0.0 0.0"/>
      <geometry><cylinder radius="0.04" length="0.03"/></geometry>
    </collision>
  </link>
  <joint name="base_l_drive_wheel_joint" type="continuous">
    <origin xyz="-0.11 0.133 0.04" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="11.067" velocity="20.8"/>
    <parent link="base_roll_link"/>
    <child link="base_l_drive_wheel_link"/>
  </joint>
  <link name="base_l_drive_wheel_link">
    <collision>
      <origin xyz="0 0 0" rpy="1.57079632679 0.0 0.0"/>
      <geometry><cylinder radius="0.04" length="0.03"/></geometry>
    </collision>
  </link>

  <joint name="base_r_passive_wheel_x_frame_joint" type="continuous">
    <origin xyz="0.1495 -0.055 0.03" rpy="0.0 0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit effort="1.0" velocity="3.0"/>
    <parent link="base_roll_link"/>
    <child link="base_r_passive_wheel_x_frame"/>
  </joint>
  <link name="base_r_passive_wheel_x_frame"/>
  <joint name="base_r_passive_wheel_y_frame_joint" type="continuous">
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="8.85" velocity="10.0"/>
    <parent link="base_r_passive_wheel_x_frame"/>
    <child link="base_r_passive_wheel_y_frame"/>
  </joint>
  <link name="base_r_passive_wheel_y_frame"/>
  <joint name="base_r_passive_wheel_z_joint" type="continuous">
    <axis xyz="0.0 0.0 1.0"/>
    <limit effort="8.85" velocity="10.0"/>
    <parent link="base_r_passive_wheel_y_frame"/>
    <child link="base_r_passive_wheel_z_link"/>
  </joint>
  <link name="base_r_passive_wheel_z_link">
    <collision>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>

  <joint name="base_l_passive_wheel_x_frame_joint" type="continuous">
    <origin xyz="0.1495 0.055 0.03" rpy="0.0 0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit effort="1.0" velocity="3.0"/>
    <parent link="base_roll_link"/>
    <child link="base_l_passive_wheel_x_frame"/>
  </joint>
  <link name="base_l_passive_wheel_x_frame"/>
  <joint name="base_l_passive_wheel_y_frame_joint" type="continuous">
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="8.85" velocity="10.0"/>
    <parent link="base_l_passive_wheel_x_frame"/>
    <child link="base_l_passive_wheel_y_frame"/>
  </joint>
  <link name="base_l_passive_wheel_y_frame"/>
  <joint name="base_l_passive_wheel_z_joint" type="continuous">
    <axis xyz="0.0 0.0 1.0"/>
    <limit effort="8.85" velocity="10.0"/>
    <parent link="base_l_passive_wheel_y_frame"/>
    <child link="base_l_passive_wheel_z_link"/>
  </joint>
  <link name="base_l_passive_wheel_z_link">
    <collision>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>

  <joint name="base_range_sensor_joint" type="fixed">
    <origin xyz="0.1675 0.0 0.1844" rpy="0.0 0.0 0.0"/>
    <parent link="base_link"/>
    <child link="base_range_sensor_link"/>
  </joint>
  <link name="base_range_sensor_link">
    <collision>
      <geometry><cylinder radius="0.03" length="0.06"/></geometry>
    </collision>
  </link>

  <joint name="base_imu_frame_joint" type="fixed">
    <origin xyz="0.0005 0.1296 0.181" rpy="0.0 0.0 0.0"/>
    <parent link="base_link"/>
    <child link="base_imu_frame"/>
  </joint>
  <link name="base_imu_frame"/>

  <joint name="base_f_bumper_joint" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0" effort="0" velocity="0"/>
    <parent link="base_link"/>
    <child link="base_f_bumper_link"/>
  </joint>
  <link name="base_f_bumper_link"/>
  <joint name="base_b_bumper_joint" type="revolute">
    <origin xyz="0.0 0.0013 0.0" rpy="0.0 0.0 3.14159265359"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0" effort="0" velocity="0"/>
    <parent link="base_link"/>
    <child link="base_b_bumper_link"/>
  </joint>
  <link name="base_b_bumper_link"/>

  <!-- ===================== torso and head ===================== -->
  <joint name="torso_lift_joint" type="prismatic">
    <origin xyz="0.0 0.0 0.752" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit lower="0.0" upper="0.345" effort="300.0" velocity="0.1"/>
    <parent link="base_link"/>
    <child link="torso_lift_link"/>
    <mimic joint="arm_lift_joint" multiplier="0.5"/>
  </joint>
  <link name="torso_lift_link">
    <!-- torso tube hanging below the head, sliding inside the rear column -->
    <collision>
      <origin xyz="-0.075 0 -0.175" rpy="0 0 0"/>
      <geometry><box size="0.13 0.18 0.33"/></geometry>
    </collision>
  </link>

  <joint name="head_pan_joint" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit lower="-3.84" upper="1.75" effort="100.0" velocity="1.0"/>
    <parent link="torso_lift_link"/>
    <child link="head_pan_link"/>
  </joint>
  <link name="head_pan_link">
    <collision>
      <origin xyz="0 0 -0.005" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.01"/></geometry>
    </collision>
  </link>

  <joint name="head_tilt_joint" type="revolute">
    <origin xyz="0.02 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 -1.0 0.0"/>
    <limit lower="-1.57" upper="0.52" effort="100.0" velocity="1.0"/>
    <parent link="head_pan_link"/>
    <child link="head_tilt_link"/>
  </joint>
  <link name="head_tilt_link">
    <!-- head with the display: about 160 x 240 x 180 mm -->
    <collision>
      <origin xyz="-0.05 0 0.11" rpy="0 0 0"/>
      <geometry><box size="0.16 0.24 0.16"/></geometry>
    </collision>
  </link>

  <joint name="head_l_stereo_camera_joint" type="fixed">
    <origin xyz="0.02 0.07 0.061" rpy="-1.57079632679 0.0 -1.57079632679"/>
    <parent link="head_tilt_link"/>
    <child link="head_l_stereo_camera_link"/>
  </joint>
  <link name="head_l_stereo_camera_link"/>
  <joint name="head_l_stereo_camera_gazebo_frame_joint" type="fixed">
    <origin xyz="0 0 0" rpy="1.57079632679 -1.57079632679 0.0"/>
    <parent link="head_l_stereo_camera_link"/>
    <child link="head_l_stereo_camera_gazebo_frame"/>
  </joint>
  <link name="head_l_stereo_camera_gazebo_frame"/>

  <joint name="head_r_stereo_camera_joint" type="fixed">
    <origin xyz="0.02 -0.07 0.061" rpy="-1.57079632679 0.0 -1.57079632679"/>
    <parent link="head_tilt_link"/>
    <child link="head_r_stereo_camera_link"/>
  </joint>
  <link name="head_r_stereo_camera_link"/>
  <joint name="head_r_stereo_camera_gazebo_frame_joint" type="fixed">
    <origin xyz="0 0 0" rpy="1.57079632679 -1.57079632679 0.0"/>
    <parent link="head_r_stereo_camera_link"/>
    <child link="head_r_stereo_camera_gazebo_frame"/>
  </joint>
  <link name="head_r_stereo_camera_gazebo_frame"/>

  <joint name="head_center_camera_frame_joint" type="fixed">
    <origin xyz="0.0195 0.0 0.061" rpy="-1.57079632679 0.0 -1.57079632679"/>
    <parent link="head_tilt_link"/>
    <child link="head_center_camera_frame"/>
  </joint>
  <link name="head_center_camera_frame"/>
  <joint name="head_center_camera_gazebo_frame_joint" type="fixed">
    <origin xyz="0 0 0" rpy="1.57079632679 -1.57079632679 0.0"/>
    <parent link="head_center_camera_frame"/>
    <child link="head_center_camera_gazebo_frame"/>
  </joint>
  <link name="head_center_camera_gazebo_frame"/>

  <!-- RGB-D sensor on top of the head (optical frame: z forward, x right, y down) -->
  <joint name="head_rgbd_sensor_joint" type="fixed">
    <origin xyz="-0.079796 0.022 0.215172" rpy="-1.57079632679 0.0 -1.57079632679"/>
    <parent link="head_tilt_link"/>
    <child link="head_rgbd_sensor_link"/>
  </joint>
  <link name="head_rgbd_sensor_link">
    <collision>
      <origin xyz="0.022 0 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.18 0.03 0.04"/></geometry>
    </collision>
  </link>
  <joint name="head_rgbd_sensor_gazebo_frame_joint" type="fixed">
    <origin xyz="0 0 0" rpy="1.57079632679 -1.57079632679 0.0"/>
    <parent link="head_rgbd_sensor_link"/>
    <child link="head_rgbd_sensor_gazebo_frame"/>
  </joint>
  <link name="head_rgbd_sensor_gazebo_frame"/>

  <!-- ===================== arm ===================== -->
  <joint name="arm_lift_joint" type="prismatic">
    <origin xyz="0.0 0.0 0.340" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit lower="0.0" upper="0.69" effort="300.0" velocity="0.2"/>
    <parent link="base_link"/>
    <child link="arm_lift_link"/>
  </joint>
  <link name="arm_lift_link">
    <!-- shoulder housing in front of the column, around the flex pivot -->
    <collision>
      <origin xyz="0.09 0.04 -0.01" rpy="0 0 0"/>
      <geometry><box size="0.13 0.17 0.12"/></geometry>
    </collision>
  </link>

  <joint name="arm_flex_joint" type="revolute">
    <origin xyz="0.141 0.078 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 -1.0 0.0"/>
    <limit lower="-2.62" upper="0.0" effort="100.0" velocity="1.2"/>
    <parent link="arm_lift_link"/>
    <child link="arm_flex_link"/>
  </joint>
  <link name="arm_flex_link">
    <!-- upper arm, 345 mm between the flex and roll axes -->
    <collision>
      <origin xyz="0 0 0.17" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.22"/></geometry>
    </collision>
  </link>

  <joint name="arm_roll_joint" type="revolute">
    <origin xyz="0.005 0.0 0.345" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit lower="-2.09" upper="3.84" effort="100.0" velocity="2.0"/>
    <parent link="arm_flex_link"/>
    <child link="arm_roll_link"/>
  </joint>
  <link name="arm_roll_link">
    <!-- forearm below the wrist -->
    <collision>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.06"/></geometry>
    </collision>
  </link>

  <joint name="wrist_flex_joint" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 -1.0 0.0"/>
    <limit lower="-1.92" upper="1.22" effort="100.0" velocity="1.5"/>
    <parent link="arm_roll_link"/>
    <child link="wrist_flex_link"/>
  </joint>
  <link name="wrist_flex_link">
    <collision>
      <origin xyz="0 0 0" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.03" length="0.08"/></geometry>
    </collision>
  </link>

  <joint name="wrist_roll_joint" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit lower="-1.92" upper="3.67" effort="100.0" velocity="1.5"/>
    <parent link="wrist_flex_link"/>
    <child link="wrist_ft_sensor_mount_link"/>
  </joint>
  <link name="wrist_ft_sensor_mount_link"/>

  <!-- wrist force/torque sensor frame (z towards the wrist) -->
  <joint name="wrist_ft_sensor_frame_joint" type="revolute">
    <origin xyz="0.0 0.0 0.0735" rpy="3.14159265359 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0" effort="100.0" velocity="1.5"/>
    <parent link="wrist_ft_sensor_mount_link"/>
    <child link="wrist_ft_sensor_frame"/>
  </joint>
  <link name="wrist_ft_sensor_frame"/>
  <joint name="wrist_ft_sensor_frame_inverse_joint" type="fixed">
    <origin xyz="0.0 0.0 0.0735" rpy="-3.14159265359 0.0 0.0"/>
    <parent link="wrist_ft_sensor_frame"/>
    <child link="wrist_roll_link"/>
  </joint>
  <link name="wrist_roll_link">
    <!-- wrist roll body with the F/T sensor -->
    <collision>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.05"/></geometry>
    </collision>
  </link>

  <!-- ===================== hand ===================== -->
  <joint name="hand_palm_joint" type="fixed">
    <origin xyz="0.012 0.0 0.1405" rpy="0.0 0.0 3.14159265359"/>
    <parent link="wrist_roll_link"/>
    <child link="hand_palm_link"/>
  </joint>
  <link name="hand_palm_link">
    <collision>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <geometry><box size="0.07 0.10 0.03"/></geometry>
    </collision>
  </link>

  <joint name="hand_motor_joint" type="revolute">
    <axis xyz="1.0 0.0 0.0"/>
    <limit lower="-0.798" upper="1.24" effort="100.0" velocity="1.0"/>
    <parent link="hand_palm_link"/>
    <child link="hand_motor_dummy_link"/>
  </joint>
  <link name="hand_motor_dummy_link"/>

  <joint name="hand_l_proximal_joint" type="revolute">
    <origin xyz="-0.01675 -0.0245 -0.0175" rpy="0.0 0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit lower="-0.798" upper="1.24" effort="100.0" velocity="1.0"/>
    <parent link="hand_palm_link"/>
    <child link="hand_l_proximal_link"/>
    <mimic joint="hand_motor_joint"/>
  </joint>
  <link name="hand_l_proximal_link"/>
  <joint name="hand_l_spring_proximal_joint" type="revolute">
    <axis xyz="1.0 0.0 0.0"/>
    <limit lower="0.0" upper="0.698" effort="10.0" velocity="1.0"/>
    <parent link="hand_l_proximal_link"/>
    <child link="hand_l_spring_proximal_link"/>
  </joint>
  <link name="hand_l_spring_proximal_link">
    <collision>
      <origin xyz="0.01675 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.02 0.012 0.05"/></geometry>
    </collision>
  </link>
  <joint name="hand_l_mimic_distal_joint" type="revolute">
    <origin xyz="0.0 0.0 0.07"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit lower="-0.698" upper="-0.0" effort="100.0" velocity="1.0"/>
    <parent link="hand_l_spring_proximal_link"/>
    <child link="hand_l_mimic_distal_link"/>
    <mimic joint="hand_l_spring_proximal_joint" multiplier="-1.0"/>
  </joint>
  <link name="hand_l_mimic_distal_link"/>
  <joint name="hand_l_distal_joint" type="revolute">
    <axis xyz="1.0 0.0 0.0"/>
    <limit lower="-1.24" upper="0.798" effort="100.0" velocity="1.0"/>
    <parent link="hand_l_mimic_distal_link"/>
    <child link="hand_l_distal_link"/>
    <mimic joint="hand_motor_joint" multiplier="-1.0" offset="-0.087"/>
  </joint>
  <link name="hand_l_distal_link">
    <collision>
      <origin xyz="0.01675 0.008 0.03" rpy="0 0 0"/>
      <geometry><box size="0.02 0.012 0.04"/></geometry>
    </collision>
  </link>
  <joint name="hand_l_finger_tip_frame_joint" type="fixed">
    <origin xyz="0.01675 0.01865 0.04289" rpy="-1.57079632679 0.0 0.0"/>
    <parent link="hand_l_distal_link"/>
    <child link="hand_l_finger_tip_frame"/>
  </joint>
  <link name="hand_l_finger_tip_frame"/>
  <joint name="hand_l_finger_vacuum_frame_joint" type="fixed">
    <origin xyz="0.00475 -0.011539 0.03322" rpy="0.785398163397 0.0 0.0"/>
    <parent link="hand_l_distal_link"/>
    <child link="hand_l_finger_vacuum_frame"/>
  </joint>
  <link name="hand_l_finger_vacuum_frame"/>

  <joint name="hand_r_proximal_joint" type="revolute">
    <origin xyz="-0.01675 0.0245 -0.0175" rpy="0.0 0.0 0.0"/>
    <axis xyz="-1.0 0.0 0.0"/>
    <limit lower="-0.798" upper="1.24" effort="100.0" velocity="1.0"/>
    <parent link="hand_palm_link"/>
    <child link="hand_r_proximal_link"/>
    <mimic joint="hand_motor_joint"/>
  </joint>
  <link name="hand_r_proximal_link"/>
  <joint name="hand_r_spring_proximal_joint" type="revolute">
    <axis xyz="-1.0 0.0 0.0"/>
    <limit lower="0.0" upper="0.698" effort="10.0" velocity="1.0"/>
    <parent link="hand_r_proximal_link"/>
    <child link="hand_r_spring_proximal_link"/>
  </joint>
  <link name="hand_r_spring_proximal_link">
    <collision>
      <origin xyz="0.01675 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.02 0.012 0.05"/></geometry>
    </collision>
  </link>
  <joint name="hand_r_mimic_distal_joint" type="revolute">
    <origin xyz="0.0 0.0 0.07"/>
    <axis xyz="-1.0 0.0 0.0"/>
    <limit lower="-0.698" upper="-0.0" effort="100.0" velocity="1.0"/>
    <parent link="hand_r_spring_proximal_link"/>
    <child link="hand_r_mimic_distal_link"/>
    <mimic joint="hand_r_spring_proximal_joint" multiplier="-1.0"/>
  </joint>
  <link name="hand_r_mimic_distal_link"/>
  <joint name="hand_r_distal_joint" type="revolute">
    <axis xyz="-1.0 0.0 0.0"/>
    <limit lower="-1.24" upper="0.798" effort="100.0" velocity="1.0"/>
    <parent link="hand_r_mimic_distal_link"/>
    <child link="hand_r_distal_link"/>
    <mimic joint="hand_motor_joint" multiplier="-1.0" offset="-0.087"/>
  </joint>
  <link name="hand_r_distal_link">
    <collision>
      <origin xyz="0.01675 -0.008 0.03" rpy="0 0 0"/>
      <geometry><box size="0.02 0.012 0.04"/></geometry>
    </collision>
  </link>
  <joint name="hand_r_finger_tip_frame_joint" type="fixed">
    <origin xyz="0.01675 -0.01865 0.04289" rpy="1.57079632679 0.0 0.0"/>
    <parent link="hand_r_distal_link"/>
    <child link="hand_r_finger_tip_frame"/>
  </joint>
  <link name="hand_r_finger_tip_frame"/>

  <joint name="hand_camera_frame_joint" type="fixed">
    <origin xyz="0.039 0.0 -0.0045" rpy="0.0 0.0 0.0"/>
    <parent link="hand_palm_link"/>
    <child link="hand_camera_frame"/>
  </joint>
  <link name="hand_camera_frame"/>
  <joint name="hand_camera_gazebo_frame_joint" type="fixed">
    <origin xyz="0 0 0" rpy="1.57079632679 -1.57079632679 0"/>
    <parent link="hand_camera_frame"/>
    <child link="hand_camera_gazebo_frame"/>
  </joint>
  <link name="hand_camera_gazebo_frame"/>
</robot>
