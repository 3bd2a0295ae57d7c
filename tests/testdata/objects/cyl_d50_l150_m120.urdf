<?xml version="1.0"?>
<!-- a plain cylinder, 50 mm diameter, 150 mm long, 120 g: no contact sidecar, no grasp link -->
<robot name="cyl_d50_l150_m120">
  <link name="body">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="2.437500e-04" ixy="0" ixz="0" iyy="2.437500e-04" iyz="0" izz="3.750000e-05"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.025" length="0.15"/></geometry>
      <material name="grey"><color rgba="0.6 0.6 0.65 1"/></material>
    </visual>
    <collision>
      <geometry><cylinder radius="0.025" length="0.15"/></geometry>
    </collision>
  </link>
</robot>
