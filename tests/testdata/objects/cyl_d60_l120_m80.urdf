<?xml version="1.0"?>
<!-- a plain cylinder, 60 mm diameter, 120 mm long, 80 g: no contact sidecar, no grasp link -->
<robot name="cyl_d60_l120_m80">
  <link name="body">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="1.140000e-04" ixy="0" ixz="0" iyy="1.140000e-04" iyz="0" izz="3.600000e-05"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.03" length="0.12"/></geometry>
      <material name="grey"><color rgba="0.6 0.6 0.65 1"/></material>
    </visual>
    <collision>
      <geometry><cylinder radius="0.03" length="0.12"/></geometry>
    </collision>
  </link>
</robot>
