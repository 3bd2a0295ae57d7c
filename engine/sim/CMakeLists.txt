# slip_sim: the Bullet world, URDF/mesh loading, multibody building, the simulated arm.
# Bullet types stay inside this module (internal/ headers are private).
add_library(slip_sim
  arm_servo.cpp
  bullet_body_builder.cpp
  contact_sidecar.cpp
  grasp_angle_sensor.cpp
  mesh_loader.cpp
  model_source_files.cpp
  model_assembly.cpp
  multibody_contact_solver.cpp
  separated_pair_algorithm.cpp
  object_defaults.cpp
  palm_clearance.cpp
  pad_compliance.cpp
  package_path.cpp
  rigid_body_groups.cpp
  robot_model.cpp
  robotiq_gripper_model.cpp
  sim_robot.cpp
  slip_rig.cpp
  sphere_polyhedron_contact.cpp
  tool_rotation_drive.cpp
  urdf_loader.cpp
  world.cpp
)
target_link_libraries(slip_sim
  PUBLIC slip_core slip_tactile Eigen3::Eigen
  PRIVATE slip_config slip_bullet PkgConfig::URDFDOM PkgConfig::TINYXML assimp::assimp yaml-cpp spdlog::spdlog fmt::fmt)
