slip_add_test(slip_core_tests unit
  SOURCES config_error_test.cpp control_loop_test.cpp controller_params_test.cpp controller_registry_test.cpp fault_injecting_robot_test.cpp safety_filter_test.cpp ur_kinematics_test.cpp mesh_mass_properties_test.cpp pivot_model_test.cpp
    grasp_frame_test.cpp robot_description_test.cpp tactile_baseline_test.cpp tool_rotation_servo_test.cpp
  LIBS slip_core slip_test_support)
