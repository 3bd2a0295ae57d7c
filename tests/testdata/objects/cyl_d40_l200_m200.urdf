<?xml version="1.0"?>
<!-- a plain cylinder, 40 mm diameter, 200 mm long, 200 g: no contact sidecar, no grasp link -->
<robot name="cyl_d40_l200_m200">
  <link name="body">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="6.866667e-04" ixy="0" ixz="0" iyy="6.866667e-04" iyz="0" izz="4.000000e-05"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.02" length="0.2"/></geometry>
      <material name="grey"><color rgba="0.6 0.6 0.65 1"/></material>
    </visual>
    <collision>
      <geometry><cylinder radius="0.02" length="0.2"/></geometry>
    </collision>
  </link>
</robot>
