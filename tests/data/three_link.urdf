<?xml version="1.0"?>
<!-- A 3-link arm for the scenario tests: links 0.4 m along x, joints about y (so
     gravity, along -z, loads them), 1.0 / 0.8 / 0.5 kg, slender-rod inertias. -->
<robot name="three_link">
  <link name="base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0.2 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.013333" iyz="0" izz="0.013333"/>
    </inertial>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14" upper="3.14" effort="50" velocity="5"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.2 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.010667" iyz="0" izz="0.010667"/>
    </inertial>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.4 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14" upper="3.14" effort="50" velocity="5"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0.2 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.006667" iyz="0" izz="0.006667"/>
    </inertial>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.4 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14" upper="3.14" effort="50" velocity="5"/>
  </joint>
</robot>
