<?xml version="1.0"?>
<!-- a plain cylinder, 70 mm diameter, 200 mm long, 50 g: no contact sidecar, no grasp link -->
<robot name="cyl_d70_l200_m50">
  <link name="body">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.819792e-04" ixy="0" ixz="0" iyy="1.819792e-04" iyz="0" izz="3.062500e-05"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.035" length="0.2"/></geometry>
      <material name="grey"><color rgba="0.6 0.6 0.65 1"/></material>
    </visual>
    <collision>
      <geometry><cylinder radius="0.035" length="0.2"/></geometry>
    </collision>
  </link>
</robot>
