# slip_core: types, errors, kinematics, interfaces. Depends on Eigen only.
add_library(slip_core
  config_error.cpp
  control_loop.cpp
  controller_params.cpp
  controller_registry.cpp
  convex_polyhedron.cpp
  fault_injecting_robot.cpp
  grasp_frame.cpp
  mesh_mass_properties.cpp
  pivot_model.cpp
  robot_description.cpp
  robot_interface.cpp
  rubber_pad_friction.cpp
  safety_filter.cpp
  tactile_baseline.cpp
  tool_rotation_servo.cpp
  ur_kinematics.cpp
)
target_link_libraries(slip_core PUBLIC Eigen3::Eigen slip_options)
