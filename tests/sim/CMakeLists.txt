slip_add_test(slip_sim_tests sim
  SOURCES arm_servo_test.cpp grasp_angle_sensor_test.cpp mesh_loader_test.cpp model_source_files_test.cpp
    multibody_contact_solver_test.cpp object_defaults_test.cpp pad_compliance_test.cpp palm_clearance_test.cpp
    rigid_body_groups_test.cpp robotiq_gripper_model_test.cpp separated_pair_algorithm_test.cpp sim_robot_test.cpp slip_rig_test.cpp slip_rig_convergence_test.cpp sphere_polyhedron_contact_test.cpp
    tool_rotation_drive_test.cpp ur5_model_test.cpp urdf_loader_test.cpp world_test.cpp
  LIBS slip_sim)
# SimRobot: the RobotInterface contract and the control loop's safety on the simulated robot
# (robot_contract.cpp defines this program's allocation counter)
slip_add_test(slip_sim_robot_tests sim
  SOURCES sim_robot_safety_test.cpp ../support/robot_contract.cpp
  LIBS slip_sim slip_test_support)
