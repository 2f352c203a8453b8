<?xml version="1.0"?>
<robot name="mobile_lwa3">
  <material name="base_grey"><color rgba="0.30 0.32 0.36 1"/></material>
  <material name="wheel_black"><color rgba="0.08 0.08 0.08 1"/></material>
  <material name="schunk_blue"><color rgba="0.16 0.33 0.62 1"/></material>
  <material name="joint_grey"><color rgba="0.72 0.72 0.74 1"/></material>
  <material name="gripper_dark"><color rgba="0.20 0.20 0.22 1"/></material>
  <material name="pad_rubber"><color rgba="0.05 0.05 0.05 1"/></material>
  <material name="kinect_black"><color rgba="0.06 0.06 0.07 1"/></material>
  <link name="anchor">
    <inertial><origin xyz="0 0 0"/><mass value="0"/><inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="base_x_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.5"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="base_x_joint" type="prismatic">
    <parent link="anchor"/><child link="base_x_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.36" upper="0.36" effort="2000" velocity="0.4"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>
  <link name="base_y_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.5"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="base_y_joint" type="prismatic">
    <parent link="base_x_link"/><child link="base_y_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.25" upper="0.26" effort="2000" velocity="0.4"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>
  <link name="base_link">
    <inertial><origin xyz="0 -0.145 0.17"/><mass value="40"/><inertia ixx="0.841667" iyy="1.05867" izz="1.44967" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 -0.145 0.17" rpy="0 0 0"/><geometry><box size="0.5 0.43 0.26"/></geometry><material name="base_grey"/></visual>
    <collision><origin xyz="0 -0.145 0.17" rpy="0 0 0"/><geometry><box size="0.5 0.43 0.26"/></geometry></collision>
    <visual><origin xyz="-0.22 -0.29 0.04" rpy="0 1.5708 0"/><geometry><cylinder radius="0.04" length="0.04"/></geometry><material name="wheel_black"/></visual>
    <visual><origin xyz="-0.22 0 0.04" rpy="0 1.5708 0"/><geometry><cylinder radius="0.04" length="0.04"/></geometry><material name="wheel_black"/></visual>
    <visual><origin xyz="0.22 -0.29 0.04" rpy="0 1.5708 0"/><geometry><cylinder radius="0.04" length="0.04"/></geometry><material name="wheel_black"/></visual>
    <visual><origin xyz="0.22 0 0.04" rpy="0 1.5708 0"/><geometry><cylinder radius="0.04" length="0.04"/></geometry><material name="wheel_black"/></visual>
    <visual><origin xyz="0 -0.3 0.825" rpy="0 0 0"/><geometry><cylinder radius="0.025" length="1.05"/></geometry><material name="base_grey"/></visual>
    <collision><origin xyz="0 -0.3 0.825" rpy="0 0 0"/><geometry><cylinder radius="0.025" length="1.05"/></geometry></collision>
    <visual><origin xyz="0 -0.125 1.35" rpy="0 0 1.5708"/><geometry><box size="0.35 0.03 0.03"/></geometry><material name="base_grey"/></visual>
    <visual><origin xyz="0 0.05 1.325" rpy="0 0 0"/><geometry><box size="0.04 0.04 0.05"/></geometry><material name="base_grey"/></visual>
    <visual><origin xyz="0 0.05 1.3" rpy="-1.10101 0 -0"/><geometry><box size="0.28 0.065 0.045"/></geometry><material name="kinect_black"/></visual>
  </link>
  <joint name="base_fixed" type="fixed">
    <parent link="base_y_link"/><child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="arm_1_link">
    <inertial><origin xyz="0 0 0.125"/><mass value="3.6"/><inertia ixx="0.0225525" iyy="0.0225525" izz="0.007605" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.125" rpy="0 0 0"/><geometry><cylinder radius="0.065" length="0.25"/></geometry><material name="joint_grey"/></visual>
    <collision><origin xyz="0 0 0.125" rpy="0 0 0"/><geometry><cylinder radius="0.065" length="0.25"/></geometry></collision>
  </link>
  <joint name="arm_1_joint" type="revolute">
    <parent link="base_link"/><child link="arm_1_link"/>
    <origin xyz="0 -0.02 0.3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415" upper="3.1415" effort="370" velocity="2"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>
  <link name="arm_2_link">
    <inertial><origin xyz="0 0 0.102"/><mass value="3.2"/><inertia ixx="0.0139776" iyy="0.0139776" izz="0.00576" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.102" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.204"/></geometry><material name="schunk_blue"/></visual>
    <collision><origin xyz="0 0 0.102" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.204"/></geometry></collision>
    <visual><origin xyz="0 0 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.063" length="0.1224"/></geometry><material name="joint_grey"/></visual>
  </link>
  <joint name="arm_2_joint" type="revolute">
    <parent link="arm_1_link"/><child link="arm_2_link"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.97" upper="1.97" effort="370" velocity="2"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>
  <link name="arm_3_link">
    <inertial><origin xyz="0 0 0.102"/><mass value="2.6"/><inertia ixx="0.0113568" iyy="0.0113568" izz="0.00468" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.102" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.204"/></geometry><material name="joint_grey"/></visual>
    <collision><origin xyz="0 0 0.102" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.204"/></geometry></collision>
  </link>
  <joint name="arm_3_joint" type="revolute">
    <parent link="arm_2_link"/><child link="arm_3_link"/>
    <origin xyz="0 0 0.204" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415" upper="3.1415" effort="176" velocity="2"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>
  <link name="arm_4_link">
    <inertial><origin xyz="0 0 0.08"/><mass value="2.2"/><inertia ixx="0.00635708" iyy="0.00635708" izz="0.0033275" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.08" rpy="0 0 0"/><geometry><cylinder radius="0.055" length="0.16"/></geometry><material name="schunk_blue"/></visual>
    <collision><origin xyz="0 0 0.08" rpy="0 0 0"/><geometry><cylinder radius="0.055" length="0.16"/></geometry></collision>
    <visual><origin xyz="0 0 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.05775" length="0.1122"/></geometry><material name="joint_grey"/></visual>
  </link>
  <joint name="arm_4_joint" type="revolute">
    <parent link="arm_3_link"/><child link="arm_4_link"/>
    <origin xyz="0 0 0.204" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.97" upper="1.97" effort="176" velocity="2"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>
  <link name="arm_5_link">
    <inertial><origin xyz="0 0 0.07825"/><mass value="1.8"/><inertia ixx="0.00479884" iyy="0.00479884" izz="0.00225" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.07825" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.1565"/></geometry><material name="joint_grey"/></visual>
    <collision><origin xyz="0 0 0.07825" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.1565"/></geometry></collision>
  </link>
  <joint name="arm_5_joint" type="revolute">
    <parent link="arm_4_link"/><child link="arm_5_link"/>
    <origin xyz="0 0 0.16" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415" upper="3.1415" effort="41.6" velocity="2"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>
  <link name="arm_6_link">
    <inertial><origin xyz="0 0 0.05"/><mass value="1.2"/><inertia ixx="0.0016075" iyy="0.0016075" izz="0.001215" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.1"/></geometry><material name="schunk_blue"/></visual>
    <collision><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.1"/></geometry></collision>
    <visual><origin xyz="0 0 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.04725" length="0.0918"/></geometry><material name="joint_grey"/></visual>
  </link>
  <joint name="arm_6_joint" type="revolute">
    <parent link="arm_5_link"/><child link="arm_6_link"/>
    <origin xyz="0 0 0.1565" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.97" upper="1.97" effort="20.1" velocity="2"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>
  <link name="arm_7_link">
    <inertial><origin xyz="0 0 0.04635"/><mass value="0.6"/><inertia ixx="0.000669665" iyy="0.000669665" izz="0.00048" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.04635" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.0927"/></geometry><material name="joint_grey"/></visual>
    <collision><origin xyz="0 0 0.04635" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.0927"/></geometry></collision>
  </link>
  <joint name="arm_7_joint" type="revolute">
    <parent link="arm_6_link"/><child link="arm_7_link"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415" upper="3.1415" effort="9.6" velocity="2"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>
  <link name="gripper_palm_link">
    <inertial><origin xyz="0 0 0.045"/><mass value="1.4"/><inertia ixx="0.00151667" iyy="0.00189" izz="0.00151667" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.045" rpy="0 0 0"/><geometry><box size="0.09 0.07 0.09"/></geometry><material name="gripper_dark"/></visual>
    <collision><origin xyz="0 0 0.045" rpy="0 0 0"/><geometry><box size="0.09 0.07 0.09"/></geometry></collision>
  </link>
  <joint name="flange_fixed" type="fixed">
    <parent link="arm_7_link"/><child link="gripper_palm_link"/>
    <origin xyz="0 0 0.0927" rpy="0 0 0"/>
  </joint>
  <link name="finger_left_link">
    <inertial><origin xyz="0.006 0 0.0275"/><mass value="0.06"/><inertia ixx="1.7545e-05" iyy="1.5845e-05" izz="3.14e-06" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0.006 0 0.0275" rpy="0 0 0"/><geometry><box size="0.012 0.022 0.055"/></geometry><material name="pad_rubber"/></visual>
    <collision><origin xyz="0.006 0 0.0275" rpy="0 0 0"/><geometry><box size="0.012 0.022 0.055"/></geometry></collision>
  </link>
  <joint name="finger_left_joint" type="prismatic">
    <parent link="gripper_palm_link"/><child link="finger_left_link"/>
    <origin xyz="0 0 0.09" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.0345" effort="60" velocity="0.083"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>
  <link name="finger_right_link">
    <inertial><origin xyz="-0.006 0 0.0275"/><mass value="0.06"/><inertia ixx="1.7545e-05" iyy="1.5845e-05" izz="3.14e-06" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="-0.006 0 0.0275" rpy="0 0 0"/><geometry><box size="0.012 0.022 0.055"/></geometry><material name="pad_rubber"/></visual>
    <collision><origin xyz="-0.006 0 0.0275" rpy="0 0 0"/><geometry><box size="0.012 0.022 0.055"/></geometry></collision>
  </link>
  <joint name="finger_right_joint" type="prismatic">
    <parent link="gripper_palm_link"/><child link="finger_right_link"/>
    <origin xyz="0 0 0.09" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.0345" effort="60" velocity="0.083"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>
  <link name="tcp_link">
    <inertial><origin xyz="0 0 0"/><mass value="0"/><inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="tcp_fixed" type="fixed">
    <parent link="gripper_palm_link"/><child link="tcp_link"/>
    <origin xyz="0 0 0.133" rpy="0 0 0"/>
  </joint>
</robot>
