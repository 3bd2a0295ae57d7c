<?xml version="1.0"?>
<!-- a plain cylinder, 30 mm diameter, 100 mm long, 50 g: no contact sidecar, no grasp link -->
<robot name="cyl_d30_l100_m50">
  <link name="body">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="4.447917e-05" ixy="0" ixz="0" iyy="4.447917e-05" iyz="0" izz="5.625000e-06"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.015" length="0.1"/></geometry>
      <material name="grey"><color rgba="0.6 0.6 0.65 1"/></material>
    </visual>
    <collision>
      <geometry><cylinder radius="0.015" length="0.1"/></geometry>
    </collision>
  </link>
</robot>
