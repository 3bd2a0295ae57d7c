<?xml version="1.0"?>
<!-- a plain cylinder, 70 mm diameter, 100 mm long, 200 g: no contact sidecar, no grasp link -->
<robot name="cyl_d70_l100_m200">
  <link name="body">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="2.279167e-04" ixy="0" ixz="0" iyy="2.279167e-04" iyz="0" izz="1.225000e-04"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.035" length="0.1"/></geometry>
      <material name="grey"><color rgba="0.6 0.6 0.65 1"/></material>
    </visual>
    <collision>
      <geometry><cylinder radius="0.035" length="0.1"/></geometry>
    </collision>
  </link>
</robot>
