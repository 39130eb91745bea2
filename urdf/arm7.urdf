<?xml version="1.0"?>
<!--
  A 7-DoF torque-controlled arm with the published kinematic parameters of the
  Franka Emika Panda (modified DH: d1 = 0.333, d3 = 0.316, a3 = 0.0825, a4 = -0.0825,
  d5 = 0.384, a6 = 0.088, flange d = 0.107; joint limits from the Panda datasheet),
  with a parallel gripper whose tool centre point is 0.1034 m beyond the flange.
  Collision shapes are cylinders, spheres and boxes sized to the arm's links.
  Used as a second, redundant test robot for the IK solver.
-->
<robot name="arm7">
  <link name="arm7_link0">
    <collision>
      <origin xyz="-0.04 0 0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="arm7_joint1" type="revolute">
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <parent link="arm7_link0"/>
    <child link="arm7_link1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="arm7_link1">
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="arm7_joint2" type="revolute">
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <parent link="arm7_link1"/>
    <child link="arm7_link2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/>
  </joint>
  <link name="arm7_link2">
    <collision>
      <origin xyz="0 -0.12 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="arm7_joint3" type="revolute">
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <parent link="arm7_link2"/>
    <child link="arm7_link3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="arm7_link3">
    <collision>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="arm7_joint4" type="revolute">
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <parent link="arm7_link3"/>
    <child link="arm7_link4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/>
  </joint>
  <link name="arm7_link4">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
    </collision>
  </link>
  <joint name="arm7_joint5" type="revolute">
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <parent link="arm7_link4"/>
    <child link="arm7_link5"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="arm7_link5">
    <collision>
      <origin xyz="0 0.04 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.16"/></geometry>
    </collision>
  </link>
  <joint name="arm7_joint6" type="revolute">
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <parent link="arm7_link5"/>
    <child link="arm7_link6"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.61"/>
  </joint>
  <link name="arm7_link6">
    <collision>
      <origin xyz="0.06 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.055"/></geometry>
    </collision>
  </link>
  <joint name="arm7_joint7" type="revolute">
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <parent link="arm7_link6"/>
    <child link="arm7_link7"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="arm7_link7">
    <collision>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="arm7_joint8" type="fixed">
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
    <parent link="arm7_link7"/>
    <child link="arm7_link8"/>
  </joint>
  <link name="arm7_link8"/>
  <joint name="arm7_hand_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 -0.7853981633974483"/>
    <parent link="arm7_link8"/>
    <child link="arm7_hand"/>
  </joint>
  <link name="arm7_hand">
    <collision>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.06 0.2 0.06"/></geometry>
    </collision>
  </link>
  <joint name="arm7_hand_tcp_joint" type="fixed">
    <origin xyz="0 0 0.1034" rpy="0 0 0"/>
    <parent link="arm7_hand"/>
    <child link="arm7_hand_tcp"/>
  </joint>
  <link name="arm7_hand_tcp"/>
</robot>
